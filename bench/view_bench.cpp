// Frame times of the 3-D view on a 2-million-point cloud, drawn in full and thinned (the level of
// detail while the camera moves). Run under a display: xvfb-run -a bench/wltcl_bench_view.
#include <benchmark/benchmark.h>

#include <QApplication>

#include <cmath>

#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"

namespace {

wltcl::core::Cloud bigCloud(std::size_t count) {
    wltcl::core::Cloud cloud;
    cloud.reserve(count);
    const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(count)));
    for (std::size_t i = 0; i < count; ++i) {
        wltcl::core::Point p;
        p.x = 0.01f * static_cast<float>(i % side);
        p.y = 0.01f * static_cast<float>(i / side);
        p.z = 0.5f + 0.3f * std::sin(p.x) * std::cos(p.y);
        p.intensity = static_cast<float>(i % 256);
        cloud.push_back(p);
    }
    return cloud;
}

void frames(benchmark::State& state) {
    const bool moving = state.range(0) != 0;
    wltcl::ui::CloudView view;
    view.resize(1280, 800);
    view.show();
    if (!view.isRendering()) return state.SkipWithError("no OpenGL display (run under xvfb-run)");
    view.showCloud(bigCloud(2'000'000));
    view.setInteracting(moving);
    view.grabFrame();  // uploads the buffers once
    for (auto _ : state) benchmark::DoNotOptimize(view.grabFrame());
    state.counters["points_drawn"] = static_cast<double>(view.displayedPointCount());
}
BENCHMARK(frames)->Arg(0)->Arg(1)->ArgNames({"moving"})->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    wltcl::ui::VtkBridgeWidget::setDefaultSurfaceFormat();
    QApplication application(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
