#include "wltcl/core/evaluation/add_metric.h"

#include <algorithm>
#include <numeric>

namespace wltcl::core {
namespace {

// Index in K1..K8 order of a point from its (front?, left?, top?) signs.
int labelIndex(bool front, bool left, bool top) {
    const int ring = front ? (left ? 0 : 1) : (left ? 3 : 2);
    return ring + (top ? 4 : 0);
}

double hungarianBound(const KeyPointSet& predicted, const KeyPointSet& truth) {
    std::array<int, 8> order;
    std::iota(order.begin(), order.end(), 0);
    double best = 1e300;
    do {
        double sum = 0.0;
        for (int i = 0; i < 8 && sum < best * 8.0; ++i)
            sum += (predicted[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] -
                    truth[static_cast<std::size_t>(i)]).norm();
        best = std::min(best, sum / 8.0);
    } while (std::next_permutation(order.begin(), order.end()));
    return best;
}

}  // namespace

AddScore scoreKeyPoints(const KeyPointSet& predicted, const KeyPointSet& truth,
                        const Eigen::Vector3d& truthForward, double length, double width,
                        double height) {
    AddScore score;
    score.size = (length + width + height) / 3.0;
    Eigen::Vector3d forward(truthForward.x(), truthForward.y(), 0.0);
    forward.normalize();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d left = up.cross(forward);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : predicted) centre += p;
    centre /= 8.0;

    KeyPointSet matched;
    std::array<bool, 8> taken{};
    score.labelsValid = true;
    for (const auto& p : predicted) {
        const Eigen::Vector3d d = p - centre;
        const int index = labelIndex(d.dot(forward) > 0, d.dot(left) > 0, d.dot(up) > 0);
        if (taken[static_cast<std::size_t>(index)]) score.labelsValid = false;
        taken[static_cast<std::size_t>(index)] = true;
        matched[static_cast<std::size_t>(index)] = p;
    }
    score.bestAdd = hungarianBound(predicted, truth);
    if (score.labelsValid) {
        double sum = 0.0;
        for (std::size_t i = 0; i < 8; ++i) sum += (matched[i] - truth[i]).norm();
        score.add = sum / 8.0;
    } else {
        score.add = score.bestAdd;
    }
    double labelled = 0.0;
    for (std::size_t i = 0; i < 8; ++i) labelled += (predicted[i] - truth[i]).norm();
    score.labelledAdd = labelled / 8.0;
    score.relativeError = 100.0 * score.add / score.size;
    score.labelledError = 100.0 * score.labelledAdd / score.size;
    return score;
}

}  // namespace wltcl::core
