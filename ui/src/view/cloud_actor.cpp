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

vtkSmartPointer<vtkActor> makeHeightColouredCloudActor(const core::Cloud& cloud,
                                                       float pointSize) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(cloud.size()));
    auto heights = vtkSmartPointer<vtkFloatArray>::New();
    heights->SetName("height");
    heights->SetNumberOfValues(static_cast<vtkIdType>(cloud.size()));

    float lowest = std::numeric_limits<float>::max();
    float highest = std::numeric_limits<float>::lowest();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& point = cloud[i];
        points->SetPoint(static_cast<vtkIdType>(i), point.x, point.y, point.z);
        heights->SetValue(static_cast<vtkIdType>(i), point.z);
        lowest = std::min(lowest, point.z);
        highest = std::max(highest, point.z);
    }
    if (cloud.empty()) lowest = highest = 0.0f;

    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(cloud.size()); ++i)
        vertices->InsertNextCell(1, &i);

    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    polyData->SetVerts(vertices);
    polyData->GetPointData()->SetScalars(heights);

    auto colours = vtkSmartPointer<vtkLookupTable>::New();
    colours->SetHueRange(0.667, 0.0);
    colours->Build();

    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(polyData);
    mapper->SetLookupTable(colours);
    mapper->SetScalarRange(lowest, highest > lowest ? highest : lowest + 1.0f);

    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetPointSize(pointSize);
    return actor;
}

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
