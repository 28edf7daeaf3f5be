#pragma once

#include <QHostAddress>

#include <cstdint>
#include <functional>
#include <vector>

namespace wltcl::hardware {

// A simulated Lakibeam 1 that speaks the real MSOP protocol: it turns a range profile
// (azimuth in degrees -> range in metres and RSSI, 0 m for no return) into 1206-byte packets at
// the sensor's 36 000 points/s and sends them over UDP.
class SimulatedLakibeam {
public:
    struct Return {
        double rangeMetres = 0.0;
        std::uint8_t rssi = 0;
    };
    using Profile = std::function<Return(double azimuthDegrees, std::uint64_t timeUs)>;

    SimulatedLakibeam(Profile profile, double scanFrequencyHz = 10.0);

    // The next packet, advancing the simulated mirror and clock.
    std::vector<std::uint8_t> nextPacket();
    // Sets the sensor's free-running clock (it wraps at 2^32 us in the packets).
    void setClockUs(std::uint64_t timeUs) { timeUs_ = timeUs; }
    // The mirror's new turn rate; the point rate stays 36 000/s, so the points spread out.
    void setScanFrequency(double scanFrequencyHz) { stepHundredths_ = scanFrequencyHz; }
    std::uint64_t clockUs() const { return timeUs_; }
    // Sends `packets` packets to the host and port over UDP, returns how many went out.
    int send(const QHostAddress& host, quint16 port, int packets);

private:
    Profile profile_;
    double stepHundredths_;        // 0.01 deg per point
    double azimuth_ = 0.0;         // 0.01 deg
    std::uint64_t timeUs_ = 0;
};

}  // namespace wltcl::hardware
