#pragma once

#include <vector>

#include <vtkSmartPointer.h>

#include "wltcl/core/keypoints/locator_result.h"

class vtkProp;

namespace wltcl::ui {

// The located compartment for the 3-D view: every detected 3-D segment (pale), the 4 edge lines
// (magenta), the 8 key points (yellow) with their labels and the loadable region as a
// translucent green box.
std::vector<vtkSmartPointer<vtkProp>> makeResultActors(const core::LocatorResult& result);

}  // namespace wltcl::ui
