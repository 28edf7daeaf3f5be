// The LiDAR path's cost: MSOP decoding per packet, the receiver's CPU load at the sensor's real
// 36 000 points/s over UDP loopback, and the time from the last scan line to the finished cloud.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QHostAddress>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "wltcl/core/measurement/sweep_assembler.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"
#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/lidar/simulated_lakibeam.h"

namespace {

using namespace wltcl;

constexpr double kPacketsPerSecond = 36000.0 / 192.0;

std::vector<std::vector<std::uint8_t>> packets(int count) {
    hardware::SimulatedLakibeam sensor([](double azimuth, std::uint64_t) {
        return hardware::SimulatedLakibeam::Return{azimuth > 45 && azimuth < 315 ? 4.0 + std::sin(azimuth) : 0.0, 80};
    }, 25.0);
    std::vector<std::vector<std::uint8_t>> all;
    for (int i = 0; i < count; ++i) all.push_back(sensor.nextPacket());
    return all;
}

void msopDecode(benchmark::State& state) {
    const auto stream = packets(1000);
    for (auto _ : state) {
        hardware::MsopDecoder decoder;
        std::vector<hardware::LidarPoint> points;
        points.reserve(stream.size() * 192);
        for (const auto& packet : stream) decoder.feed(packet.data(), packet.size(), points);
        benchmark::DoNotOptimize(points.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(stream.size()) * 192);
}
BENCHMARK(msopDecode)->Unit(benchmark::kMicrosecond);

double processCpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Real traffic for three seconds: a plain socket sends pre-encoded packets at the sensor's rate,
// the receiver decodes them on its thread. The process's CPU time over the wall time bounds the
// receiver's load from above (it includes the sender's sendto calls).
void receiverLoadAt36kPointsPerSecond(benchmark::State& state) {
    const auto stream = packets(600);
    for (auto _ : state) {
        hardware::LakibeamReceiver receiver;
        receiver.setQueueing(true);  // as during a sweep
        if (!receiver.start(QHostAddress::LocalHost, 0)) state.SkipWithError("cannot bind");
        const int sender = socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(receiver.boundPort());
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        const double cpuBefore = processCpuSeconds();
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < stream.size(); ++i) {
            std::this_thread::sleep_until(start + std::chrono::microseconds(static_cast<long long>(i * 1e6 / kPacketsPerSecond)));
            sendto(sender, stream[i].data(), stream[i].size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
            if (i % 50 == 0) receiver.takePoints();  // a consumer, as the sweep has
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = processCpuSeconds() - cpuBefore;
        close(sender);
        state.counters["cpu_percent_of_one_core"] = 100.0 * cpu / wall;
        state.counters["packets_received"] = static_cast<double>(receiver.statistics().packets);
        state.SetIterationTime(wall);
    }
}
BENCHMARK(receiverLoadAt36kPointsPerSecond)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// A 360 deg sweep assembled while it runs; timed is only what is left after the last line
// arrived: the final angle readings and closing the cloud.
void lastLineToCloud(benchmark::State& state) {
    const core::TriangleMesh boards = core::calibrationBoards(6, 41);
    const core::LidarMounting mounting;
    const core::RawSweep sweep = core::simulateRawSweep(core::RayCaster(boards), boards, core::RawScanSettings{}, mounting, 5);
    const std::uint64_t lastLine = sweep.samples.back().timeUs;
    for (auto _ : state) {
        state.PauseTiming();
        core::SweepAssembler assembler(mounting, 7.5 * M_PI / 180.0);
        std::size_t angle = 0;
        for (; angle < sweep.angles.size() && sweep.angles[angle].timeUs <= lastLine; ++angle) assembler.addAngle(sweep.angles[angle]);
        assembler.addSamples(sweep.samples);
        state.ResumeTiming();
        for (; angle < sweep.angles.size(); ++angle) assembler.addAngle(sweep.angles[angle]);
        benchmark::DoNotOptimize(assembler.finish());
    }
    state.counters["points_in_sweep"] = static_cast<double>(sweep.samples.size());
}
BENCHMARK(lastLineToCloud)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);  // Qt's sockets need one
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
