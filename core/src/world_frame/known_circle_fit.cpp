#include "wltcl/core/world_frame/known_circle_fit.h"

#include <ceres/ceres.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

constexpr double kConsensusSigmas = 3.0;
// A rim point is never believed to better than this: the board's own edge is not sharper.
constexpr double kMinimumRimSigma = 0.001;

double rimSigma(const RimPoint& point, const Eigen::Vector2d& centre) {
    return std::max(kMinimumRimSigma, point.sigmaTowards(centre));
}

bool agrees(const RimPoint& point, const Eigen::Vector2d& centre, double radius) {
    return std::abs((point.position - centre).norm() - radius) < kConsensusSigmas * rimSigma(point, centre);
}

Eigen::Vector2d consensusCentre(const std::vector<RimPoint>& rim, double radius) {
    Eigen::Vector2d best = Eigen::Vector2d::Zero();
    for (const auto& p : rim) best += p.position;
    best /= static_cast<double>(rim.size());
    std::size_t bestCount = 0;
    for (std::size_t i = 0; i < rim.size(); ++i)
        for (std::size_t j = i + 1; j < rim.size(); ++j) {
            const Eigen::Vector2d middle = 0.5 * (rim[i].position + rim[j].position);
            const Eigen::Vector2d chord = rim[j].position - rim[i].position;
            const double half = 0.5 * chord.norm();
            if (half < 1e-6 || half > radius) continue;
            const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
            const double offset = std::sqrt(radius * radius - half * half);
            for (const double side : {1.0, -1.0}) {
                const Eigen::Vector2d candidate = middle + side * offset * normal;
                std::size_t count = 0;
                for (const auto& p : rim) count += agrees(p, candidate, radius);
                if (count > bestCount) {
                    bestCount = count;
                    best = candidate;
                }
            }
        }
    return best;
}

struct WeightedRimResidual {
    Eigen::Vector2d point;
    double radius, sigma;
    template <typename T>
    bool operator()(const T* centre, T* residual) const {
        const T dx = T(point.x()) - centre[0];
        const T dy = T(point.y()) - centre[1];
        residual[0] = (ceres::sqrt(dx * dx + dy * dy + T(1e-12)) - T(radius)) / T(sigma);
        return true;
    }
};

// One weighted solve with the sigmas seen from `start`.
Eigen::Vector2d solve(const std::vector<RimPoint>& rim, double radius, const Eigen::Vector2d& start) {
    double centre[2] = {start.x(), start.y()};
    ceres::Problem problem;
    for (const auto& p : rim)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<WeightedRimResidual, 1, 2>(
                                     new WeightedRimResidual{p.position, radius, rimSigma(p, start)}),
                                 new ceres::HuberLoss(kConsensusSigmas), centre);
    ceres::Solver::Options options;
    options.max_num_iterations = 50;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    return {centre[0], centre[1]};
}

}  // namespace

double KnownCircleFit::sigma() const { return std::sqrt(std::max(0.0, covariance.trace())); }

KnownCircleFit fitKnownCircle(const std::vector<RimPoint>& rim, double radius) {
    KnownCircleFit fit;
    if (rim.empty()) return fit;
    const Eigen::Vector2d start = consensusCentre(rim, radius);
    std::vector<RimPoint> kept;
    for (const auto& p : rim)
        if (agrees(p, start, radius)) kept.push_back(p);
    if (kept.size() < 3) kept = rim;
    // Twice: the second solve weighs each rim point as seen from the first solution.
    fit.centre = solve(kept, radius, solve(kept, radius, start));
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    double squares = 0.0, chiSquare = 0.0;
    for (const auto& p : kept) {
        const Eigen::Vector2d normal = (p.position - fit.centre).normalized();
        const double sigma = rimSigma(p, fit.centre);
        const double residual = (p.position - fit.centre).norm() - radius;
        information += normal * normal.transpose() / (sigma * sigma);
        squares += residual * residual;
        chiSquare += residual * residual / (sigma * sigma);
    }
    fit.inliers = kept.size();
    fit.residualRms = std::sqrt(squares / static_cast<double>(kept.size()));
    fit.normalisedChiSquare = kept.size() > 2 ? chiSquare / static_cast<double>(kept.size() - 2) : 1.0;
    // A rim seen on one side only leaves the centre free across it: a huge covariance, honestly.
    const double determinant = information.determinant();
    fit.covariance = determinant > 1e-12 * information.trace() * information.trace()
                         ? Eigen::Matrix2d(information.inverse())
                         : Eigen::Matrix2d::Identity() * radius * radius;
    fit.covariance *= std::max(1.0, fit.normalisedChiSquare);
    return fit;
}

}  // namespace wltcl::core
