#include "wltcl/ui/view/cloud_colouring.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace wltcl::ui {
namespace {

// Twelve distinct colours for planes, grey for points on none.
const unsigned char kPlaneColours[12][3] = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},
                                            {245, 130, 48}, {145, 30, 180}, {70, 240, 240}, {240, 50, 230},
                                            {210, 245, 60}, {250, 190, 212}, {0, 128, 128}, {170, 110, 40}};

double valueOf(const core::Point& point, CloudColouring::Mode mode) {
    return mode == CloudColouring::Mode::Intensity ? point.intensity : point.z;
}

}  // namespace

std::pair<double, double> automaticIntensityRange(const core::Cloud& cloud) {
    if (cloud.empty()) return {0.0, 255.0};
    std::vector<float> values;
    values.reserve(cloud.size());
    for (const auto& p : cloud) values.push_back(p.intensity);
    const auto at = [&](double fraction) {
        auto nth = values.begin() + static_cast<std::ptrdiff_t>(fraction * static_cast<double>(values.size() - 1));
        std::nth_element(values.begin(), nth, values.end());
        return static_cast<double>(*nth);
    };
    const double low = at(0.02), high = at(0.98);
    return {low, high > low ? high : low + 1.0};
}

ColouredCloud makeColouredCloud(const core::Cloud& cloud, const CloudColouring& colouring, float pointSize, std::size_t stride) {
    stride = std::max<std::size_t>(1, stride);
    const std::size_t count = (cloud.size() + stride - 1) / stride;
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(count));
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    ColouredCloud result;
    // Without labels for these points (no result yet) every point is on no plane: grey.
    const bool planes = colouring.mode == CloudColouring::Mode::Plane;
    const bool labelled = planes && colouring.planeLabels && colouring.planeLabels->size() == cloud.size();
    auto scalars = vtkSmartPointer<vtkFloatArray>::New();
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetNumberOfComponents(3);
    if (planes) rgb->SetNumberOfTuples(static_cast<vtkIdType>(count));
    else scalars->SetNumberOfValues(static_cast<vtkIdType>(count));
    double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0, j = 0; i < cloud.size(); i += stride, ++j) {
        const auto& p = cloud[i];
        points->SetPoint(static_cast<vtkIdType>(j), p.x, p.y, p.z);
        const vtkIdType id = static_cast<vtkIdType>(j);
        vertices->InsertNextCell(1, &id);
        if (planes) {
            const int label = labelled ? (*colouring.planeLabels)[i] : -1;
            const unsigned char grey[3] = {110, 110, 120};
            const unsigned char* c = label < 0 ? grey : kPlaneColours[label % 12];
            rgb->SetTypedTuple(id, c);
        } else {
            const double v = valueOf(p, colouring.mode);
            scalars->SetValue(id, static_cast<float>(v));
            low = std::min(low, v);
            high = std::max(high, v);
        }
    }
    polyData->SetPoints(points);
    polyData->SetVerts(vertices);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(polyData);
    if (planes) {
        polyData->GetPointData()->SetScalars(rgb);
        mapper->SetColorModeToDirectScalars();
    } else {
        if (count == 0) low = high = 0.0;
        if (colouring.mode == CloudColouring::Mode::Intensity)
            std::tie(low, high) = colouring.automaticRange ? automaticIntensityRange(cloud) : std::make_pair(colouring.low, colouring.high);
        if (!(high > low)) high = low + 1.0;
        polyData->GetPointData()->SetScalars(scalars);
        result.colours = vtkSmartPointer<vtkLookupTable>::New();
        if (colouring.mode == CloudColouring::Mode::Intensity) result.colours->SetValueRange(0.5, 1.0), result.colours->SetHueRange(0.6, 0.0);
        else result.colours->SetHueRange(0.667, 0.0);
        result.colours->SetTableRange(low, high);
        result.colours->Build();
        mapper->SetLookupTable(result.colours);
        mapper->SetScalarRange(low, high);
        result.low = low;
        result.high = high;
    }
    result.actor = vtkSmartPointer<vtkActor>::New();
    result.actor->SetMapper(mapper);
    result.actor->GetProperty()->SetPointSize(pointSize);
    return result;
}

}  // namespace wltcl::ui
