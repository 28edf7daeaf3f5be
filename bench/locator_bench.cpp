// Cost of the key-point localisation per stage and end to end, over cloud sizes from 50 k to
// 800 k points of one large synthetic truck. Reports time and the peak heap per input point.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>

#include "heap_counter.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/line_detection/input_preparation.h"
#include "wltcl/core/line_detection/line_detector.h"
#include "wltcl/core/simulation/truck_scene.h"

namespace {

using namespace wltcl::core;

// A large truck (seed fixed, not one of the evaluation seeds) scanned densely enough to give
// about `points` vehicle points: angular steps shrink with the square root of the density.
const Cloud& truckCloud(std::int64_t points) {
    static std::map<std::int64_t, Cloud> cache;
    auto found = cache.find(points);
    if (found != cache.end()) return found->second;
    std::mt19937_64 random(424242);
    YardSettings yard;
    const TruckScene scene = makeTruckScene(SizeClass::Large, BodyType::Fence, yard, random);
    ScannerSettings scanner;
    Cloud cloud = scanVehicle(scene, ScanVariant::Standard, yard, scanner, 7);
    const double factor = std::sqrt(static_cast<double>(points) / static_cast<double>(cloud.size()));
    scanner.thetaStepDegrees /= factor;
    scanner.phiStepDegrees /= factor;
    cloud = scanVehicle(scene, ScanVariant::Standard, yard, scanner, 7);
    return cache.emplace(points, std::move(cloud)).first->second;
}

void reportPerPoint(benchmark::State& state, std::size_t points, std::size_t baseline) {
    state.counters["points"] = static_cast<double>(points);
    state.counters["peak_B_per_point"] =
        static_cast<double>(wltcl::bench::heapPeak() - baseline) / static_cast<double>(points);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points));
}

void locateWith(benchmark::State& state, const LocatorParameters& parameters) {
    const Cloud& cloud = truckCloud(state.range(0));
    const CompartmentLocator locator(parameters);
    const std::size_t baseline = wltcl::bench::heapInUse();
    wltcl::bench::resetHeapPeak();
    for (auto _ : state) {
        const LocatorResult result = locator.locate(cloud);
        if (!result.located()) state.SkipWithError(result.reason.c_str());
        benchmark::DoNotOptimize(result.keyPoints);
    }
    reportPerPoint(state, cloud.size(), baseline);
}

void locateEndToEnd(benchmark::State& state) { locateWith(state, LocatorParameters{}); }

// The same, with the voxel thinning of the default parameters switched off.
void locateEndToEndAllPoints(benchmark::State& state) {
    LocatorParameters parameters;
    parameters.voxelSize = 0.0;
    locateWith(state, parameters);
}

void pointFeatures(benchmark::State& state) {
    const PreparedInput input = prepareInput(truckCloud(state.range(0)), 100);
    const std::size_t baseline = wltcl::bench::heapInUse();
    wltcl::bench::resetHeapPeak();
    NullProgress progress;
    for (auto _ : state) benchmark::DoNotOptimize(computePointFeatures(input.points, 33, progress));
    reportPerPoint(state, input.points.size(), baseline);
}

void regionGrowingAndMerging(benchmark::State& state) {
    const PreparedInput input = prepareInput(truckCloud(state.range(0)), 100);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 33, progress);
    for (auto _ : state) {
        const auto patches = growRegions(input.points, features, {}, progress);
        benchmark::DoNotOptimize(mergeRegions(input.points, features, patches, {}, progress));
    }
    state.counters["points"] = static_cast<double>(input.points.size());
}

void inputPreparation(benchmark::State& state) {
    const Cloud& cloud = truckCloud(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(prepareInput(cloud, 100));
    state.counters["points"] = static_cast<double>(cloud.size());
}

#define WLTCL_SIZES ->Arg(50'000)->Arg(100'000)->Arg(200'000)->Arg(400'000)->Arg(800'000)
BENCHMARK(locateEndToEnd) WLTCL_SIZES->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(locateEndToEndAllPoints) WLTCL_SIZES->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pointFeatures) WLTCL_SIZES->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(regionGrowingAndMerging) WLTCL_SIZES->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(inputPreparation) WLTCL_SIZES->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
