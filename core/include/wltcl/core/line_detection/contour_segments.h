#pragma once

#include <vector>

#include <Eigen/Core>

#include "wltcl/core/line_detection/binary_image.h"

namespace wltcl::core {

struct Segment2 {
    Eigen::Vector2d start;
    Eigen::Vector2d end;
};

// Splits a closed pixel chain into straight strings by recursive subdivision (a Douglas-Peucker
// variant, algorithm.md section 7.5) and fits each by total least squares (7.6). minimumLength
// is L_px; segments shorter than it in L1 pixel length are dropped (7.7). Unlike the
// reference, a curved piece too short to split is dropped rather than emitted (section 16.11).
std::vector<Segment2> segmentsFromContour(const PixelChain& chain, int minimumLength,
                                          double minimumDeviation = 6.0);

}  // namespace wltcl::core
