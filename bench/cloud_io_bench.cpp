// Loading and saving sweeps is on the operator's path after every scan.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "wltcl/core/io/cloud_io.h"

namespace {

wltcl::core::Cloud makeCloud(std::size_t count) {
    wltcl::core::Cloud cloud;
    cloud.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        auto& point = cloud[i];
        point.x = static_cast<float>(i % 1000) * 0.01f;
        point.y = static_cast<float>(i / 1000) * 0.01f;
        point.z = 1.0f;
        point.intensity = 50.0f;
    }
    return cloud;
}

void saveAndLoadBinaryPcd(benchmark::State& state) {
    const auto cloud = makeCloud(static_cast<std::size_t>(state.range(0)));
    const auto path = std::filesystem::temp_directory_path() / "wltcl_bench_cloud.pcd";
    for (auto _ : state) {
        wltcl::core::saveCloud(cloud, path);
        auto loaded = wltcl::core::loadCloud(path);
        benchmark::DoNotOptimize(loaded.cloud->size());
    }
    std::filesystem::remove(path);
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(saveAndLoadBinaryPcd)->Arg(200'000)->Arg(800'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
