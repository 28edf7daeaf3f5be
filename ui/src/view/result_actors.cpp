#include "wltcl/ui/view/result_actors.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkBillboardTextActor3D.h>

#include "wltcl/core/keypoints/keypoint_labelling.h"

#include <vtkPoints.h>
#include <vtkTextProperty.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTransform.h>

#include <cmath>

namespace wltcl::ui {
namespace {

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* data, double r, double g, double b) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    return actor;
}

vtkSmartPointer<vtkActor> keyPointActor(const core::KeyPoints& points) {
    auto cloud = vtkSmartPointer<vtkPoints>::New();
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& p : points) {
        const vtkIdType id = cloud->InsertNextPoint(p.x(), p.y(), p.z());
        vertices->InsertNextCell(1, &id);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(cloud);
    data->SetVerts(vertices);
    auto actor = actorOf(data, 1.0, 0.9, 0.1);
    actor->GetProperty()->SetPointSize(12.0f);
    actor->GetProperty()->SetRenderPointsAsSpheres(true);
    return actor;
}

// Line segments in one colour (the detected segments pale and thin, the edges bold).
template <typename Segments>
vtkSmartPointer<vtkActor> linesActor(const Segments& segments, double r, double g, double b, float width) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& segment : segments) {
        const vtkIdType ids[2] = {points->InsertNextPoint(segment.start.data()), points->InsertNextPoint(segment.end.data())};
        lines->InsertNextCell(2, ids);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetLines(lines);
    auto actor = actorOf(data, r, g, b);
    actor->GetProperty()->SetLineWidth(width);
    return actor;
}

// "front-left-bottom" and so on beside each key point, always facing the camera.
std::vector<vtkSmartPointer<vtkProp>> keyPointLabels(const core::KeyPoints& points) {
    std::vector<vtkSmartPointer<vtkProp>> labels;
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        label->SetInput(core::kKeyPointLabels[i]);
        label->SetPosition(points[i].x(), points[i].y(), points[i].z() + 0.15);
        label->GetTextProperty()->SetFontSize(13);
        label->GetTextProperty()->SetColor(1.0, 0.95, 0.6);
        labels.push_back(label);
    }
    return labels;
}

vtkSmartPointer<vtkActor> regionActor(const core::LocatorResult& result) {
    const auto& box = result.loadableRegion;
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(box.length);
    cube->SetYLength(box.width);
    cube->SetZLength(box.height);
    cube->Update();
    auto actor = actorOf(cube->GetOutput(), 0.2, 0.9, 0.3);
    auto pose = vtkSmartPointer<vtkTransform>::New();
    pose->Translate(box.centre.data());
    pose->RotateZ(box.yawDegrees);
    // About the box's own across axis: a positive pitch lifts its front (+x) end.
    pose->RotateY(-box.pitchDegrees);
    actor->SetUserTransform(pose);
    actor->GetProperty()->SetOpacity(0.3);
    return actor;
}

}  // namespace

std::vector<vtkSmartPointer<vtkProp>> makeResultActors(const core::LocatorResult& result) {
    std::vector<vtkSmartPointer<vtkProp>> actors;
    if (!result.segments.empty()) {
        actors.push_back(linesActor(result.segments, 0.85, 0.85, 0.9, 1.0f));
        vtkActor::SafeDownCast(actors.back())->GetProperty()->SetOpacity(0.6);
    }
    if (result.hasContourLines) actors.push_back(linesActor(result.contourLines, 1.0, 0.2, 0.9, 3.0f));
    if (!result.located()) return actors;
    actors.push_back(keyPointActor(result.keyPoints));
    actors.push_back(regionActor(result));
    for (auto& label : keyPointLabels(result.keyPoints)) actors.push_back(label);
    return actors;
}

}  // namespace wltcl::ui
