#pragma once

#include <cmath>
#include <vector>

#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/measurement/sweep_coverage.h"

namespace wltcl::core {

// Assembles a sweep while it runs: each sample becomes a point as soon as platform angle
// readings bracket its time, so the cloud is complete one angle period (50-100 ms) after the
// last line. Lines taken off cruise speed are dropped when the line ends; the cruise speed is the
// commanded one (the sweep orchestration knows it). The raw sweep is kept for re-assembly with a
// new calibration. Feed samples and readings in time order.
class SweepAssembler {
public:
    SweepAssembler(LidarMounting mounting, double cruiseRadiansPerSecond, AssemblySettings settings = {});

    void addAngle(const AngleSample& angle);
    void addSamples(const std::vector<RawSample>& samples);

    const Cloud& cloud() const { return cloud_; }
    std::size_t pendingSamples() const { return raw_.samples.size() - next_; }
    const RawSweep& raw() const { return raw_; }
    // Lines closed so far: kept, dropped for being taken off cruise speed (the ramps at start
    // and end, or a platform that did not turn steadily), and dropped for starting before the
    // first angle reading (the LiDAR runs before the sweep does).
    std::size_t linesKept() const { return linesKept_; }
    std::size_t linesOffSpeed() const { return linesOffSpeed_; }
    std::size_t linesOutside() const { return linesOutside_; }
    // The kept lines in sweep order, with where their points start in the cloud: what tells a
    // hole in the sweep (lost packets, a platform off speed) from a surface that ends.
    const std::vector<SweepLine>& keptLines() const { return keptLines_; }
    // No more data: samples after the last reading cannot be placed and are left out. The cloud
    // is moved out (cloud() is empty afterwards), so a 400 000-point sweep is not copied.
    Cloud finish();
    // Moves the raw sweep out, for saving or re-assembly.
    RawSweep takeRaw() { return std::move(raw_); }

private:
    void assembleReady();
    bool steadyAround(std::size_t interval) const;
    void closeLine();

    LidarMounting mounting_;
    Eigen::Matrix3d rotation_;
    double cruise_;  // rad per microsecond
    AssemblySettings settings_;
    RawSweep raw_;
    Cloud cloud_;
    std::size_t next_ = 0;        // first sample not assembled yet
    std::size_t interval_ = 0;    // angle interval of the last assembled sample
    std::size_t lineStart_ = 0;   // first point of the open line in cloud_
    std::uint32_t line_ = 0;
    bool lineSteady_ = true;
    bool anyLine_ = false;
    bool lineOffSpeed_ = false;
    std::size_t linesKept_ = 0, linesOffSpeed_ = 0, linesOutside_ = 0;
    std::vector<SweepLine> keptLines_;
    std::size_t lineSamples_ = 0;         // samples of the open line, returns or not
    double linePhi_ = std::nan("");       // platform angle at its first placed sample
};

}  // namespace wltcl::core
