#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "wltcl/core/keypoints/edge_selection.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// What stands beyond one end of the compartment, in 10 cm cells: a cab is as wide as most of
// the compartment and up to 3 m long; a post, a neighbour's corner or a tow bar beyond the rear
// covers a narrow strip. Cells, not points: the point density falls with the distance from the
// scanner, and a near, narrow object can outnumber a far cab. Cells in three dimensions: a cab's
// back wall seen square-on covers a single row of cells from above.
struct BeyondEnd {
    std::size_t cells = 0;
    double widthShare = 0.0;  // of the compartment's width, covered by the cells' sides
    double length = 0.0;      // along, covered by the cells

    // As wide as a cab, or as long as one seen from the side with its roof out of sight.
    bool cabLike() const;
};

// What stands up to a cab's length beyond `end` (along `forward`, in `direction` +1 or -1),
// between sideLow and sideHigh (along `left`), higher than a cab's lowest reach above `floor`.
BeyondEnd beyondEnd(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                    double end, double direction, double sideLow, double sideHigh, double floor);

// The front is the cab side: the end with a cab-wide body beyond it, or, when both ends have
// one, clearly more of it. Returns +1 when the front is along +forward, -1 against it, 0 when
// it cannot be told.
int cabSideFromPoints(const PointList& points, const EdgeQuad& edges, const Eigen::Vector3d& forward);

}  // namespace wltcl::core
