#include "wltcl/core/world_frame/reflector_fit.h"

#include <ceres/ceres.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/common/centroid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

using PlainCloud = pcl::PointCloud<pcl::PointXYZ>;

// Retro-reflective foil returns 225-255; paint at most about 130. An automatic threshold below
// this would call paint a board.
constexpr double kMinimumBoardIntensity = 150.0;

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
    throw InputError("board " + name + ": " + problem);
}

std::string metres(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f cm", 100.0 * value);
    return text;
}

PlainCloud::Ptr brightPoints(const Cloud& cloud, const SelectionRegion& region, const ReflectorFitSettings& settings,
                             const std::string& name, double& threshold) {
    std::vector<std::size_t> inside;
    std::vector<float> intensities;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& p = cloud[i];
        if (std::isfinite(p.x) && region.contains(Eigen::Vector3d(p.x, p.y, p.z))) {
            inside.push_back(i);
            intensities.push_back(p.intensity);
        }
    }
    if (inside.empty()) fail(name, "no points inside its selection");
    const float highest = *std::max_element(intensities.begin(), intensities.end());
    threshold = settings.intensityThreshold > 0.0
                    ? settings.intensityThreshold
                    : std::max(otsuThreshold(intensities), kMinimumBoardIntensity);
    PlainCloud::Ptr bright(new PlainCloud);
    for (const auto i : inside)
        if (cloud[i].intensity >= threshold) bright->push_back(pcl::PointXYZ(cloud[i].x, cloud[i].y, cloud[i].z));
    if (bright->size() < settings.minimumPoints) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "only %zu bright points in its selection (at least %zu needed; threshold %.0f, "
                      "brightest %.0f of %zu points)",
                      bright->size(), settings.minimumPoints, threshold, highest, inside.size());
        fail(name, text);
    }
    return bright;
}

double medianNeighbourDistance(const PlainCloud::Ptr& points) {
    pcl::search::KdTree<pcl::PointXYZ> tree;
    tree.setInputCloud(points);
    std::vector<double> distances;
    std::vector<int> indices(2);
    std::vector<float> squared(2);
    for (std::size_t i = 0; i < points->size(); ++i)
        if (tree.nearestKSearch((*points)[i], 2, indices, squared) == 2) distances.push_back(std::sqrt(squared[1]));
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2),
                     distances.end());
    return distances[distances.size() / 2];
}

// The largest cluster; a second one nearly as big elsewhere makes the selection ambiguous.
PlainCloud::Ptr largestCluster(const PlainCloud::Ptr& points, double tolerance, double radius,
                               const std::string& name) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(tolerance);
    extraction.setMinClusterSize(1);
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(points);
    std::vector<pcl::PointIndices> clusters;
    extraction.extract(clusters);  // sorted by size, largest first
    if (clusters.size() > 1 && clusters[1].indices.size() * 2 >= clusters[0].indices.size()) {
        Eigen::Vector4f a, b;
        pcl::compute3DCentroid(*points, clusters[0], a);
        pcl::compute3DCentroid(*points, clusters[1], b);
        if ((a - b).head<3>().norm() > 2.0 * radius)
            fail(name, "two bright objects of similar size in its selection; select the board alone");
    }
    PlainCloud::Ptr cluster(new PlainCloud);
    for (const int i : clusters.at(0).indices) cluster->push_back((*points)[static_cast<std::size_t>(i)]);
    return cluster;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    if (points.size() < 3) return points;
    std::vector<Eigen::Vector2d> hull(2 * points.size());
    std::size_t k = 0;
    for (const auto& p : points) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1);
    return hull;
}

Eigen::Vector2d areaCentroid(const std::vector<Eigen::Vector2d>& hull) {
    double area = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const auto& a = hull[i];
        const auto& b = hull[(i + 1) % hull.size()];
        const double w = a.x() * b.y() - b.x() * a.y();
        area += w;
        sum += w * (a + b);
    }
    if (std::abs(area) < 1e-12) {
        for (const auto& p : hull) sum += p;
        return sum / static_cast<double>(hull.size());
    }
    return sum / (3.0 * area);
}

// Rim points that model the scan pattern. A board on the ground is crossed by rows of samples
// (one per beam angle, running across the line of sight) that are dense along themselves and far
// apart between rows. Each row is a chord of the disc: its two ends, moved out by half the row's
// own spacing (where the true edge lies on average), are points on the rim, so the fit uses the
// dense direction everywhere instead of the sparse edge. Empty when no rows can be told apart.
std::vector<Eigen::Vector2d> rowChordEnds(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& sensor) {
    constexpr std::size_t kMinimumRowPoints = 3;
    constexpr std::size_t kMinimumRows = 3;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    const Eigen::Vector2d radial = (mean - sensor).normalized();
    const Eigen::Vector2d across(-radial.y(), radial.x());
    std::vector<std::pair<double, double>> polar;  // (along the line of sight, across it)
    for (const auto& p : points) polar.emplace_back((p - mean).dot(radial), (p - mean).dot(across));
    std::sort(polar.begin(), polar.end());
    std::vector<double> gaps;
    for (std::size_t i = 1; i < polar.size(); ++i) gaps.push_back(polar[i].first - polar[i - 1].first);
    if (gaps.empty()) return {};
    std::vector<double> sorted = gaps;
    std::sort(sorted.begin(), sorted.end());
    const double rowGap = 0.5 * sorted[sorted.size() * 95 / 100];
    std::vector<Eigen::Vector2d> ends;
    std::size_t rows = 0;
    for (std::size_t begin = 0; begin < polar.size();) {
        std::size_t end = begin + 1;
        while (end < polar.size() && polar[end].first - polar[end - 1].first < rowGap) ++end;
        if (end - begin >= kMinimumRowPoints) {
            std::vector<double> acrossValues;
            double along = 0.0;
            for (std::size_t i = begin; i < end; ++i) {
                acrossValues.push_back(polar[i].second);
                along += polar[i].first;
            }
            along /= static_cast<double>(end - begin);
            std::sort(acrossValues.begin(), acrossValues.end());
            std::vector<double> steps;
            for (std::size_t i = 1; i < acrossValues.size(); ++i) steps.push_back(acrossValues[i] - acrossValues[i - 1]);
            std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
            const double half = 0.5 * steps[steps.size() / 2];
            ends.push_back(mean + along * radial + (acrossValues.front() - half) * across);
            ends.push_back(mean + along * radial + (acrossValues.back() + half) * across);
            ++rows;
        }
        begin = end;
    }
    if (rows < kMinimumRows) return {};
    return ends;
}

struct RimResidual {
    Eigen::Vector2d point;
    double radius;
    template <typename T>
    bool operator()(const T* centre, T* residual) const {
        const T dx = T(point.x()) - centre[0];
        const T dy = T(point.y()) - centre[1];
        residual[0] = ceres::sqrt(dx * dx + dy * dy + T(1e-12)) - T(radius);
        return true;
    }
};

// Consensus first (RANSAC over every pair of rim points, which are few, so it is exhaustive and
// deterministic): each pair gives the two centres at the known radius from both; the centre with
// most rim points near its circle wins, and only those points go on to the least-squares fit.
std::vector<Eigen::Vector2d> circleConsensus(const std::vector<Eigen::Vector2d>& rim, double radius, double tolerance,
                                             Eigen::Vector2d& centre) {
    std::size_t bestCount = 0;
    centre = areaCentroid(rim);
    for (std::size_t i = 0; i < rim.size(); ++i)
        for (std::size_t j = i + 1; j < rim.size(); ++j) {
            const Eigen::Vector2d middle = 0.5 * (rim[i] + rim[j]), chord = rim[j] - rim[i];
            const double half = 0.5 * chord.norm();
            if (half < 1e-6 || half > radius) continue;
            const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
            const double offset = std::sqrt(radius * radius - half * half);
            for (const double side : {1.0, -1.0}) {
                const Eigen::Vector2d candidate = middle + side * offset * normal;
                std::size_t count = 0;
                for (const auto& p : rim) count += std::abs((p - candidate).norm() - radius) < tolerance;
                if (count > bestCount) {
                    bestCount = count;
                    centre = candidate;
                }
            }
        }
    std::vector<Eigen::Vector2d> inliers;
    for (const auto& p : rim)
        if (std::abs((p - centre).norm() - radius) < tolerance) inliers.push_back(p);
    if (inliers.size() < 3) inliers = rim;
    return inliers;
}

// The circle of known radius that best fits the rim points, from a starting centre.
Eigen::Vector2d fitKnownCircle(const std::vector<Eigen::Vector2d>& rim, double radius, const Eigen::Vector2d& start) {
    double centre[2] = {start.x(), start.y()};
    ceres::Problem problem;
    for (const auto& p : rim)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RimResidual, 1, 2>(new RimResidual{p, radius}),
                                 new ceres::HuberLoss(0.02), centre);
    ceres::Solver::Options options;
    options.max_num_iterations = 50;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    return {centre[0], centre[1]};
}

}  // namespace

double otsuThreshold(const std::vector<float>& intensities) {
    std::array<double, 256> histogram{};
    for (const float v : intensities) histogram[static_cast<std::size_t>(std::clamp(v, 0.0f, 255.0f))] += 1.0;
    const double total = static_cast<double>(intensities.size());
    double sumAll = 0.0;
    for (int i = 0; i < 256; ++i) sumAll += i * histogram[static_cast<std::size_t>(i)];
    double weightLow = 0.0, sumLow = 0.0, best = -1.0;
    int threshold = 0;
    for (int t = 0; t < 256; ++t) {
        weightLow += histogram[static_cast<std::size_t>(t)];
        sumLow += t * histogram[static_cast<std::size_t>(t)];
        const double weightHigh = total - weightLow;
        if (weightLow == 0.0 || weightHigh == 0.0) continue;
        const double meanLow = sumLow / weightLow, meanHigh = (sumAll - sumLow) / weightHigh;
        const double between = weightLow * weightHigh * (meanLow - meanHigh) * (meanLow - meanHigh);
        if (between > best) {
            best = between;
            threshold = t + 1;
        }
    }
    return threshold;
}

ReflectorFit fitReflector(const Cloud& cloud, const SelectionRegion& region, const ReflectorFitSettings& settings,
                          const std::string& name) {
    ReflectorFit fit;
    const PlainCloud::Ptr bright = brightPoints(cloud, region, settings, name, fit.threshold);
    const double spacing = medianNeighbourDistance(bright);
    const PlainCloud::Ptr board =
        largestCluster(bright, std::max(0.05, 4.0 * spacing), settings.nominalRadius, name);

    pcl::SACSegmentation<pcl::PointXYZ> segmentation;
    segmentation.setModelType(pcl::SACMODEL_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setDistanceThreshold(settings.planeTolerance);
    segmentation.setMaxIterations(500);
    segmentation.setInputCloud(board);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients plane;
    segmentation.segment(inliers, plane);
    if (inliers.indices.size() < settings.minimumPoints)
        fail(name, "its bright points do not lie on a plane (" + std::to_string(inliers.indices.size()) +
                       " of " + std::to_string(board->size()) + " within " + metres(settings.planeTolerance) + ")");

    fit.normal = Eigen::Vector3d(plane.values[0], plane.values[1], plane.values[2]).normalized();
    const Eigen::Vector3d u = fit.normal.unitOrthogonal();
    const Eigen::Vector3d v = fit.normal.cross(u);
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (const int i : inliers.indices) origin += (*board)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
    origin /= static_cast<double>(inliers.indices.size());
    origin -= fit.normal * fit.normal.dot(origin) + fit.normal * plane.values[3];  // onto the plane
    std::vector<Eigen::Vector2d> planar;
    for (const int i : inliers.indices) {
        const Eigen::Vector3d d = (*board)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - origin;
        planar.emplace_back(d.dot(u), d.dot(v));
    }
    const Eigen::Vector3d sensor = settings.sensorOrigin - origin;
    auto rim = rowChordEnds(planar, Eigen::Vector2d(sensor.dot(u), sensor.dot(v)));
    if (rim.empty()) rim = convexHull(planar);
    if (rim.size() < 3) fail(name, "its points do not span an area");
    Eigen::Vector2d consensusCentre;
    const auto rimInliers = circleConsensus(rim, settings.nominalRadius, std::max(0.01, spacing), consensusCentre);
    const Eigen::Vector2d centre = fitKnownCircle(rimInliers, settings.nominalRadius, consensusCentre);
    fit.centre = origin + centre.x() * u + centre.y() * v;

    double squares = 0.0;
    for (const auto& p : rim) squares += std::pow((p - centre).norm() - settings.nominalRadius, 2);
    fit.residual = std::sqrt(squares / static_cast<double>(rim.size()));
    fit.pointCount = inliers.indices.size();
    fit.spacing = spacing;
    // Rim points sit up to one sample spacing inside the true edge; the fit averages that over
    // the rim, independently enough to shrink it by the square root of their count.
    fit.uncertainty = 0.5 * spacing / std::sqrt(static_cast<double>(rim.size()));
    double farthest = 0.0;
    for (const auto& p : planar) farthest = std::max(farthest, (p - centre).norm());
    if (farthest > 1.3 * settings.nominalRadius)
        fit.warnings.push_back("board " + name + ": bright points reach " + metres(farthest) +
                               " from the centre, more than the board's radius; check the selection");
    if (fit.pointCount < settings.trustedPoints)
        fit.warnings.push_back("board " + name + ": only " + std::to_string(fit.pointCount) +
                               " points; its centre is uncertain by about " + metres(fit.uncertainty) +
                               " (use a high-resolution sweep or accumulate sweeps)");
    return fit;
}

}  // namespace wltcl::core
