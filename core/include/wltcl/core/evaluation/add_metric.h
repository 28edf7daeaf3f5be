#pragma once

#include <array>

#include <Eigen/Core>

namespace wltcl::core {

using KeyPointSet = std::array<Eigen::Vector3d, 8>;

// ADD of the paper (algorithm.md section 20) for one truck.
struct AddScore {
    bool labelsValid = false;   // the prediction's labels in the truth's frame are one-to-one
    double add = 0.0;           // mean distance of label-matched points, metres
    double bestAdd = 0.0;       // minimum over all 8! correspondences (a permissive bound)
    double size = 0.0;          // d = (l + w + h) / 3 of the true compartment
    double relativeError = 0.0; // 100 * add / size, percent

    bool correctAt(double fraction) const { return labelsValid && add < fraction * size; }
};

// Labels the predicted points in the truth's vehicle frame (forward, left, up) and matches them
// with the truth K1..K8, so the score does not depend on the locator's guess of the cab end.
AddScore scoreKeyPoints(const KeyPointSet& predicted, const KeyPointSet& truth,
                        const Eigen::Vector3d& truthForward, double length, double width,
                        double height);

}  // namespace wltcl::core
