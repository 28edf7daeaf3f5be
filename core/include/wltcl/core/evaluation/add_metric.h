#pragma once

#include <array>

#include <Eigen/Core>

namespace wltcl::core {

using KeyPointSet = std::array<Eigen::Vector3d, 8>;

// ADD of the paper (algorithm.md section 20) for one truck, read three ways.
struct AddScore {
    bool labelsValid = false;   // the prediction's labels in the truth's frame are one-to-one
    double add = 0.0;           // mean distance after relabelling in the truth's frame, metres
    double bestAdd = 0.0;       // minimum over all 8! correspondences (the paper's reading)
    double labelledAdd = 0.0;   // by the locator's own labels: what the robot is handed
    double size = 0.0;          // d = (l + w + h) / 3 of the true compartment
    double relativeError = 0.0; // 100 * add / size, percent
    double labelledError = 0.0; // 100 * labelledAdd / size, percent

    bool correctAt(double fraction) const { return labelsValid && add < fraction * size; }
    // Front/rear and left/right right as well: a robot needs this one.
    bool correctByLabelAt(double fraction) const { return labelledAdd < fraction * size; }
};

// Labels the predicted points in the truth's vehicle frame (forward, left, up) and matches them
// with the truth K1..K8, so `add` does not depend on the locator's guess of the cab end;
// `labelledAdd` takes the prediction's K1..K8 as they are.
AddScore scoreKeyPoints(const KeyPointSet& predicted, const KeyPointSet& truth,
                        const Eigen::Vector3d& truthForward, double length, double width,
                        double height);

}  // namespace wltcl::core
