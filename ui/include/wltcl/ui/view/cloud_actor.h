#pragma once

#include <vtkSmartPointer.h>

#include <vector>

#include <Eigen/Core>

#include "wltcl/core/common/point_types.h"

class vtkActor;

namespace wltcl::ui {

// Points in one colour, drawn larger over the cloud (selected board points, fitted centres).
vtkSmartPointer<vtkActor> makeSolidPointsActor(const std::vector<Eigen::Vector3d>& points, double red, double green,
                                               double blue, float pointSize, bool asSpheres);

// A closed outline through the points (the parking area between the four boards).
vtkSmartPointer<vtkActor> makeOutlineActor(const std::vector<Eigen::Vector3d>& corners, double red, double green, double blue);

}  // namespace wltcl::ui
