#include "wltcl/core/calibration/platform_calibration.h"

#include <ceres/ceres.h>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/json_document.h"

namespace wltcl::core {
namespace {

struct BoardPoint {
    double range, theta, phi;
    std::uint64_t line;  // sweep index << 32 | scan-line id
};

// Q(phi) Rz(wz) Ry(wy) Rx(wx) v, templated for autodiff.
template <typename T>
void rotateIntoPlatform(const T* w, double phi, const T* v, T* out) {
    const T cx = cos(w[0]), sx = sin(w[0]), cy = cos(w[1]), sy = sin(w[1]), cz = cos(w[2]), sz = sin(w[2]);
    const T a[3] = {v[0], cx * v[1] - sx * v[2], sx * v[1] + cx * v[2]};  // Rx
    const T b[3] = {cy * a[0] + sy * a[2], a[1], -sy * a[0] + cy * a[2]}; // Ry
    const T c[3] = {cz * b[0] - sz * b[1], sz * b[0] + cz * b[1], b[2]};  // Rz
    const T cp = T(std::cos(phi)), sp = T(std::sin(phi));
    out[0] = cp * c[0] + sp * c[2];
    out[1] = c[1];
    out[2] = -sp * c[0] + cp * c[2];
}

// p = Q(phi) (R_w q + t) = Q(phi) R_w q + Q(phi) t.
template <typename T>
void platformPointOf(const T* w, const T* t, const BoardPoint& s, T* p) {
    const T q[3] = {T(s.range * std::sin(s.theta)), T(s.range * std::cos(s.theta)), T(0.0)};
    T rotated[3];
    rotateIntoPlatform(w, s.phi, q, rotated);
    const T cp = T(std::cos(s.phi)), sp = T(std::sin(s.phi));
    p[0] = rotated[0] + cp * t[0] + sp * t[2];
    p[1] = rotated[1] + t[1];
    p[2] = rotated[2] - sp * t[0] + cp * t[2];
}

// Kang & Doh's rotation cost: the direction of a scan line's points on a board, rotated into
// the platform, is perpendicular to the board's normal. Independent of t.
struct LineOnPlane {
    double direction[3];  // in the LiDAR's scan plane
    double phi;
    template <typename T>
    bool operator()(const T* w, const T* normal, T* residual) const {
        const T d[3] = {T(direction[0]), T(direction[1]), T(direction[2])};
        T rotated[3];
        rotateIntoPlatform(w, phi, d, rotated);
        residual[0] = normal[0] * rotated[0] + normal[1] * rotated[1] + normal[2] * rotated[2];
        return true;
    }
};

// One direction per scan line with enough points on the board: the principal axis of the
// line's points in the scan plane.
std::vector<LineOnPlane> lineDirections(const std::vector<BoardPoint>& points) {
    constexpr std::size_t kMinimumLinePoints = 5;
    std::vector<LineOnPlane> lines;
    for (std::size_t begin = 0; begin < points.size();) {
        std::size_t end = begin;
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        double phi = 0.0;
        while (end < points.size() && points[end].line == points[begin].line) {
            mean += Eigen::Vector2d(points[end].range * std::sin(points[end].theta), points[end].range * std::cos(points[end].theta));
            phi += points[end].phi;
            ++end;
        }
        const std::size_t n = end - begin;
        if (n >= kMinimumLinePoints) {
            mean /= static_cast<double>(n);
            Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
            for (std::size_t i = begin; i < end; ++i) {
                const Eigen::Vector2d d =
                    Eigen::Vector2d(points[i].range * std::sin(points[i].theta), points[i].range * std::cos(points[i].theta)) - mean;
                covariance += d * d.transpose();
            }
            const Eigen::Vector2d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvectors().col(1);
            lines.push_back({{axis.x(), axis.y(), 0.0}, phi / static_cast<double>(n)});
        }
        begin = end;
    }
    return lines;
}

// The decoupled first stage: w from the line directions alone, before t is touched.
void solveRotation(std::vector<struct Board>& boards, double* w);

struct PointToPlane {
    BoardPoint sample;
    template <typename T>
    bool operator()(const T* w, const T* t, const T* normal, const T* offset, T* residual) const {
        T p[3];
        platformPointOf(w, t, sample, p);
        residual[0] = normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2] - offset[0];
        return true;
    }
};

constexpr double kPlanarityAngleBound = 3.0 * M_PI / 180.0;
constexpr double kPlanarityOffsetBound = 0.05;

// A weak pull towards the starting guess: 1 mm of residual per degree and per 10 mm, so it only
// decides directions the boards leave free.
struct Prior {
    LidarMounting initial;
    template <typename T>
    bool operator()(const T* w, const T* t, T* residual) const {
        for (int i = 0; i < 3; ++i) {
            residual[i] = (w[i] - T(initial.rotation[i])) * T(0.001 * 180.0 / M_PI);
            residual[3 + i] = (t[i] - T(initial.translation[i])) * T(0.1);
        }
        return true;
    }
};

struct Board {
    std::vector<BoardPoint> points;
    double normal[3] = {0, 0, 1};
    double offset = 0.0;
};

std::vector<Board> collectBoards(const std::vector<RawSweep>& sweeps, const std::vector<SelectionRegion>& regions,
                                 const CalibrationSettings& settings) {
    std::vector<Board> boards(regions.size());
    for (std::uint64_t sweepIndex = 0; sweepIndex < sweeps.size(); ++sweepIndex) {
        const RawSweep& sweep = sweeps[sweepIndex];
        const std::vector<double> phi = interpolateAngles(sweep, settings.assembly);
        for (std::size_t i = 0; i < sweep.samples.size(); ++i) {
            const RawSample& s = sweep.samples[i];
            if (std::isnan(phi[i]) || s.range < settings.assembly.minimumRange) continue;
            const Eigen::Vector3d p = platformPoint(s.range, s.theta, phi[i], settings.initial);
            for (std::size_t b = 0; b < regions.size(); ++b)
                if (regions[b].contains(p)) {
                    boards[b].points.push_back({s.range, s.theta, phi[i], (sweepIndex << 32) | s.line});
                    break;
                }
        }
    }
    for (std::size_t b = 0; b < boards.size(); ++b)
        if (boards[b].points.size() < settings.minimumBoardPoints)
            throw InputError("board " + std::to_string(b + 1) + ": " + std::to_string(boards[b].points.size()) +
                             " points in its box, at least " + std::to_string(settings.minimumBoardPoints) +
                             " needed");
    return boards;
}

std::vector<Eigen::Vector3d> pointsOf(const Board& board, const LidarMounting& m) {
    std::vector<Eigen::Vector3d> points;
    for (const auto& s : board.points) points.push_back(platformPoint(s.range, s.theta, s.phi, m));
    return points;
}

// Least-squares plane of a point set: normal (smallest eigenvector) and offset.
std::pair<Eigen::Vector3d, double> fitPlane(const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d normal = solver.eigenvectors().col(0);
    return {normal, normal.dot(mean)};
}

double planeRms(const std::vector<Eigen::Vector3d>& points) {
    const auto [normal, offset] = fitPlane(points);
    double squares = 0.0;
    for (const auto& p : points) squares += std::pow(normal.dot(p) - offset, 2);
    return std::sqrt(squares / static_cast<double>(points.size()));
}

// The paper's Fig. 11 check: the halves of a 360 deg sweep seen from the two sides of the fan
// must give the same plane. RMS distance of each half's points to the other half's plane.
double halfOverlap(const Board& board, const LidarMounting& m) {
    std::vector<Eigen::Vector3d> first, second;
    for (const auto& s : board.points)
        (s.theta < M_PI ? first : second).push_back(platformPoint(s.range, s.theta, s.phi, m));
    if (first.size() < 10 || second.size() < 10) return std::numeric_limits<double>::quiet_NaN();
    auto across = [](const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& other) {
        const auto [normal, offset] = fitPlane(other);
        double squares = 0.0;
        for (const auto& p : points) squares += std::pow(normal.dot(p) - offset, 2);
        return squares / static_cast<double>(points.size());
    };
    return std::sqrt(0.5 * (across(first, second) + across(second, first)));
}

void describe(const std::vector<Board>& boards, const LidarMounting& m, bool after, CalibrationResult& result) {
    double squares = 0.0, overlap = 0.0;
    std::size_t count = 0, overlaps = 0;
    result.boards.resize(boards.size());
    for (std::size_t b = 0; b < boards.size(); ++b) {
        const auto points = pointsOf(boards[b], m);
        const double rms = planeRms(points), half = halfOverlap(boards[b], m);
        (after ? result.boards[b].rmsAfter : result.boards[b].rmsBefore) = rms;
        (after ? result.boards[b].overlapAfter : result.boards[b].overlapBefore) = half;
        result.boards[b].points = points.size();
        squares += rms * rms * static_cast<double>(points.size());
        count += points.size();
        if (!std::isnan(half)) {
            overlap += half;
            ++overlaps;
        }
    }
    (after ? result.rmsAfter : result.rmsBefore) = std::sqrt(squares / static_cast<double>(count));
    (after ? result.overlapAfter : result.overlapBefore) = overlaps ? overlap / static_cast<double>(overlaps) : 0.0;
}

void checkGeometry(std::vector<Board>& boards, const CalibrationSettings& settings) {
    // (planarity-only runs accept any geometry: they promise nothing about observability)
    bool anyUseful = false;
    for (auto& board : boards) {
        const auto [normal, offset] = fitPlane(pointsOf(board, settings.initial));
        for (int i = 0; i < 3; ++i) board.normal[i] = normal[i];
        board.offset = offset;
        anyUseful = anyUseful || std::abs(normal.y()) < settings.maximumAxisCosine;
    }
    if (!anyUseful && !settings.planarityOnly)
        throw InputError(
            "degenerate board set: every board's normal is nearly parallel to the platform axis, so the "
            "mounting cannot be observed; stand boards upright around the platform");
}

void solveRotation(std::vector<Board>& boards, double* w) {
    ceres::Problem problem;
    for (auto& board : boards) {
        for (const LineOnPlane& line : lineDirections(board.points))
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LineOnPlane, 1, 3, 3>(new LineOnPlane(line)),
                                     new ceres::HuberLoss(0.05), w, board.normal);
        if (problem.HasParameterBlock(board.normal)) problem.SetManifold(board.normal, new ceres::SphereManifold<3>());
    }
    if (!problem.HasParameterBlock(w)) return;
    problem.SetManifold(w, new ceres::SubsetManifold(3, {1}));
    ceres::Solver::Options options;
    options.max_num_iterations = 50;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
}

}  // namespace

CalibrationResult calibratePlatform(const std::vector<RawSweep>& sweeps, const std::vector<SelectionRegion>& regions,
                                    const CalibrationSettings& settings) {
    if (sweeps.empty()) throw InputError("no raw sweeps given");
    if (regions.size() < (settings.planarityOnly ? 1u : 3u))
        throw InputError("at least 3 boards are needed, got " + std::to_string(regions.size()));
    std::vector<Board> boards = collectBoards(sweeps, regions, settings);
    checkGeometry(boards, settings);
    CalibrationResult result;
    describe(boards, settings.initial, false, result);

    double w[3], t[3];
    for (int i = 0; i < 3; ++i) {
        w[i] = settings.initial.rotation[i];
        t[i] = settings.initial.translation[i];
    }
    if (!settings.planarityOnly) {
        solveRotation(boards, w);
        result.rotationStage = Eigen::Vector3d(w[0], w[1], w[2]);
    }
    ceres::Problem problem;
    std::size_t residuals = 0;
    for (auto& board : boards) {
        for (const auto& sample : board.points) {
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointToPlane, 1, 3, 3, 3, 1>(new PointToPlane{sample}),
                                     new ceres::HuberLoss(settings.robustLoss), w, t, board.normal, &board.offset);
            ++residuals;
        }
        problem.SetManifold(board.normal, new ceres::SphereManifold<3>());
    }
    problem.SetManifold(w, new ceres::SubsetManifold(3, {1}));
    problem.SetManifold(t, new ceres::SubsetManifold(3, {1}));
    if (settings.planarityOnly) {
        // A short sweep of one board cannot tell a mounting from a tilted scan plane laid onto
        // the board; bounds keep the solution near the mechanical design.
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 6, 3, 3>(new Prior{settings.initial}), nullptr, w, t);
        for (int i : {0, 2}) {
            problem.SetParameterLowerBound(w, i, w[i] - kPlanarityAngleBound);
            problem.SetParameterUpperBound(w, i, w[i] + kPlanarityAngleBound);
            problem.SetParameterLowerBound(t, i, t[i] - kPlanarityOffsetBound);
            problem.SetParameterUpperBound(t, i, t[i] + kPlanarityOffsetBound);
        }
    }

    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_SCHUR;
    options.max_num_iterations = 100;
    options.num_threads = 2;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (!summary.IsSolutionUsable()) throw InputError("calibration did not converge: " + summary.message);
    result.iterations = static_cast<int>(summary.iterations.size());
    result.mounting.rotation = Eigen::Vector3d(w[0], w[1], w[2]);
    result.mounting.translation = Eigen::Vector3d(t[0], t[1], t[2]);

    if (settings.planarityOnly) {
        result.observable = false;
        result.sigma.fill(std::numeric_limits<double>::quiet_NaN());
        describe(boards, result.mounting, true, result);
        return result;
    }
    ceres::Covariance::Options covarianceOptions;
    covarianceOptions.algorithm_type = ceres::DENSE_SVD;
    covarianceOptions.null_space_rank = -1;
    covarianceOptions.min_reciprocal_condition_number = 1e-12;
    ceres::Covariance covariance(covarianceOptions);
    const std::vector<std::pair<const double*, const double*>> blocks = {{w, w}, {t, t}};
    if (!covariance.Compute(blocks, &problem))
        throw InputError("degenerate board set: the mounting is not observable from these boards (rank-deficient covariance)");
    // Residuals are in metres, not whitened: scale by the residual variance.
    const double dof = std::max<double>(1.0, static_cast<double>(residuals) - (4.0 + 3.0 * boards.size()));
    const double variance = 2.0 * summary.final_cost / dof;
    double cw[2 * 2], ct[2 * 2];
    covariance.GetCovarianceBlockInTangentSpace(w, w, cw);
    covariance.GetCovarianceBlockInTangentSpace(t, t, ct);
    result.sigma = {std::sqrt(variance * cw[0]), std::sqrt(variance * cw[3]), std::sqrt(variance * ct[0]),
                    std::sqrt(variance * ct[3])};
    describe(boards, result.mounting, true, result);
    return result;
}

std::string calibrationToJson(const CalibrationResult& r, const std::string& id, const std::string& created) {
    using Json = nlohmann::json;
    const double deg = 180.0 / M_PI;
    Json boards = Json::array();
    for (const auto& b : r.boards)
        boards.push_back({{"points", b.points},
                          {"rms_before_m", b.rmsBefore},
                          {"rms_after_m", b.rmsAfter},
                          {"overlap_before_m", std::isnan(b.overlapBefore) ? Json(nullptr) : Json(b.overlapBefore)},
                          {"overlap_after_m", std::isnan(b.overlapAfter) ? Json(nullptr) : Json(b.overlapAfter)}});
    const Json document = {
        {"format", "wltcl-calibration"},
        {"version", 1},
        {"id", id},
        {"created", created},
        {"w_deg", {r.mounting.rotation.x() * deg, r.mounting.rotation.y() * deg, r.mounting.rotation.z() * deg}},
        {"t_mm", {r.mounting.translation.x() * 1e3, r.mounting.translation.y() * 1e3, r.mounting.translation.z() * 1e3}},
        {"sigma", {{"w_x_deg", r.sigma[0] * deg}, {"w_z_deg", r.sigma[1] * deg}, {"t_x_mm", r.sigma[2] * 1e3}, {"t_z_mm", r.sigma[3] * 1e3}}},
        {"held_not_estimated", r.held},
        {"w_after_rotation_stage_deg", {r.rotationStage.x() * deg, r.rotationStage.y() * deg, r.rotationStage.z() * deg}},
        {"note", "w_y and t_y (rotation about and shift along the platform axis) are unobservable; they are held at the configured values"},
        {"report",
         {{"rms_before_m", r.rmsBefore},
          {"rms_after_m", r.rmsAfter},
          {"overlap_before_m", r.overlapBefore},
          {"overlap_after_m", r.overlapAfter},
          {"iterations", r.iterations},
          {"boards", boards}}}};
    return document.dump(2);
}

}  // namespace wltcl::core
