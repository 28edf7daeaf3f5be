#include "wltcl/ui/view/cloud_actor.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <limits>

namespace wltcl::ui {

vtkSmartPointer<vtkActor> makeSolidPointsActor(const std::vector<Eigen::Vector3d>& positions, double red, double green,
                                               double blue, float pointSize, bool asSpheres) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& p : positions) {
        const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
        vertices->InsertNextCell(1, &id);
    }
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    polyData->SetVerts(vertices);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(polyData);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(red, green, blue);
    actor->GetProperty()->SetPointSize(pointSize);
    actor->GetProperty()->SetRenderPointsAsSpheres(asSpheres);
    return actor;
}

vtkSmartPointer<vtkActor> makeOutlineActor(const std::vector<Eigen::Vector3d>& corners, double red, double green, double blue) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    for (const auto& c : corners) points->InsertNextPoint(c.x(), c.y(), c.z());
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    const auto count = static_cast<vtkIdType>(corners.size());
    for (vtkIdType i = 0; i < count; ++i) {
        const vtkIdType segment[2] = {i, (i + 1) % count};
        lines->InsertNextCell(2, segment);
    }
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    polyData->SetLines(lines);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(polyData);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(red, green, blue);
    actor->GetProperty()->SetLineWidth(3.0f);
    return actor;
}

}  // namespace wltcl::ui
