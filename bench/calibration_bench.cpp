// Sweep assembly throughput and calibration time on a simulated 360 deg board sweep.
#include <benchmark/benchmark.h>

#include <cmath>

#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/measurement/sweep_assembler.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"

namespace {

using namespace wltcl::core;

struct Fixture {
    TriangleMesh boards = calibrationBoards(6, 41);
    RawSweep sweep;
    LidarMounting truth;
    std::vector<SelectionRegion> regions;
    Fixture() {
        truth.rotation = Eigen::Vector3d(-1.46, 5.36, -0.45) * (M_PI / 180.0);
        truth.translation = Eigen::Vector3d(14.56, -0.16, 119.67) * 1e-3;
        sweep = simulateRawSweep(RayCaster(boards), boards, RawScanSettings{}, truth, 5);
        regions = boxesAroundBoards(boards, 6);
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

void batchAssembly(benchmark::State& state) {
    const auto& f = fixture();
    for (auto _ : state) benchmark::DoNotOptimize(assembleSweep(f.sweep, f.truth));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.sweep.samples.size()));
}
BENCHMARK(batchAssembly)->Unit(benchmark::kMillisecond);

void streamingAssembly(benchmark::State& state) {
    const auto& f = fixture();
    for (auto _ : state) {
        SweepAssembler assembler(f.truth, 7.5 * M_PI / 180.0);
        std::size_t angle = 0;
        for (std::size_t start = 0; start < f.sweep.samples.size(); start += 192) {
            std::vector<RawSample> packet(f.sweep.samples.begin() + static_cast<std::ptrdiff_t>(start),
                                          f.sweep.samples.begin() + static_cast<std::ptrdiff_t>(std::min(f.sweep.samples.size(), start + 192)));
            while (angle < f.sweep.angles.size() && f.sweep.angles[angle].timeUs <= packet.back().timeUs)
                assembler.addAngle(f.sweep.angles[angle++]);
            assembler.addSamples(packet);
        }
        benchmark::DoNotOptimize(assembler.finish());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.sweep.samples.size()));
}
BENCHMARK(streamingAssembly)->Unit(benchmark::kMillisecond);

void calibration(benchmark::State& state) {
    const auto& f = fixture();
    for (auto _ : state) benchmark::DoNotOptimize(calibratePlatform({f.sweep}, f.regions, CalibrationSettings{}));
}
BENCHMARK(calibration)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
