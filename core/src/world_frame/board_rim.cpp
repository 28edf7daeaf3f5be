#include "wltcl/core/world_frame/board_rim.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace wltcl::core {
namespace {

constexpr std::size_t kMinimumRowPoints = 2;
constexpr std::size_t kMinimumRows = 2;
// Below this the range noise is not told from rounding; the sensor quantises to 1 mm.
constexpr double kMinimumRangeSigma = 0.002;

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

// Splits the points, sorted by beam angle, where the angle steps from one row to the next. Within
// a row the angle only varies by the board's tilt against the rotation axis, a small part of any
// step; between rows it steps by the sweep's pitch, or by less where two sweeps interleave. The
// split lies at the largest jump between the sorted gaps (the elbow), never below a floor.
std::vector<std::vector<std::size_t>> rowsByBeamAngle(const std::vector<double>& angles) {
    constexpr double kSmallestRowStep = 5e-5;  // radians, 0.003 deg
    std::vector<std::size_t> order(angles.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return angles[a] < angles[b]; });
    std::vector<double> gaps;
    for (std::size_t i = 1; i < order.size(); ++i) gaps.push_back(angles[order[i]] - angles[order[i - 1]]);
    if (gaps.empty()) return {};
    std::vector<double> sorted = gaps;
    std::sort(sorted.begin(), sorted.end());
    double split = std::max(kSmallestRowStep, 0.5 * sorted.back()), bestRatio = 0.0;
    for (std::size_t i = 0; i + 1 < sorted.size(); ++i) {
        if (sorted[i + 1] < std::max(kSmallestRowStep, 0.2 * sorted.back())) continue;
        const double ratio = sorted[i + 1] / std::max(sorted[i], 1e-9);
        if (ratio > bestRatio) {
            bestRatio = ratio;
            split = std::max(kSmallestRowStep, std::sqrt(std::max(sorted[i], 1e-9) * sorted[i + 1]));
        }
    }
    std::vector<std::vector<std::size_t>> rows(1, {order[0]});
    for (std::size_t i = 1; i < order.size(); ++i) {
        if (gaps[i - 1] > split) rows.emplace_back();
        rows.back().push_back(order[i]);
    }
    return rows;
}

struct Row {
    double range = 0.0;             // mean distance from the sensor's foot
    double firstAzimuth = 0.0, lastAzimuth = 0.0, step = 0.0;  // radians about the foot
    double firstRange = 0.0, lastRange = 0.0;  // of the two end points themselves
    std::size_t count = 0;
    double rangeSquares = 0.0;      // sum of squared deviations from `range`
};

Row describeRow(const BoardSamples& samples, const std::vector<std::size_t>& members, double referenceAzimuth) {
    Row row;
    row.count = members.size();
    std::vector<std::pair<double, double>> polar;  // (azimuth, range)
    for (const auto i : members) {
        const Eigen::Vector2d d = samples.points[i] - samples.sensorFoot;
        polar.emplace_back(std::remainder(std::atan2(d.y(), d.x()) - referenceAzimuth, 2.0 * M_PI), d.norm());
    }
    std::sort(polar.begin(), polar.end());
    std::vector<double> azimuths;
    for (const auto& [azimuth, range] : polar) {
        azimuths.push_back(azimuth);
        row.range += range / static_cast<double>(polar.size());
    }
    for (const auto& [azimuth, range] : polar) row.rangeSquares += (range - row.range) * (range - row.range);
    row.firstRange = polar.front().second;
    row.lastRange = polar.back().second;
    std::vector<double> steps;
    for (std::size_t i = 1; i < azimuths.size(); ++i) steps.push_back(azimuths[i] - azimuths[i - 1]);
    row.step = median(steps);
    row.firstAzimuth = azimuths.front() - 0.5 * row.step + referenceAzimuth;
    row.lastAzimuth = azimuths.back() + 0.5 * row.step + referenceAzimuth;
    return row;
}

// A row end at its own range, not the row's mean: where a board's side wall is seen (its top lies
// a few millimetres above the ground, so rays at grazing incidence hit the near wall), the row
// follows the rim instead of an arc, and its mean range would put the ends outside the board.
RimPoint rowEnd(const Row& row, double azimuth, double range, const Eigen::Vector2d& foot, double rangeSigma) {
    RimPoint end;
    end.alongSight = Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
    end.position = foot + range * end.alongSight;
    end.sigmaAlong = rangeSigma;
    end.sigmaAcross = row.range * row.step / std::sqrt(12.0);
    return end;
}

}  // namespace

double RimPoint::sigmaTowards(const Eigen::Vector2d& centre) const {
    const Eigen::Vector2d normal = (position - centre).normalized();
    const double along = normal.dot(alongSight);
    const double across = std::sqrt(std::max(0.0, 1.0 - along * along));
    return std::hypot(sigmaAlong * along, sigmaAcross * across);
}

std::vector<RimPoint> rimFromScanRows(const BoardSamples& samples) {
    if (samples.points.size() < kMinimumRows * kMinimumRowPoints) return {};
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : samples.points) mean += p;
    mean /= static_cast<double>(samples.points.size());
    const Eigen::Vector2d towards = mean - samples.sensorFoot;
    const double referenceAzimuth = std::atan2(towards.y(), towards.x());
    std::vector<Row> rows;
    for (const auto& members : rowsByBeamAngle(samples.beamAngles))
        if (members.size() >= kMinimumRowPoints) rows.push_back(describeRow(samples, members, referenceAzimuth));
    if (rows.size() < kMinimumRows) return {};
    double squares = 0.0;
    std::size_t freedom = 0;
    for (const auto& row : rows) {
        squares += row.rangeSquares;
        freedom += row.count - 1;
    }
    const double rangeSigma = std::max(kMinimumRangeSigma, std::sqrt(squares / static_cast<double>(freedom)));
    std::vector<RimPoint> rim;
    for (const auto& row : rows) {
        rim.push_back(rowEnd(row, row.firstAzimuth, row.firstRange, samples.sensorFoot, rangeSigma));
        rim.push_back(rowEnd(row, row.lastAzimuth, row.lastRange, samples.sensorFoot, rangeSigma));
    }
    return rim;
}

std::vector<RimPoint> rimFromHull(const std::vector<Eigen::Vector2d>& points, double spacing) {
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> sorted = points;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    std::vector<Eigen::Vector2d> hull(2 * sorted.size());
    std::size_t k = 0;  // Andrew's monotone chain
    for (const auto& p : sorted) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    for (std::size_t i = sorted.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
        hull[k++] = sorted[i];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    Eigen::Vector2d middle = Eigen::Vector2d::Zero();
    for (const auto& p : hull) middle += p;
    if (!hull.empty()) middle /= static_cast<double>(hull.size());
    std::vector<RimPoint> rim;
    for (const auto& p : hull) {
        RimPoint corner;
        corner.alongSight = (p - middle).normalized();
        corner.position = p + 0.5 * spacing * corner.alongSight;
        corner.sigmaAlong = corner.sigmaAcross = 0.5 * spacing;
        rim.push_back(corner);
    }
    return rim;
}

}  // namespace wltcl::core
