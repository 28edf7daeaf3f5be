#include "wltcl/core/world_frame/reflector_fit.h"

#include <ceres/ceres.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/common/centroid.h>
#include <Eigen/Eigenvalues>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/world_frame/board_rim.h"
#include "wltcl/core/world_frame/known_circle_fit.h"

namespace wltcl::core {
namespace {

using PlainCloud = pcl::PointCloud<pcl::PointXYZ>;

// Retro-reflective foil returns 225-255; paint at most about 130. An automatic threshold below
// this would call paint a board.
constexpr double kMinimumBoardIntensity = 150.0;
// Fewer points on the largest plane than this beyond the board's own and the ground is not told
// from the board.
constexpr std::size_t kMinimumGroundPoints = 30;

// Whether points left out of a board are worth the engineer's attention: a stray point or two is
// range noise, not an object.
bool noticeable(std::size_t leftOut, std::size_t kept) { return leftOut >= 3 && leftOut * 50 >= kept; }

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
    throw InputError("board " + name + ": " + problem);
}

std::string metres(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f cm", 100.0 * value);
    return text;
}

PlainCloud::Ptr brightPoints(const Cloud& cloud, const SelectionRegion& region, const ReflectorFitSettings& settings,
                             const std::string& name, double& threshold, PlainCloud& everything) {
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
    for (const auto i : inside) everything.push_back(pcl::PointXYZ(cloud[i].x, cloud[i].y, cloud[i].z));
    for (const auto i : inside)
        if (cloud[i].intensity >= threshold) bright->push_back(pcl::PointXYZ(cloud[i].x, cloud[i].y, cloud[i].z));
    if (bright->size() < settings.minimumPoints) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "only %zu bright points in its selection (at least %zu needed; threshold %.0f, "
                      "the brightest of its %zu points %.0f)",
                      bright->size(), settings.minimumPoints, threshold, inside.size(), highest);
        fail(name, text);
    }
    return bright;
}

// The plane most points of the selection lie on, the ground around the board, when it holds
// enough points to be told from the board itself.
std::optional<Eigen::Vector4d> groundPlane(const PlainCloud& everything, std::size_t boardPoints, double tolerance) {
    if (everything.size() < boardPoints + kMinimumGroundPoints) return std::nullopt;
    PlainCloud::Ptr points(new PlainCloud(everything));
    pcl::SACSegmentation<pcl::PointXYZ> segmentation;
    segmentation.setModelType(pcl::SACMODEL_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setDistanceThreshold(tolerance);
    segmentation.setMaxIterations(200);
    segmentation.setInputCloud(points);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    segmentation.segment(inliers, coefficients);
    if (inliers.indices.size() < boardPoints + kMinimumGroundPoints) return std::nullopt;
    Eigen::Vector4d plane(coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]);
    return plane / plane.head<3>().norm();
}

// Boards lie on the ground: bright points above it (a sign on a post, a vest, a tail light) are
// not the board. A board tilted towards the scanner is not on the ground either, so when too few
// bright points are on it every bright point stays.
PlainCloud::Ptr brightOnTheGround(const PlainCloud::Ptr& bright, const PlainCloud& everything,
                                  const ReflectorFitSettings& settings, const std::string& name,
                                  std::vector<std::string>& warnings) {
    const auto ground = groundPlane(everything, bright->size(), settings.planeTolerance);
    if (!ground) return bright;
    PlainCloud::Ptr kept(new PlainCloud);
    for (const auto& p : *bright)
        if (std::abs(ground->head<3>().dot(p.getVector3fMap().cast<double>()) + (*ground)[3]) <= settings.planeTolerance)
            kept->push_back(p);
    if (kept->size() < settings.minimumPoints) return bright;
    if (noticeable(bright->size() - kept->size(), kept->size()))
        warnings.push_back("board " + name + ": " + std::to_string(bright->size() - kept->size()) +
                           " bright points above the ground were left out (a sign or something reflective in the "
                           "box?)");
    return kept;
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

// Whether a cluster is shaped like a disc of the radius seen by a few rows at least: as wide
// across as a quarter radius (a strip of tape is not) and no longer than the disc.
bool boardShaped(const PlainCloud& points, const pcl::PointIndices& cluster, double radius) {
    Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
    Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
    pcl::computeMeanAndCovarianceMatrix(points, cluster.indices, covariance, centroid);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(covariance);
    const Eigen::Vector3f spread = solver.eigenvalues().cwiseMax(0.0f).cwiseSqrt();  // ascending
    return spread[1] >= 0.25 * radius && spread[2] <= 0.75 * radius;
}

// The board among the bright clusters: shape before size, because a stray reflector (tape, a
// strip on a kerb) near a far board can hold more points than the board. Of the clusters shaped
// like the board, the largest; when none is, the largest of all. Two candidates of similar size
// far apart and alike in shape make the selection ambiguous.
PlainCloud::Ptr boardCluster(const PlainCloud::Ptr& points, double tolerance, double radius, std::size_t minimumPoints,
                             const std::string& name) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(tolerance);
    extraction.setMinClusterSize(1);
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(points);
    std::vector<pcl::PointIndices> clusters;
    extraction.extract(clusters);  // sorted by size, largest first
    std::vector<std::size_t> shaped;
    for (std::size_t i = 0; i < clusters.size() && clusters[i].indices.size() >= minimumPoints; ++i)
        if (boardShaped(*points, clusters[i], radius)) shaped.push_back(i);
    const std::vector<std::size_t> candidates = shaped.empty() ? std::vector<std::size_t>{0} : shaped;
    const std::size_t chosen = candidates.front();
    const std::size_t rival = shaped.empty() ? 1 : (shaped.size() > 1 ? shaped[1] : clusters.size());
    if (rival < clusters.size() && clusters[rival].indices.size() * 2 >= clusters[chosen].indices.size()) {
        Eigen::Vector4f a, b;
        pcl::compute3DCentroid(*points, clusters[chosen], a);
        pcl::compute3DCentroid(*points, clusters[rival], b);
        if ((a - b).head<3>().norm() > 2.0 * radius)
            fail(name, "two bright objects of similar size in its selection; select the board alone");
    }
    PlainCloud::Ptr cluster(new PlainCloud);
    for (const int i : clusters.at(chosen).indices) cluster->push_back((*points)[static_cast<std::size_t>(i)]);
    return cluster;
}

// The board's plane through its bright points (RANSAC); points off it (a sign on a post, a
// person's vest) are left out.
std::vector<Eigen::Vector3d> pointsOnPlane(const PlainCloud::Ptr& board, const ReflectorFitSettings& settings,
                                           const std::string& name, Eigen::Vector4d& plane,
                                           std::vector<std::string>& warnings) {
    pcl::SACSegmentation<pcl::PointXYZ> segmentation;
    segmentation.setModelType(pcl::SACMODEL_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setDistanceThreshold(settings.planeTolerance);
    segmentation.setMaxIterations(500);
    segmentation.setInputCloud(board);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    segmentation.segment(inliers, coefficients);
    if (inliers.indices.size() < settings.minimumPoints)
        fail(name, "only " + std::to_string(inliers.indices.size()) + " of its " + std::to_string(board->size()) +
                       " bright points lie on one plane within " + metres(settings.planeTolerance) + " (at least " +
                       std::to_string(settings.minimumPoints) + " needed)");
    if (noticeable(board->size() - inliers.indices.size(), inliers.indices.size()))
        warnings.push_back("board " + name + ": " + std::to_string(board->size() - inliers.indices.size()) +
                           " bright points off the board's plane were left out (something reflective above it?)");
    plane = Eigen::Vector4d(coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]);
    plane /= plane.head<3>().norm();
    std::vector<Eigen::Vector3d> points;
    for (const int i : inliers.indices) points.push_back((*board)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>());
    return points;
}

// The board's points in plane coordinates (u, v about `origin`) with each ray's angle from the
// normal, which is constant along a row of the scan pattern.
BoardSamples samplesInPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                            const Eigen::Vector3d& normal, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& sensor) {
    BoardSamples samples;
    for (const auto& p : points) {
        const Eigen::Vector3d d = p - origin;
        samples.points.emplace_back(d.dot(u), d.dot(v));
        samples.beamAngles.push_back(std::acos(std::clamp(std::abs((p - sensor).normalized().dot(normal)), 0.0, 1.0)));
    }
    const Eigen::Vector3d foot = sensor - origin;
    samples.sensorFoot = Eigen::Vector2d(foot.dot(u), foot.dot(v));
    return samples;
}

KnownCircleFit fitRim(const BoardSamples& samples, double radius, double spacing, bool& fromRows) {
    auto rim = rimFromScanRows(samples);
    fromRows = !rim.empty();
    if (!fromRows) rim = rimFromHull(samples.points, spacing);
    return fitKnownCircle(rim, radius);
}

// Without rows, the hull's corners sit up to a spacing inside the edge on the side seen most, and
// where the board was seen over less than its diameter along the sight, the centre may lie
// anywhere in what is missing.
double hullSigma(const KnownCircleFit& circle, const BoardSamples& samples, double radius, double spacing) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : samples.points) mean += p;
    mean /= static_cast<double>(samples.points.size());
    const Eigen::Vector2d sight = (mean - samples.sensorFoot).normalized();
    double nearest = 1e9, farthest = -1e9;
    for (const auto& p : samples.points) {
        nearest = std::min(nearest, (p - samples.sensorFoot).dot(sight));
        farthest = std::max(farthest, (p - samples.sensorFoot).dot(sight));
    }
    const double unseen = std::max(0.0, 2.0 * radius - (farthest - nearest) - spacing);
    return std::sqrt(circle.sigma() * circle.sigma() + std::pow(0.25 * spacing, 2) + unseen * unseen / 12.0);
}

// Where a disc of the board's radius covers most samples: a stray reflector beside the board
// cannot pull it, because a disc reaching the stray loses more of the board than it gains. Ties
// (a board seen over less than its diameter) are settled by their middle.
Eigen::Vector2d coverageCentre(const BoardSamples& samples, double radius, double reach) {
    constexpr std::size_t kCountedPoints = 600;
    const std::size_t stride = std::max<std::size_t>(1, samples.points.size() / kCountedPoints);
    Eigen::Vector2d low = samples.points.front(), high = low;
    for (const auto& p : samples.points) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    // At most 200 x 200 candidates, however deep a selection frustum reaches.
    const double step = std::max(std::clamp(0.1 * radius, 0.005, 0.02), (high - low).maxCoeff() / 200.0);
    std::size_t best = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double ties = 0.0;
    for (double x = low.x(); x <= high.x(); x += step)
        for (double y = low.y(); y <= high.y(); y += step) {
            const Eigen::Vector2d candidate(x, y);
            std::size_t count = 0;
            for (std::size_t i = 0; i < samples.points.size(); i += stride)
                count += (samples.points[i] - candidate).squaredNorm() <= reach * reach;
            if (count > best) {
                best = count;
                sum.setZero();
                ties = 0.0;
            }
            if (count == best) {
                sum += candidate;
                ties += 1.0;
            }
        }
    return ties > 0.0 ? Eigen::Vector2d(sum / ties) : Eigen::Vector2d(0.5 * (low + high));
}

// Keeps the samples within the board's radius (and a margin for the sampling) of `centre`.
BoardSamples onTheBoard(const BoardSamples& samples, const Eigen::Vector2d& centre, double reach) {
    BoardSamples kept;
    kept.sensorFoot = samples.sensorFoot;
    for (std::size_t i = 0; i < samples.points.size(); ++i)
        if ((samples.points[i] - centre).norm() <= reach) {
            kept.points.push_back(samples.points[i]);
            kept.beamAngles.push_back(samples.beamAngles[i]);
        }
    return kept;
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
    PlainCloud everything;
    const PlainCloud::Ptr bright =
        brightOnTheGround(brightPoints(cloud, region, settings, name, fit.threshold, everything), everything, settings,
                          name, fit.warnings);
    const double spacing = medianNeighbourDistance(bright);
    // Rows of a far board lie up to a diameter apart along the sight: they are one object.
    const PlainCloud::Ptr board =
        boardCluster(bright, std::max({0.05, 4.0 * spacing, 2.0 * settings.nominalRadius}), settings.nominalRadius,
                     settings.minimumPoints, name);
    if (board->size() < settings.minimumPoints)
        fail(name, "only " + std::to_string(board->size()) + " bright points lie together (at least " +
                       std::to_string(settings.minimumPoints) + " needed; " + std::to_string(bright->size()) +
                       " bright points in its selection)");
    Eigen::Vector4d plane;
    const std::vector<Eigen::Vector3d> onPlane = pointsOnPlane(board, settings, name, plane, fit.warnings);

    fit.normal = plane.head<3>();
    const Eigen::Vector3d u = fit.normal.unitOrthogonal(), v = fit.normal.cross(u);
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (const auto& p : onPlane) origin += p;
    origin /= static_cast<double>(onPlane.size());
    origin -= fit.normal * (fit.normal.dot(origin) + plane[3]);  // onto the plane
    const BoardSamples all = samplesInPlane(onPlane, origin, fit.normal, u, v, settings.sensorOrigin);
    // Bright points beyond the board's edge (reflective tape, a sign lying near it) are not the
    // board: the fit sees only what a disc of its radius covers.
    const double reach = settings.nominalRadius + std::max(0.02, spacing);
    const BoardSamples kept =
        onTheBoard(all, coverageCentre(all, settings.nominalRadius, settings.nominalRadius + std::max(0.01, 0.5 * spacing)), reach);
    if (kept.points.size() < settings.minimumPoints)
        fail(name, "only " + std::to_string(kept.points.size()) + " of its " + std::to_string(all.points.size()) +
                       " bright points lie on one disc of radius " + metres(settings.nominalRadius) +
                       " (at least " + std::to_string(settings.minimumPoints) +
                       " needed); check the radius and that the box holds the board");
    if (noticeable(all.points.size() - kept.points.size(), kept.points.size()))
        fit.warnings.push_back("board " + name + ": " + std::to_string(all.points.size() - kept.points.size()) +
                               " bright points beyond the board's edge were left out (reflective tape or a sign in "
                               "the box?)");
    bool fromRows = false;
    const KnownCircleFit circle = fitRim(kept, settings.nominalRadius, spacing, fromRows);
    fit.centre = origin + circle.centre.x() * u + circle.centre.y() * v;
    fit.residual = circle.residualRms;
    fit.pointCount = kept.points.size();
    fit.spacing = spacing;
    fit.uncertainty = fromRows ? circle.sigma() : hullSigma(circle, kept, settings.nominalRadius, spacing);
    if (fit.uncertainty > 0.5 * settings.nominalRadius)
        fail(name, "its edge is seen too little to place it (centre uncertain by " + metres(fit.uncertainty) +
                       "); sweep it in detail, move it nearer the scanner or tilt it towards the scanner");
    if (fit.uncertainty > settings.warnedUncertainty)
        fit.warnings.push_back("board " + name + ": centre uncertain by " + metres(fit.uncertainty) + " (" +
                               std::to_string(fit.pointCount) +
                               " points); sweep the board in detail or accumulate sweeps, or move it nearer the "
                               "scanner or tilt it towards the scanner");
    return fit;
}

}  // namespace wltcl::core
