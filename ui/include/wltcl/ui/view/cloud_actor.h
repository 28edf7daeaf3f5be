#pragma once

#include <vtkSmartPointer.h>

#include "wltcl/core/common/point_types.h"

class vtkActor;

namespace wltcl::ui {

// A VTK actor that draws every point of the cloud as a vertex, coloured by height (blue low,
// red high), so the vehicle stands out from the ground.
vtkSmartPointer<vtkActor> makeHeightColouredCloudActor(const core::Cloud& cloud,
                                                       float pointSize = 2.0f);

}  // namespace wltcl::ui
