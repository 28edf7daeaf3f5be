#pragma once

#include <vector>

#include <vtkSmartPointer.h>

#include "wltcl/core/common/point_types.h"

class vtkActor;
class vtkLookupTable;

namespace wltcl::ui {

// How the 3-D view colours the cloud.
struct CloudColouring {
    enum class Mode { Height, Intensity, Plane };
    Mode mode = Mode::Height;
    bool automaticRange = true;        // intensity: the 2nd to 98th percentile of the cloud
    double low = 0.0, high = 255.0;    // intensity: the fixed range
    const std::vector<int>* planeLabels = nullptr;  // per point, -1 for none (Mode::Plane)
};

struct ColouredCloud {
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkLookupTable> colours;  // for the colour bar; null for plane colours
    double low = 0.0, high = 1.0;             // the range the colours span
};

// An actor for the cloud (every `stride`-th point: the level of detail while the camera moves).
ColouredCloud makeColouredCloud(const core::Cloud& cloud, const CloudColouring& colouring, float pointSize, std::size_t stride = 1);

// The intensity range the automatic mode uses: the 2nd and 98th percentiles, so a few
// retro-reflector returns do not wash out everything else.
std::pair<double, double> automaticIntensityRange(const core::Cloud& cloud);

}  // namespace wltcl::ui
