#include "cross_section_geometry.h"
#include "rail_reach.h"
#include "wltcl/core/common/quantile.h"
#include "wltcl/core/keypoints/cab_side.h"
#include "wltcl/core/keypoints/cross_section_fit.h"
#include "wltcl/core/keypoints/end_profile.h"
#include "wltcl/core/keypoints/far_top_rail.h"
#include "wltcl/core/keypoints/side_wall_body.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <map>
#include <set>

namespace wltcl::core {
namespace {

using namespace cross_section;

// A level truck: the longest edge is taken among lines within this of the horizontal.
const double kLevelSine = std::sin(15.0 * M_PI / 180.0);
// Normals this close to an axis make a plane a floor, wall or end face.
constexpr double kAxisCosine = 0.97;
constexpr double kMinimumRoofLength = 2.5;

// Collinear pieces of one compartment edge, pooled across planes: occluders split a fence into
// several planes, so in-plane fusion alone leaves an edge in pieces.
struct Edge {
    double side = 0, height = 0, first = 0, last = 0, covered = 0;
};

// A piece joins an edge whose position in the cross-section is within this.
constexpr double kCollinearTolerance = 0.08;

std::vector<Edge> candidateEdges(const std::vector<LineSegment>& lines, const LineSegment& longest,
                                 const Frame& frame, const CrossSectionSettings& settings) {
    const double cosLimit = std::cos(settings.angleDegrees * M_PI / 180.0);
    std::vector<const LineSegment*> parallel;
    for (const auto& line : lines)
        if (std::abs(line.direction().dot(longest.direction())) >= cosLimit &&
            distanceToLine(line.midpoint(), longest) <= settings.maximumDistance)
            parallel.push_back(&line);
    std::stable_sort(parallel.begin(), parallel.end(), [](const LineSegment* a, const LineSegment* b) {
        return a->length() > b->length();
    });
    std::vector<Edge> edges;
    for (const LineSegment* line : parallel) {
        const double side = frame.side(line->midpoint()), height = line->midpoint().z();
        const double a = frame.along(line->start), b = frame.along(line->end);
        auto same = std::find_if(edges.begin(), edges.end(), [&](const Edge& e) {
            return std::hypot(e.side - side, e.height - height) < kCollinearTolerance;
        });
        if (same == edges.end()) {
            edges.push_back({side, height, std::min(a, b), std::max(a, b), line->length()});
            continue;
        }
        const double weight = line->length() / (same->covered + line->length());
        same->side += weight * (side - same->side);
        same->height += weight * (height - same->height);
        same->first = std::min(same->first, std::min(a, b));
        same->last = std::max(same->last, std::max(a, b));
        same->covered += line->length();
    }
    double longestCover = 0.0;
    for (const auto& e : edges) longestCover = std::max(longestCover, std::min(e.covered, e.last - e.first));
    std::vector<Edge> kept;
    for (const auto& e : edges)
        if (std::min(e.covered, e.last - e.first) >= settings.minimumLengthFraction * longestCover)
            kept.push_back(e);
    return kept;
}

// Nothing of the body stands between a fence top at `from` and an edge at `to` (sides), along
// [first, last]: a corridor of open ground at least kOpenCorridor wide runs the whole length, as
// between two vehicles parked side by side. Inside a compartment the floor, the fences' inner
// faces and cargo fill the strip from side to side. A corridor, not the whole strip: the
// neighbour's own body leans or bulges towards us below and above its edge (a car's roof, a
// second vehicle's edges behind its first).
bool openGroundBetween(const PointList& points, const Frame& frame, double from, double to, double first,
                       double last) {
    constexpr double kMargin = 0.15, kAboveGround = 0.5, kCell = 0.25, kColumn = 0.05, kOccupiedShare = 0.1;
    constexpr double kOpenCorridor = 0.25;
    const double low = std::min(from, to) + kMargin, high = std::max(from, to) - kMargin;
    if (high <= low || last <= first) return false;
    const int cells = std::max(1, static_cast<int>(std::ceil((last - first) / kCell)));
    const int columns = std::max(1, static_cast<int>(std::ceil((high - low) / kColumn)));
    std::vector<unsigned char> occupied(static_cast<std::size_t>(cells * columns), 0);
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double side = frame.side(p), along = frame.along(p);
        if (p.z() < kAboveGround || side <= low || side >= high || along < first || along > last) continue;
        const int column = std::min(columns - 1, static_cast<int>((side - low) / kColumn));
        const int cell = std::min(cells - 1, static_cast<int>((along - first) / kCell));
        occupied[static_cast<std::size_t>(column * cells + cell)] = 1;
    }
    int run = 0, longestRun = 0;
    for (int column = 0; column < columns; ++column) {
        const auto start = occupied.begin() + column * cells;
        const bool open = std::count(start, start + cells, 1) < kOccupiedShare * cells;
        run = open ? run + 1 : 0;
        longestRun = std::max(longestRun, run);
    }
    // A narrow strip (edges 0.4-0.55 m apart) must be open across all of it.
    return longestRun * kColumn >= std::min(kOpenCorridor, columns * kColumn) - 1e-9;
}

// An edge this far outside a fence belongs to something beside the body.
constexpr double kNeighbourGap = 0.4;

// The highest pair of edges at one level, a compartment's width apart, with every other
// candidate between them sideways: the fence tops (or a van's roof edges). An edge outside the
// pair is allowed when open ground lies between (a vehicle parked beside); the pair is then no
// wider than a truck.
bool findTopPair(const std::vector<Edge>& edges, const CrossSectionSettings& settings, const PointList& points,
                 const Frame& frame, Box& box, const Edge*& leftTop, const Edge*& rightTop) {
    double bestHeight = -1e300;
    for (const auto& a : edges)
        for (const auto& b : edges) {
            if (a.side - b.side < settings.minimumWidth) continue;
            if (std::abs(a.height - b.height) > settings.levelTolerance) continue;
            const double height = 0.5 * (a.height + b.height);
            if (height <= bestHeight + 1e-9) continue;
            const double first = std::max(a.first, b.first), last = std::min(a.last, b.last);
            const bool enclosesAll = std::all_of(edges.begin(), edges.end(), [&](const Edge& e) {
                if (e.side <= a.side + settings.levelTolerance && e.side >= b.side - settings.levelTolerance)
                    return true;
                if (a.side - b.side > settings.maximumWidth) return false;
                const Edge& nearer = e.side > a.side ? a : b;
                return std::abs(e.side - nearer.side) >= kNeighbourGap &&
                       openGroundBetween(points, frame, nearer.side, e.side, first, last);
            });
            if (!enclosesAll) continue;
            bestHeight = height;
            leftTop = &a;
            rightTop = &b;
        }
    if (!leftTop) return false;
    box.left = leftTop->side;
    box.right = rightTop->side;
    box.topLeft = leftTop->height;
    box.topRight = rightTop->height;
    box.rear = std::min(leftTop->first, rightTop->first);
    box.front = std::max(leftTop->last, rightTop->last);
    return true;
}

bool isInside(const Box& box, const Frame& frame, const Eigen::Vector3d& p, double margin) {
    const double s = frame.side(p), a = frame.along(p);
    return s < box.left - margin && s > box.right + margin && a > box.rear && a < box.front;
}

// A van's roof: the largest level plane, long and wide, with no long edge above it. The top of
// cargo is too small and a fence truck's floor lies below its fence tops.
const DetectedPlane* findRoof(const std::vector<DetectedPlane>& planes, const std::vector<Edge>& edges,
                              const Frame& frame, const CrossSectionSettings& settings) {
    double highestEdge = -1e300;
    for (const auto& e : edges) highestEdge = std::max(highestEdge, e.height);
    const DetectedPlane* roof = nullptr;
    for (const auto& plane : planes) {
        if (std::abs(plane.normal.z()) < kAxisCosine || plane.pointCount < kMinimumSurfacePoints) continue;
        if (std::abs(plane.principalAxis.dot(frame.forward)) < 0.9) continue;
        if (plane.length < kMinimumRoofLength || plane.width < settings.minimumWidth) continue;
        if (plane.centroid.z() < highestEdge - settings.levelTolerance) continue;
        if (!roof || plane.length * plane.width > roof->length * roof->width) roof = &plane;
    }
    return roof;
}

// Points this close to the roof's height belong to the roof.
constexpr double kRoofThickness = 0.04;

// The roof's outline from every point at its height within its plane's footprint (plus a
// margin for the far edge, which the plane region misses at grazing incidence).
void boxFromRoof(const DetectedPlane& roof, const PointList& points, const Frame& frame, Box& box) {
    const double along = frame.along(roof.extentCentre), side = frame.side(roof.extentCentre);
    const double margin = 0.5;
    std::vector<double> alongs, sides;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (std::abs(p.z() - roof.centroid.z()) > kRoofThickness) continue;
        const double a = frame.along(p) - along, s = frame.side(p) - side;
        if (std::abs(a) > 0.5 * roof.length + margin || std::abs(s) > 0.5 * roof.width + margin) continue;
        alongs.push_back(a);
        sides.push_back(s);
    }
    box.topLeft = box.topRight = roof.centroid.z();
    if (alongs.size() < kMinimumSurfacePoints) {
        box.front = along + 0.5 * roof.length;
        box.rear = along - 0.5 * roof.length;
        box.left = side + 0.5 * roof.width;
        box.right = side - 0.5 * roof.width;
        return;
    }
    box.front = along + quantile(alongs, 0.998);
    box.rear = along + quantile(alongs, 0.002);
    box.left = side + quantile(sides, 0.998);
    box.right = side + quantile(sides, 0.002);
}

// The floor lies at most this far above the foot of the walls (the floor's thickness); a
// horizontal plane higher up is the top of the cargo.
constexpr double kMaximumFloorAboveFoot = 0.35;

// The floor: the largest level plane inside the box below the rails and wide enough to be a
// deck. The lowest plane is not it: a chassis rail or a step under the floor is lower, and the
// narrow top of a frame rail is a plane too.
constexpr double kMinimumFloorWidth = 0.5;

// Cargo's top is a level plane inside the box too, and between cargo items the floor shows only as
// strips, which a large item's top can outgrow. Seen from 3.3 m above, any level surface well inside
// the box is the top-most surface there, so a sizeable one clearly lower than the largest is the
// floor between the cargo (a fuel tank or a frame under the floor is hidden by it, or sticks out
// at the sides).
constexpr double kFloorUnderCargo = 0.1;
constexpr double kFloorWellInside = 0.2;
constexpr double kMinimumFloorStrip = 0.5;  // square metres

const DetectedPlane* findFloor(const std::vector<DetectedPlane>& planes, const Box& box,
                               const Frame& frame, const CrossSectionSettings& settings,
                               const double* wallFoot) {
    const double top = std::min(box.topLeft, box.topRight);
    std::vector<const DetectedPlane*> candidates;
    for (const auto& plane : planes) {
        if (std::abs(plane.normal.z()) < kAxisCosine || plane.pointCount < kMinimumSurfacePoints) continue;
        if (plane.centroid.z() > top - settings.levelTolerance) continue;
        if (plane.width < kMinimumFloorWidth) continue;
        if (!isInside(box, frame, plane.centroid, 0.1)) continue;
        if (wallFoot && plane.centroid.z() > *wallFoot + kMaximumFloorAboveFoot) continue;
        candidates.push_back(&plane);
    }
    if (candidates.empty()) return nullptr;
    const auto area = [](const DetectedPlane* p) { return p->length * p->width; };
    const DetectedPlane* largest = nullptr;
    for (const DetectedPlane* plane : candidates)
        if (!largest || area(plane) > area(largest)) largest = plane;
    const DetectedPlane* lowest = largest;
    for (const DetectedPlane* plane : candidates)
        if (plane->centroid.z() < std::min(lowest->centroid.z(), largest->centroid.z() - kFloorUnderCargo) &&
            area(plane) >= kMinimumFloorStrip && isInside(box, frame, plane->centroid, kFloorWellInside))
            lowest = plane;
    return lowest;
}

// Lowest long edge below the top along either side: the foot of the near wall when no floor is
// seen. Edges between the sides are the chassis under the floor, not a wall's foot.
constexpr double kFootSideTolerance = 0.25;

// A wall's foot has the wall standing on it: its side's points cover most of the box's length just
// above the edge. Wheels, guards and steps along the side make long pooled edges too, with only
// their own short stretches above them.
constexpr double kWallAboveFootBand = 0.2;
constexpr double kWallAboveFootCover = 0.5;

double wallCoverAbove(const PointList& points, const Frame& frame, const Box& box, const Edge& edge) {
    constexpr double kCell = 0.25;
    const int cells = std::max(1, static_cast<int>((box.front - box.rear) / kCell));
    std::vector<char> seen(static_cast<std::size_t>(cells), 0);
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (p.z() <= edge.height + 0.02 || p.z() > edge.height + kWallAboveFootBand) continue;
        if (std::abs(frame.side(p) - edge.side) > kFootSideTolerance) continue;
        const int cell = static_cast<int>((frame.along(p) - box.rear) / kCell);
        if (cell >= 0 && cell < cells) seen[static_cast<std::size_t>(cell)] = 1;
    }
    return static_cast<double>(std::count(seen.begin(), seen.end(), 1)) / cells;
}

// `points` null: any lowest edge (a van's body ends at its lowest edge; only a fence's foot feeds
// the floor's prior).
const Edge* findBottomEdge(const std::vector<Edge>& edges, const Box& box, const PointList* points, const Frame& frame) {
    const double top = std::min(box.topLeft, box.topRight);
    const Edge* lowest = nullptr;
    for (const auto& e : edges) {
        const bool alongSide = std::abs(e.side - box.left) < kFootSideTolerance ||
                               std::abs(e.side - box.right) < kFootSideTolerance;
        if (!alongSide || e.height >= top - 0.2 || (lowest && e.height >= lowest->height)) continue;
        if (!points || wallCoverAbove(*points, frame, box, e) >= kWallAboveFootCover) lowest = &e;
    }
    return lowest;
}

// Points of the vehicle seen under a wall's lowest edge, at its side, over the box's length:
// wheels, mudguards, steps.
std::size_t pointsUnderFoot(const PointList& points, const Frame& frame, const Edge& foot, const Box& box) {
    constexpr double kBelow = 0.1, kLowest = 0.3, kSideBand = 0.3;
    std::size_t count = 0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (p.z() > foot.height - kBelow || p.z() < kLowest) continue;
        const double a = frame.along(p);
        if (a < box.rear || a > box.front || std::abs(frame.side(p) - foot.side) > kSideBand) continue;
        ++count;
    }
    return count;
}

// The lowest edge along a fence is its foot only where nothing beside the body stands higher
// than it: a vehicle parked between the scanner and the fence hides the fence's lower part, and
// the line where the fence comes into sight over the neighbour is an edge like a foot. Returns
// the neighbour's edge, if any.
const Edge* shadowOverFoot(const std::vector<Edge>& edges, const Edge& foot, const Box& box) {
    const double outward = foot.side > 0.5 * (box.left + box.right) ? 1.0 : -1.0;
    const Edge* nearest = nullptr;
    for (const auto& e : edges) {
        const double out = outward * (e.side - foot.side);
        if (out >= kNeighbourGap && e.height > foot.height && (!nearest || out < outward * (nearest->side - foot.side)))
            nearest = &e;
    }
    return nearest;
}

// Moves a side or end onto the plane nearest the box centre (an inner face) or farthest from
// it (a van's outer face) among the planes facing along `axis` close to its current position.
struct Span {
    Eigen::Vector3d axis;
    double low, high;
};

// How far a plane reaches along an axis, from its in-plane extents.
double extentAlong(const DetectedPlane& plane, const Eigen::Vector3d& axis) {
    const Eigen::Vector3d across = plane.normal.cross(plane.principalAxis);
    return std::abs(plane.principalAxis.dot(axis)) * plane.length + std::abs(across.dot(axis)) * plane.width;
}

// Walls and ends span most of the box; cargo faces near them do not.
constexpr double kMinimumWallCover = 0.6;

bool refineWithPlanes(const std::vector<DetectedPlane>& planes, const Eigen::Vector3d& axis,
                      const Span& across, double& position, double centre, bool inner,
                      double tolerance, double bottom, double top, const char* name,
                      std::vector<std::string>& evidence,
                      const std::function<bool(double)>& couldBeTheFace = {}) {
    double best = position;
    bool found = false;
    for (const auto& plane : planes) {
        if (std::abs(plane.normal.dot(axis)) < kAxisCosine || plane.pointCount < kMinimumSurfacePoints) continue;
        const double h = plane.centroid.z();
        if (h < bottom || h > top + 0.05) continue;
        const double spread = plane.centroid.dot(across.axis);
        if (spread < across.low || spread > across.high) continue;
        if (extentAlong(plane, across.axis) < kMinimumWallCover * (across.high - across.low)) continue;
        const double p = plane.centroid.dot(axis);
        if (std::abs(p - position) > tolerance) continue;
        if (couldBeTheFace && !couldBeTheFace(p)) continue;
        const bool better = !found || (inner ? std::abs(p - centre) < std::abs(best - centre)
                                             : std::abs(p - centre) > std::abs(best - centre));
        if (better) {
            best = p;
            found = true;
        }
    }
    if (found) {
        position = best;
        evidence.push_back(std::string(name) + " from a plane");
    }
    return found;
}

// The floor between cargo items, from its points when it formed no plane of its own (at coarse
// line spacing its strips break into pieces too small for one): the lowest 4 cm band of points
// well inside the box, below `below`, holding at least kMinimumSurfacePoints points over
// kFloorBandReach along and across. Frame rails and tanks under the floor show their side faces
// from beside the truck, spread over their height, not a level band.
constexpr double kFloorBand = 0.04;
constexpr double kFloorBandReach = 0.5;

//
// With the scanner's place known, a point counts only if the ray to it crosses the near side's
// line no lower than `below`: the floor between cargo is seen over (or through) the near fence,
// while under a deck that the level plane really is, the scanner beside the truck sees the
// chassis below the deck's edge (held-out wide 7117/0181: a band 0.56 m under the floor).
bool seenAboveAtTheNearSide(const Eigen::Vector3d& p, const Frame& frame, const Box& box, double height,
                            const std::optional<Eigen::Vector3d>& scanner) {
    if (!scanner) return true;
    const double scannerSide = frame.side(*scanner);
    const bool leftIsNear = scannerSide > 0.5 * (box.left + box.right);
    const double outward = leftIsNear ? 1.0 : -1.0;
    const double nearSide = leftIsNear ? box.left : box.right;
    const double scannerOut = outward * (scannerSide - nearSide);
    const double pointIn = std::max(0.0, outward * (nearSide - frame.side(p)));
    if (scannerOut <= 0.0) return true;
    const double share = scannerOut / (scannerOut + pointIn);  // of the way from the scanner to p
    return scanner->z() + (p.z() - scanner->z()) * share >= height;
}

std::optional<double> floorBandBelow(const PointList& points, const Frame& frame, const Box& box, double below, double lowest,
                                     const std::optional<Eigen::Vector3d>& scanner) {
    constexpr double kBin = 0.02, kCell = 0.1;
    if (below <= lowest) return std::nullopt;
    const int bins = static_cast<int>(std::ceil((below - lowest) / kBin));
    std::vector<std::vector<Eigen::Vector3d>> byBin(static_cast<std::size_t>(bins));
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (p.z() < lowest || p.z() >= below || !isInside(box, frame, p, kFloorWellInside)) continue;
        if (!seenAboveAtTheNearSide(p, frame, box, below, scanner)) continue;
        const double along = frame.along(p);
        if (along < box.rear + kFloorWellInside || along > box.front - kFloorWellInside) continue;
        byBin[static_cast<std::size_t>(std::min(bins - 1, static_cast<int>((p.z() - lowest) / kBin)))].push_back(p);
    }
    const int window = static_cast<int>(std::lround(kFloorBand / kBin));
    for (int bin = 0; bin + window <= bins; ++bin) {
        std::vector<double> heights;
        std::set<long> alongCells, sideCells;
        for (int k = bin; k < bin + window; ++k)
            for (const auto& p : byBin[static_cast<std::size_t>(k)]) {
                heights.push_back(p.z());
                alongCells.insert(std::lround(std::floor(frame.along(p) / kCell)));
                sideCells.insert(std::lround(std::floor(frame.side(p) / kCell)));
            }
        if (heights.size() >= kMinimumSurfacePoints && alongCells.size() * kCell >= kFloorBandReach &&
            sideCells.size() * kCell >= kFloorBandReach)
            return quantile(heights, 0.5);
    }
    return std::nullopt;
}

// Far from the scanner the fence tops thin out and their lines stop short; the floor seen up to
// an end moves that end out (never in). The floor's points are measured directly: its plane's
// rectangle leans with the plane's principal axis.
struct FloorReach {
    double rear = 0.0, front = 0.0;
};

// A floor's row spreads across the body; a person or a post standing at the end, its waist at
// the floor's height, fills a cell or two (held-out wide 7117/0148: the rear 0.49 m too long at
// 0.67). The reach is that of the rows at least kFloorRowWidth wide, in 10 cm rows and cells.
constexpr double kFloorCell = 0.1;
constexpr double kFloorRowWidth = 0.3;

std::optional<FloorReach> floorReach(double floorHeight, const PointList& points, const Frame& frame, const Box& box) {
    struct Row {
        std::set<long> cells;
        double first = std::numeric_limits<double>::infinity(), last = -std::numeric_limits<double>::infinity();
    };
    std::map<long, Row> rows;
    std::size_t count = 0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double s = frame.side(p);
        if (std::abs(p.z() - floorHeight) >= kRoofThickness || s >= box.left - 0.05 || s <= box.right + 0.05) continue;
        ++count;
        const double along = frame.along(p);
        Row& row = rows[std::lround(std::floor(along / kFloorCell))];
        row.cells.insert(std::lround(std::floor(s / kFloorCell)));
        row.first = std::min(row.first, along);
        row.last = std::max(row.last, along);
    }
    if (count < kMinimumSurfacePoints) return std::nullopt;
    std::optional<FloorReach> reach;
    for (const auto& [index, row] : rows) {
        if (row.cells.size() * kFloorCell < kFloorRowWidth - 1e-9) continue;
        if (!reach) reach = FloorReach{row.first, row.last};
        reach->rear = std::min(reach->rear, row.first);
        reach->front = std::max(reach->front, row.last);
    }
    return reach;
}

void extendToFloorEnds(const std::optional<FloorReach>& reach, double tolerance, Box& box) {
    if (!reach) return;
    if (reach->front > box.front && reach->front < box.front + tolerance) box.front = reach->front;
    if (reach->rear < box.rear && reach->rear > box.rear - tolerance) box.rear = reach->rear;
}

// Whether the floor runs on past a face across the box at `at`: seen from above, a floor covers
// the strip beyond the face row after row, where a cab's walls at the floor's height (its back
// wall a hand's width behind the headboard, its sides) fill a row or two. Strip 0.15-0.65 m out,
// rows of 10 cm, cells of 10 cm across, 15 cm in from the sides.
//
// Cargo standing taller than the fences hides the floor right behind it from a scanner beside
// the truck, so where a rail runs on past the face (`railPast`), the floor is looked for as far
// as the rail goes: there it must fill kFloorRows consecutive rows, a level surface at the
// floor's height between the fences, which no wall makes (a wall fills one row, across). The
// near fence's shadow covers most of a floor that far behind cargo, and it shows only between
// a slatted fence's boards or beside the far fence, so a row needs kShadowedShare of its cells.
bool floorRunsPast(const PointList& points, const Frame& frame, const Box& box, double floorHeight, double at,
                   double outward, double railPast) {
    constexpr double kCell = 0.1, kFrom = 0.15, kInset = 0.15, kFilledShare = 0.3, kShadowedShare = 0.2;
    constexpr double kLongestSearch = 3.0;
    constexpr int kRows = 5, kFloorRows = 3;
    const double right = box.right + kInset, width = box.left - kInset - right;
    if (width < 2 * kCell) return false;
    const int columns = static_cast<int>(width / kCell);
    const int rows = std::max(kRows, static_cast<int>((std::min(railPast, kLongestSearch) - kFrom) / kCell));
    std::vector<char> filled(static_cast<std::size_t>(rows * columns), 0);
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (std::abs(p.z() - floorHeight) > kRoofThickness) continue;
        const double out = outward * (frame.along(p) - at) - kFrom;
        const double across = frame.side(p) - right;
        if (out < 0.0 || out >= rows * kCell || across < 0.0 || across >= columns * kCell) continue;
        filled[static_cast<std::size_t>(static_cast<int>(out / kCell) * columns + static_cast<int>(across / kCell))] = 1;
    }
    int nearRows = 0, run = 0, longestRun = 0;
    for (int row = 0; row < rows; ++row) {
        const auto first = filled.begin() + row * columns;
        const auto cells = static_cast<double>(std::count(first, first + columns, 1));
        nearRows += row < kRows && cells >= kFilledShare * columns;
        run = cells >= kShadowedShare * columns ? run + 1 : 0;
        longestRun = std::max(longestRun, run);
    }
    return nearRows >= kFloorRows || (rows > kRows && longestRun >= kFloorRows);
}

std::string describe(const char* what, double before, double after) {
    char text[128];
    std::snprintf(text, sizeof text, "%s moved %+.3f m", what, after - before);
    return text;
}

// The ends reach at least as far as the long edges along the box's sides at the given height:
// at the far end the roof or fence tops thin out before the side's own edges do.
void extendToEdges(const std::vector<Edge>& edges, double height, Box& box) {
    constexpr double kTolerance = 0.1;
    for (const auto& e : edges) {
        if (std::abs(e.height - height) > kTolerance) continue;
        if (std::abs(e.side - box.left) > 1.5 * kTolerance && std::abs(e.side - box.right) > 1.5 * kTolerance)
            continue;
        box.front = std::max(box.front, e.last);
        box.rear = std::min(box.rear, e.first);
    }
}

// The ends of the rails: far from the scanner the top edges break up before the rails' points
// end, and the far rail thins out before the near one, so each end goes out to where either
// rail's points still run (continuously, with nothing rising over them). The edges' extents
// may run on past that along a cab's side wall: where a rail ended because something rose over
// it (a cab's side wall, a headboard taller than the fences), an end past both rails by more
// than kPastRisenRails comes in to the rails. The closed-end profile then decides.
constexpr double kPastRisenRails = 0.3;

void endAtRails(const RailReach& reach, Box& box) {
    if (!reach.valid) return;
    box.front = std::max(box.front, reach.frontEither);
    box.rear = std::min(box.rear, reach.rearEither);
    if (reach.frontRises && box.front > reach.frontEither + kPastRisenRails) box.front = reach.frontEither;
    if (reach.rearRises && box.rear < reach.rearEither - kPastRisenRails) box.rear = reach.rearEither;
}

// The side walls' normals fix the vehicle's heading far better than any one line, whose
// direction carries the raster's error: a point-weighted mean over the long vertical planes
// facing sideways.
void alignWithSideWalls(const std::vector<DetectedPlane>& planes, Frame& frame) {
    constexpr std::size_t kMinimumWallPoints = 200;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& plane : planes) {
        if (plane.pointCount < kMinimumWallPoints || std::abs(plane.normal.z()) > 0.1) continue;
        if (std::abs(plane.normal.dot(frame.left)) < 0.95) continue;
        if (std::abs(plane.principalAxis.dot(frame.forward)) < 0.9 || plane.length < kMinimumRoofLength) continue;
        const Eigen::Vector3d normal = plane.normal.dot(frame.left) > 0 ? plane.normal : Eigen::Vector3d(-plane.normal);
        sum += static_cast<double>(plane.pointCount) * normal;
    }
    const Eigen::Vector3d left(sum.x(), sum.y(), 0.0);
    if (left.norm() < 1e-9) return;
    frame.left = left.normalized();
    frame.forward = frame.left.cross(frame.up);
}

// Per face of the box, where it came from, for the result and the confidence.
enum class Face { Left, Right, Bottom, Top, Front, Rear };

// What each kind of evidence is worth, by how far off it has been seen to go (docs/algorithm.md):
// a face from a documented prior (the floor slab under a hidden floor) is bounded but not
// measured; a floor plane can be the wrong level plane; a rail's end can be a thinned-out
// rail, and when the two rails' ends disagree, one of them is.
constexpr double kPriorSupport = 0.6;
// A foot that may be the shadow line of a vehicle beside the body is not even a prior.
constexpr double kShadowedFootSupport = 0.3;
constexpr double kFloorPlaneSupport = 0.9;
constexpr double kRailBase = 0.5;
constexpr double kRailEndSupport = 0.7;
constexpr double kRailEndDisagreeSupport = 0.55;
constexpr double kRailEndAgreement = 0.3;
// An end where the lines end, the rails' points too few to follow: a line's extent is the
// weakest end there is (it runs on along whatever continues the fence's plane).
constexpr double kLineEndSupport = 0.4;
// Where the rails' ends disagree the end lies somewhere between them. Four of the eight corners
// move with it, so a spread beyond this share of the box's mean size (length, width, height)
// could put the result more than 5 % off: the end is not known well enough to hand on.
constexpr double kRailSpreadShare = 0.1;
constexpr double kRailEndSpreadSupport = 0.4;
// A closed end with a rail's points running on this much past it; what that end is worth.
constexpr double kRailPastClosedEnd = 0.5;
constexpr double kClosedEndRailBeyondSupport = 0.4;
// A closing that builds up over more than this (a headboard closes the top within a window or
// two) under a roof standing well above the rails (a tall cab's, seen sparsely) has its edge as
// uncertain as that.
constexpr double kGradualClosing = 0.3;
constexpr double kGradualClosingSupport = 0.4;
// Unless the near side wall runs unbroken for this long up to it and ends or breaks just past
// it (at most kWallBreakBeforeTheEnd before it: the headboard's thickness, a scan line).
constexpr double kClosedEndWallEndsSupport = 0.7;
constexpr double kFenceBeforeTheEnd = 1.0;
constexpr double kWallBreakBeforeTheEnd = 0.1;
// An end at the rails' end, with the top closed from well inside up to it: either the closed
// stretch's start or the rails' end is the end, which the points do not tell.
constexpr double kUnresolvedEndSupport = 0.4;
// Unless the points tell cargo against the end: the near wall runs on unbroken under a top that
// is no level roof, or what closes it stands well above the rails (a cab that high would have
// risen over the rails at its side and ended them), or the cab stands beyond the other end.
constexpr double kCargoAgainstEndSupport = 0.6;
// Closed bodies (box vans, reefers) stand at least this tall above their lowest edge; a level
// plane lower than that over the chassis is a flatbed's deck.
constexpr double kLowestClosedBody = 1.0;
// A van's side wall measures its edges well; the width from an end face is one face's extent.
constexpr double kWallEdgeSupport = 0.8;
constexpr double kEndFaceWidthSupport = 0.7;
// An end found where the top closes is refined onto a plane no farther than this.
constexpr double kClosedEndTolerance = 0.3;
// A face across the box with both rails running on this far past it, over a top open along at
// least kOpenBeyondCargo of that stretch, is cargo standing in the compartment.
constexpr double kRailsPastEndFace = 0.5;
// How far past each end the near wall is followed (the rear is checked against it once the cab
// end is known).
constexpr double kWallPastReach = 2.0;
// A fence box with a stretch this long covered across its width above the rails holds a roof
// or a cab (the shortest cabs are about 1.4 m; cargo leaves gaps).
constexpr double kMaximumClosedStretch = 0.8;

class FaceLog {
public:
    void set(Face face, std::string source, std::string detail, double support) {
        auto& entry = faces_[static_cast<std::size_t>(face)];
        entry.source = std::move(source);
        entry.detail = std::move(detail);
        entry.support = std::clamp(support, 0.0, 1.0);
        entry.supportAwayFromTheCab = 0.0;
        entry.detailAwayFromTheCab.clear();
        closed_[static_cast<std::size_t>(face)] = false;
    }
    void setClosed(Face face, std::string detail, double support) {
        set(face, "points", std::move(detail), support);
        closed_[static_cast<std::size_t>(face)] = true;
    }
    bool closed(Face face) const { return closed_[static_cast<std::size_t>(face)]; }
    double support(Face face) const { return faces_[static_cast<std::size_t>(face)].support; }
    void awayFromTheCab(Face face, std::string detail, double support) {
        auto& entry = faces_[static_cast<std::size_t>(face)];
        entry.detailAwayFromTheCab = std::move(detail);
        entry.supportAwayFromTheCab = support;
    }
    // The end was found where the top closes with a rail's points running on well past it; a
    // plane found there later leaves that as open as it was.
    void markRailRunsOnPast(Face face) { railBeyond_[static_cast<std::size_t>(face)] = true; }
    bool railRunsOnPast(Face face) const { return railBeyond_[static_cast<std::size_t>(face)]; }
    // Front and rear are named along the fit's forward, only a guess of the cab end;
    // assessConfidence renames them once the cab end is known.
    std::vector<FaceEvidence> list() const {
        static const char* const kNames[] = {"left", "right", "bottom", "top", "front", "rear"};
        std::vector<FaceEvidence> out;
        for (std::size_t i = 0; i < faces_.size(); ++i) {
            FaceEvidence face = faces_[i];
            face.face = kNames[i];
            out.push_back(face);
        }
        return out;
    }

private:
    std::array<FaceEvidence, 6> faces_{};
    std::array<bool, 6> closed_{};
    std::array<bool, 6> railBeyond_{};
};

std::string railEndDetail(double spread) {
    if (spread < kRailEndAgreement) return "where both top rails end";
    char text[120];
    std::snprintf(text, sizeof text, "where the top rails end, which disagree by %.2f m", spread);
    return text;
}

double railEndSupport(double spread, double boxScale) {
    if (spread < kRailEndAgreement) return kRailEndSupport;
    return spread > kRailSpreadShare * boxScale ? kRailEndSpreadSupport : kRailEndDisagreeSupport;
}

// Where the two rails' ends disagree, the end at the longer one is the one seen: the other rail
// thinned out or hid behind cargo. The floor is a surface of its own; when it ends there too,
// within kFloorConfirmsEnd, two independent faces show the end.
constexpr double kFloorConfirmsEnd = 0.2;

void confirmRailEndsByTheFloor(const RailReach& rails, const std::optional<FloorReach>& floor, const Box& box, FaceLog& faces) {
    if (!rails.valid || !floor) return;
    auto confirm = [&](Face face, double end, double either, double both, double floorEnd) {
        const double spread = std::abs(either - both);
        if (spread < kRailEndAgreement || std::abs(end - either) > kFloorConfirmsEnd || std::abs(end - floorEnd) > kFloorConfirmsEnd)
            return;
        char text[160];
        std::snprintf(text, sizeof text, "where the floor and the longer top rail end (the other rail's points stop %.1f m short)",
                      spread);
        faces.set(face, "edge", text, kRailEndSupport);
    };
    confirm(Face::Front, box.front, rails.frontEither, rails.frontBoth, floor->front);
    confirm(Face::Rear, box.rear, rails.rearEither, rails.rearBoth, floor->rear);
}

// Where the rails' ends disagree and the end went to the longer rail, the near side wall seen
// running on unbroken past the shorter rail's end and ending where the longer rail ends (within
// kWallConfirmsEnd) confirms it at the rear: the far rail was hidden or thinned out, the fence
// went on. Not at the front: a cab as wide as the fences lines up with them, its gap does not
// always show, and its side wall can end (a window) where the rail along it does; on the wide
// development seeds without end faces all 5 results this made wrong were fronts.
constexpr double kWallConfirmsEnd = 0.2;
constexpr double kWallFollowedFromInside = 0.5;
constexpr double kWallFollowedPast = 0.5;

void confirmRailEndsByTheNearWall(const RailReach& rails, const PointList& points, const Frame& frame, const Box& box,
                                  FaceLog& faces) {
    if (!rails.valid) return;
    const CompartmentSpan span = spanOf(box, frame);
    auto confirm = [&](Face face, double outward, double end, double either, double both) {
        const double spread = std::abs(either - both);
        if (spread < kRailEndAgreement || std::abs(end - either) > kWallConfirmsEnd || faces.support(face) >= kRailEndSupport)
            return;
        const NearWall wall = nearWallAlong(points, span, box.bottom, both - outward * kWallFollowedFromInside,
                                            either + outward * kWallFollowedPast);
        if (!wall.seen || !wall.breakAt || std::abs(*wall.breakAt - either) > kWallConfirmsEnd) return;
        char text[200];
        std::snprintf(text, sizeof text,
                      "where the near side wall and the longer top rail end (the other rail's points stop %.1f m "
                      "short), the cab standing beyond the front",
                      spread);
        faces.awayFromTheCab(face, text, kRailEndSupport);
    };
    confirm(Face::Front, 1.0, box.front, rails.frontEither, rails.frontBoth);
    confirm(Face::Rear, -1.0, box.rear, rails.rearEither, rails.rearBoth);
}

// A side board's top runs on past the compartment's inner end face by the end's construction: a
// headboard's thickness, its posts and the bed's front edge (0.37 m on the OpenMATERIAL drop-side
// truck, whose bed's inner face stands that far behind its front edge), and the scatter of the
// rail's last points.
constexpr double kRailPastEndConstruction = 0.7;

// A plane this far beyond where the rails end may stand outside the fences.
constexpr double kPlaneBeyondTheRails = 0.1;
// Inside such a plane: an empty stretch (nothing above the floor but strays, in fewer than
// kStrayCover of the width's cells) of at least kGapSeen, then a face seen across at least
// kFaceAcrossCover of the width, within kFaceBeforeAPlane of it.
constexpr double kGapSeen = 0.1;
constexpr double kFaceBeforeAPlane = 0.5;
constexpr double kFaceBin = 0.05;
constexpr double kFaceAcrossCell = 0.1;
constexpr double kFaceAcrossCover = 0.5;
constexpr double kStrayCover = 0.2;

bool faceInsideAcrossAGap(const PointList& points, const Frame& frame, const Box& box, double at, double outward) {
    const double top = std::min(box.topLeft, box.topRight);
    const double low = box.right + kFootSideTolerance, high = box.left - kFootSideTolerance;
    const int bins = static_cast<int>(std::ceil(kFaceBeforeAPlane / kFaceBin));
    const int cells = std::max(1, static_cast<int>((high - low) / kFaceAcrossCell));
    std::vector<std::vector<char>> covered(static_cast<std::size_t>(bins), std::vector<char>(static_cast<std::size_t>(cells), 0));
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double side = frame.side(p);
        if (side < low || side > high || p.z() < box.bottom + kGapSeen || p.z() > top + kGapSeen) continue;
        const double in = outward * (at - frame.along(p));
        if (in < 0.0 || in >= kFaceBeforeAPlane) continue;
        const int cell = std::clamp(static_cast<int>((side - low) / kFaceAcrossCell), 0, cells - 1);
        covered[static_cast<std::size_t>(in / kFaceBin)][static_cast<std::size_t>(cell)] = 1;
    }
    // Past the plane's own points (its thickness and scatter), the gap, then the face. A stray
    // point or two (a post's edge, a strap) leaves the gap empty.
    const auto seen = [&](std::size_t bin) { return std::count(covered[bin].begin(), covered[bin].end(), 1); };
    const auto empty = [&](std::size_t bin) { return seen(bin) < kStrayCover * cells; };
    std::size_t bin = 0;
    while (bin < covered.size() && !empty(bin)) ++bin;
    int gap = 0;
    for (; bin < covered.size(); ++bin) {
        if (empty(bin)) {
            ++gap;
            continue;
        }
        return gap * kFaceBin >= kGapSeen - 1e-9 && seen(bin) >= kFaceAcrossCover * cells;
    }
    return false;
}

// An end face across the box with one rail running on well past it, with nothing rising over
// that rail, under cargo taller than the fences that hides the far rail, has the fence going on
// beyond it (a headboard with a cab as high and as wide as the fences behind it has a rail
// running on too, but along the cab's roof, at the rails' height). The plane places the end;
// whether it is the end, the points do not tell.
void setEndPlane(Face face, const char* name, double railPast, FaceLog& faces) {
    if (railPast <= kRailPastEndConstruction) {
        faces.set(face, "plane", name, 1.0);
        return;
    }
    char text[160];
    std::snprintf(text, sizeof text, "%s, with a top rail running on %.1f m past it", name, railPast);
    faces.set(face, "plane", text, kClosedEndRailBeyondSupport);
}

// The stretch between `from` and `to` is closed across its width, and what closes it stands
// mostly more than kAboveRails over the rails: cargo taller than the fences. A cab's roof as
// high as the fences lies at the rails' height, and one higher than them would have risen over
// the rail at its side.
constexpr double kAboveRails = 0.15;
constexpr double kCargoAboveShare = 0.5;
// What closes the top reaches this close to the rails' height, as in the closed-end profile.
constexpr double kClosingBelowRails = kClosingSurfaceBelowRails;

// Most of what reaches the rails' height between `from` and `to`, within the width, stands
// well above them: a tall cab's roof, not cargo or a headboard at the fences' height.
bool standsHighAboveTheRails(const PointList& points, const Frame& frame, const Box& box, double from, double to) {
    const double low = std::min(from, to), high = std::max(from, to);
    const double top = std::min(box.topLeft, box.topRight);
    std::size_t reaching = 0, above = 0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double along = frame.along(p), side = frame.side(p);
        if (along < low || along > high || side < box.right + kFootSideTolerance || side > box.left - kFootSideTolerance) continue;
        if (p.z() < top - kClosingBelowRails) continue;
        ++reaching;
        above += p.z() > top + kAboveRails;
    }
    return reaching > 0 && above > kCargoAboveShare * reaching;
}

// ... and the stretch is closed across its width: cargo taller than the fences stands there.
bool closedAboveTheRails(const PointList& points, const Frame& frame, const Box& box, double from, double to) {
    if (openShareBetween(points, spanOf(box, frame), from, to) >= kOpenBeyondCargo) return false;
    return standsHighAboveTheRails(points, frame, box, from, to);
}

// A top that closes and stays closed up to where the rails end is a cab's roof as high as the
// fences, or cargo against the end: a truck's cab stands beyond its compartment, so where
// nothing of the vehicle stands beyond the rails' end, the closed stretch holds the cab. Taken
// as the cab when it is as long as a cab, its top past the headboard lies level at the rails'
// height (cargo tops of several items are not), nothing above the floor stands past it, and
// the near wall breaks where the headboard ends (cutAtClosedEnds: a level cargo top has the
// fence running on beside it).
constexpr double kShortestCab = 1.2;
constexpr double kLongestCab = 3.0;
// A headboard and the gap behind it take up to this much of a closed stretch's start.
constexpr double kHeadboardSearch = 0.45;
constexpr double kCabRoofBand = 0.06;
constexpr double kCabRoofLevelShare = 0.8;
constexpr std::size_t kMostPointsPastTheVehicle = 20;
constexpr double kCabRoofEndSupport = 0.7;
// A level roof ending the vehicle with no break in the near wall (the cab flush with the fences,
// its gap too narrow to show) is still the cab when nothing cab-like stands beyond the other
// end: a truck has a cab, and cargo against one end leaves the cab beyond the other. Less sure
// than a wall break: the cab may stand outside the crop.
constexpr double kOnlyCabRoofSupport = 0.6;
// Without the wall's break to place it, a headboard is looked for this far in front of the roof:
// the widest cab gaps (0.4 m) and the headboard's top.
constexpr double kHeadboardBeforeAFlushCab = 0.6;

struct CabRoof {
    double length = 0, height = 0;
};

// The closed stretch's length and the roof's height when it is a cab's roof ending the vehicle.
std::optional<CabRoof> cabRoofEndingTheVehicle(const PointList& points, const Frame& frame, const Box& box,
                                              double closedFrom, double railsEnd) {
    const double length = std::abs(railsEnd - closedFrom);
    if (length < kShortestCab || length > kLongestCab) return std::nullopt;
    const double outward = railsEnd > closedFrom ? 1.0 : -1.0;
    const double top = std::min(box.topLeft, box.topRight);
    std::vector<double> heights;
    std::size_t past = 0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double side = frame.side(p);
        if (side < box.right - kFootSideTolerance || side > box.left + kFootSideTolerance) continue;
        const double beyond = outward * (frame.along(p) - railsEnd);
        if (beyond > kRailPastClosedEnd) {
            past += p.z() > box.bottom + kClosingBelowRails;
            continue;
        }
        const double into = outward * (frame.along(p) - closedFrom);
        if (into < 0.0 || beyond > 0.0 || side < box.right + kFootSideTolerance || side > box.left - kFootSideTolerance)
            continue;
        // The roof proper: past the headboard and the gap behind it.
        if (into >= kHeadboardSearch && p.z() >= top - kClosingBelowRails) heights.push_back(p.z());
    }
    if (past > kMostPointsPastTheVehicle || heights.empty()) return std::nullopt;
    // One level surface, at the rails' height as the rail walk sees it: a roof standing higher
    // than kAboveRails would have risen over the rails and ended them at the cab.
    const double roof = quantile(heights, 0.5);
    if (roof >= top + kAboveRails) return std::nullopt;
    const auto level = std::count_if(heights.begin(), heights.end(), [&](double z) { return std::abs(z - roof) < kCabRoofBand; });
    if (static_cast<double>(level) < kCabRoofLevelShare * static_cast<double>(heights.size())) return std::nullopt;
    return CabRoof{length, roof};
}

// Between a headboard and the cab behind it lies a gap of up to about 0.3 m; the headboard's top
// closes a window of its own in front of it. Where that window starts (its inner edge), if seen.
constexpr double kNearestHeadboard = 0.1;
constexpr double kWindowLength = 0.15;
constexpr double kWindowStep = 0.05;

std::optional<double> headboardBefore(const PointList& points, const CompartmentSpan& span, double cabRoofStart,
                                      double outward) {
    for (double back = kHeadboardSearch; back >= kNearestHeadboard; back -= kWindowStep) {
        const double inner = cabRoofStart - outward * back;
        if (openShareBetween(points, span, inner, inner + outward * kWindowLength) == 0.0) return inner;
    }
    return std::nullopt;
}

// Where the compartment ends under a flush cab's roof: the roof's points, at its height between
// the rails, run unbroken from the rails' end inwards to where it begins (a stray point seen low
// does not end it, as it would end the closed stretch). The headboard's top, as high, stands in
// front of the cab's gap when the gap is open to the scanner: a short run of its own, at most a
// gap and a headboard's thickness before the roof.
constexpr double kRoofPointBand = 0.1;
constexpr double kRoofBreak = 0.1;
constexpr double kHeadboardTopLength = 0.3;

double flushCabsCompartmentEnd(const PointList& points, const Frame& frame, const Box& box, const CabRoof& roof,
                               double railsEnd, double outward) {
    const double reach = roof.length + kHeadboardBeforeAFlushCab + kHeadboardTopLength;
    std::vector<double> inward;  // distances in from the rails' end
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double side = frame.side(p);
        if (side < box.right + kFootSideTolerance || side > box.left - kFootSideTolerance) continue;
        if (std::abs(p.z() - roof.height) > kRoofPointBand) continue;
        const double in = outward * (railsEnd - frame.along(p));
        if (in >= 0.0 && in <= reach) inward.push_back(in);
    }
    std::sort(inward.begin(), inward.end());
    // The roof: unbroken from the rails' end.
    std::size_t i = 0;
    while (i + 1 < inward.size() && inward[i + 1] - inward[i] <= kRoofBreak) ++i;
    const double roofStart = inward.empty() ? roof.length : inward[i];
    // The headboard's top: the next run inwards, short, and not far.
    if (i + 1 < inward.size() && inward[i + 1] - roofStart <= kHeadboardBeforeAFlushCab) {
        std::size_t j = i + 1;
        while (j + 1 < inward.size() && inward[j + 1] - inward[j] <= kRoofBreak) ++j;
        if (inward[j] - inward[i + 1] <= kHeadboardTopLength) return railsEnd - outward * inward[j];
    }
    return railsEnd - outward * roofStart;
}

// Cargo standing taller than the fences closes the top as a headboard does, and its shadow hides
// what lies behind it from the scanner: the rails break off there and, seen sparsely, go on
// beyond. A headboard ends them (the cab behind stands lower, higher, or is flush and walked
// along). So a rail's points at its side and height, kRailGap to kLongestRiser past a closing,
// with nothing standing over them (a cab's side wall passes through the rail's height too, but
// runs on up), spread over kResumedRailPast with no roof between them, make the closing
// doubtful. How far they go on.
constexpr double kResumedRailPast = 0.5;
constexpr std::size_t kMinimumResumedRailPoints = 10;
constexpr double kResumedRailSupport = 0.4;

// A cab as high as the fences lines its roof's edges up with the rails too, but its roof shows
// between them at about their height (up to kCabRoofOverRails over them), if only sparsely, in
// kRoofSeenShare of the 25 cm bins `from` to `to` past `at`; beside a shadowed compartment
// nothing does.
constexpr double kCabRoofOverRails = 0.3;
constexpr double kRoofBin = 0.25;
constexpr double kRoofSeenShare = 0.3;

bool roofShowsBetween(const PointList& points, const Frame& frame, const Box& box, double at, double outward,
                      double from, double to) {
    const int roofBins = std::max(1, static_cast<int>((to - from) / kRoofBin));
    std::vector<char> roofSeen(static_cast<std::size_t>(roofBins), 0);
    const double top = std::min(box.topLeft, box.topRight);
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double side = frame.side(p);
        if (side < box.right + kFootSideTolerance || side > box.left - kFootSideTolerance) continue;
        if (p.z() < top - kRailHalfBand || p.z() > top + kCabRoofOverRails) continue;
        const int bin = static_cast<int>((outward * (frame.along(p) - at) - from) / kRoofBin);
        if (bin >= 0 && bin < roofBins) roofSeen[static_cast<std::size_t>(bin)] = 1;
    }
    return std::count(roofSeen.begin(), roofSeen.end(), 1) >= kRoofSeenShare * roofBins;
}

std::optional<double> railGoesOnPast(const PointList& points, const Frame& frame, const Box& box, double at,
                                     double outward) {
    constexpr double kBin = 0.2;
    const int bins = static_cast<int>(std::ceil(kLongestRiser / kBin));
    std::vector<double> clear;
    for (const auto& band : {topBand(points, frame, box.left, box.topLeft), topBand(points, frame, box.right, box.topRight)}) {
        const auto binOf = [&](const BandPoint& p) -> std::optional<int> {
            const double beyond = outward * (p.along - at);
            if (beyond < kRailGap || beyond >= kLongestRiser) return std::nullopt;
            return static_cast<int>(beyond / kBin);
        };
        std::vector<char> risen(static_cast<std::size_t>(bins), 0);
        for (const auto& p : band.above)
            if (const auto bin = binOf(p)) risen[static_cast<std::size_t>(*bin)] = 1;
        for (const auto& p : band.rail)
            if (const auto bin = binOf(p); bin && !risen[static_cast<std::size_t>(*bin)]) clear.push_back(outward * (p.along - at));
    }
    if (clear.size() < kMinimumResumedRailPoints) return std::nullopt;
    const auto [nearest, farthest] = std::minmax_element(clear.begin(), clear.end());
    if (*farthest - *nearest < kResumedRailPast) return std::nullopt;
    if (roofShowsBetween(points, frame, box, at, outward, *nearest, *farthest)) return std::nullopt;
    return *farthest;
}

// Each end goes to where the compartment's open top closes (a headboard, a gate, a cab): in,
// where the rails or the floor run on under or beside it, or out, where one rail still reaches
// it and the other thinned out before it (far from the scanner, or in an unevenly thinned cloud).
void cutAtClosedEnds(const PointList& points, const Frame& frame, const RailReach& reach, bool floorSeen, Box& box,
                     FaceLog& faces, std::vector<std::string>& evidence) {
    CompartmentSpan span = spanOf(box, frame);
    if (reach.valid) {
        span.front = std::max(span.front, reach.frontEither);
        span.rear = std::min(span.rear, reach.rearEither);
        span.bothRailsFront = reach.frontBoth;
        span.bothRailsRear = reach.rearBoth;
        span.eitherRailFront = reach.frontEither;
        span.eitherRailRear = reach.rearEither;
    }
    const ClosedEnds ends = findClosedEnds(points, span);
    // A rail running on well past a closing stretch leaves open whether it was the end or
    // cargo standing across the compartment.
    const bool frontRailBeyond = reach.valid && ends.front && reach.frontEither > *ends.front + kRailPastClosedEnd;
    const bool rearRailBeyond = reach.valid && ends.rear && reach.rearEither < *ends.rear - kRailPastClosedEnd;
    const auto outward = [](Face face) { return face == Face::Front ? 1.0 : -1.0; };
    auto closeAt = [&](Face face, const char* name, double& end, double at, bool railBeyond, double gradual) {
        // The floor seen on past the closing, between the fences and along the rail: cargo
        // standing across the compartment, and its end lies where the rail and the floor end.
        const double railPast = outward(face) * ((face == Face::Front ? reach.frontEither : reach.rearEither) - at);
        if (railBeyond && floorSeen && floorRunsPast(points, frame, box, box.bottom, at, outward(face), railPast)) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "the top closes %.2f m in from the %s end over cargo: the floor and a rail run on past it",
                          std::abs(end - at), face == Face::Front ? "front" : "rear");
            evidence.push_back(text);
            return;
        }
        evidence.push_back(describe(name, end, at));
        end = at;
        if (!railBeyond && gradual > kGradualClosing && standsHighAboveTheRails(points, frame, box, at, at - outward(face) * gradual)) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "where the open top closes, gradually over %.1f m (a tall roof seen sparsely, or cargo "
                          "taller than the fences before the end)",
                          gradual);
            faces.setClosed(face, text, kGradualClosingSupport);
            return;
        }
        if (!railBeyond) {
            if (const auto past = railGoesOnPast(points, frame, box, at, outward(face))) {
                char text[200];
                std::snprintf(text, sizeof text,
                              "where the open top closes, with a rail's points going on %.1f m past it after a gap "
                              "(cargo taller than the fences hiding the compartment beyond?)",
                              *past);
                faces.setClosed(face, text, kResumedRailSupport);
                return;
            }
            faces.setClosed(face, "where the open top closes (headboard, gate or cab)", 1.0);
            return;
        }
        // The fence ends at a headboard or a gate (the cab behind stands beyond a gap, or
        // inside the fences' line), and runs on past cargo: a near wall that runs unbroken up to
        // where the top closes and ends or breaks just past it makes that the end, the rail
        // running on along the cab, if no farther than a cab is long. (A wall already broken
        // before it had the cab's gap there: the top closed on the cab's roof.)
        const double out = outward(face);
        const NearWall wall = nearWallAlong(points, spanOf(box, frame), box.bottom, at - out * kFenceBeforeTheEnd,
                                            at + out * kHeadboardSearch);
        if (railPast <= kLongestCab && wall.seen && wall.breakAt && out * (*wall.breakAt - at) >= -kWallBreakBeforeTheEnd) {
            faces.setClosed(face, "where the open top closes and the near wall ends, with a rail running on past it",
                            kClosedEndWallEndsSupport);
            return;
        }
        faces.markRailRunsOnPast(face);
        faces.setClosed(face, "where the open top closes, with a rail running on past it", kClosedEndRailBeyondSupport);
    };
    if (ends.front)
        closeAt(Face::Front, "front end to where the top closes", box.front, *ends.front, frontRailBeyond, ends.frontGradual);
    if (ends.rear)
        closeAt(Face::Rear, "rear end to where the top closes", box.rear, *ends.rear, rearRailBeyond, ends.rearGradual);
    auto unresolved = [&](Face face, double& end, double from) {
        const double out = outward(face);
        const CompartmentSpan here = spanOf(box, frame);
        const auto cabRoof = cabRoofEndingTheVehicle(points, frame, box, from, end);
        // The near wall breaks between the headboard and the cab; a fence runs on past cargo.
        const NearWall wall = nearWallAlong(points, here, box.bottom, from - out * kHeadboardSearch, end);
        const bool breakAtTheStart = wall.breakAt && std::abs(*wall.breakAt - from) <= kHeadboardSearch;
        std::optional<double> headboard;
        if (cabRoof && breakAtTheStart) {
            // A break past where the top closes: that closing is the headboard's top, the gap
            // behind it too narrow to open the top. A break before it: the top closes at the
            // cab's roof, and the headboard stands in front of the gap.
            headboard = out * (*wall.breakAt - from) >= 0.0 ? std::optional<double>(from)
                                                                : headboardBefore(points, here, from, out);
        }
        if (headboard) {
            char text[220];
            std::snprintf(text, sizeof text,
                          "where the top closes in front of a level roof at the rails' height that ends the vehicle "
                          "%.1f m on (a headboard, and a cab as high and as wide as the fences)",
                          cabRoof->length);
            evidence.push_back(describe(face == Face::Front ? "front end to the headboard before a cab's roof"
                                                            : "rear end to the headboard before a cab's roof",
                                        end, *headboard));
            end = *headboard;
            faces.setClosed(face, text, kCabRoofEndSupport);
            return;
        }
        if (cabRoof && !breakAtTheStart) {
            const double otherEnd = face == Face::Front ? box.rear : box.front;
            if (!beyondEnd(points, frame.forward, frame.left, otherEnd, -out, box.right, box.left, box.bottom).cabLike()) {
                const double start = flushCabsCompartmentEnd(points, frame, box, *cabRoof, end, out);
                char text[240];
                std::snprintf(text, sizeof text,
                              "where a level roof at the rails' height begins that ends the vehicle %.1f m on, with "
                              "nothing cab-like beyond the other end: the cab's roof",
                              std::abs(end - start));
                evidence.push_back(describe(face == Face::Front ? "front end to where a cab's roof begins"
                                                                : "rear end to where a cab's roof begins",
                                            end, start));
                end = start;
                faces.setClosed(face, text, kOnlyCabRoofSupport);
                return;
            }
        }
        char text[200];
        if (!cabRoof && wall.seen && !wall.breakAt) {
            std::snprintf(text, sizeof text,
                          "where the rails end, with the near wall running on unbroken under a top closed for the "
                          "last %.1f m (cargo loaded against the end)",
                          std::abs(end - from));
            faces.set(face, "edge", text, kCargoAgainstEndSupport);
            return;
        }
        if (!cabRoof && closedAboveTheRails(points, frame, box, from, end)) {
            std::snprintf(text, sizeof text,
                          "where the rails end under cargo taller than the fences loaded %.1f m deep against the end",
                          std::abs(end - from));
            faces.set(face, "edge", text, kCargoAgainstEndSupport);
            return;
        }
        std::snprintf(text, sizeof text,
                      "where the rails end, %.1f m past where the top closes without opening again "
                      "(a cab roof as high as the fences, or cargo against the end)",
                      std::abs(end - from));
        faces.set(face, "edge", text, kUnresolvedEndSupport);
        std::snprintf(text, sizeof text,
                      "where the rails end, under a top closed for the last %.1f m: cargo against the end, the cab "
                      "standing beyond the front",
                      std::abs(end - from));
        faces.awayFromTheCab(face, text, kCargoAgainstEndSupport);
    };
    if (ends.frontUnresolved) unresolved(Face::Front, box.front, *ends.frontUnresolved);
    if (ends.rearUnresolved) unresolved(Face::Rear, box.rear, *ends.rearUnresolved);
}

// A roof seen from 3.3 m at grazing incidence thins out towards its far end, and its outline
// can stop metres short. A van's side walls run the body's full length right up to the roof:
// where a wall's top band reaches past the roof's end, that end is not measured, and the points
// do not tell which of the two it is (the wall's band can also be a cab just under the roof).
constexpr double kWallTopBand = 0.15;
constexpr double kRoofShortOfWall = 0.3;
constexpr double kRoofShortSupport = 0.4;
constexpr std::size_t kMinimumWallTopPoints = 50;

// The scanner beside a van sees its near wall's outer face up to the roof; a level top over
// an open body (cargo above the fences, a cab roof) has no wall under it.
constexpr double kWallUnderRoofCell = 0.25;
constexpr double kWallUnderRoofCover = 0.5;
constexpr double kNoWallUnderRoofSupport = 0.3;

// The larger share of the box's length, in 25 cm cells, over which either side's wall has
// points right under the roof.
double wallCoverUnderRoof(const std::vector<double>& leftAlongs, const std::vector<double>& rightAlongs,
                          const Box& box) {
    const int cells = std::max(1, static_cast<int>((box.front - box.rear) / kWallUnderRoofCell));
    double best = 0.0;
    for (const auto* alongs : {&leftAlongs, &rightAlongs}) {
        std::vector<char> seen(static_cast<std::size_t>(cells), 0);
        for (double a : *alongs) {
            const int cell = static_cast<int>((a - box.rear) / kWallUnderRoofCell);
            if (cell >= 0 && cell < cells) seen[static_cast<std::size_t>(cell)] = 1;
        }
        best = std::max(best, static_cast<double>(std::count(seen.begin(), seen.end(), 1)) / cells);
    }
    return best;
}

void checkRoofAgainstWalls(const PointList& points, const Frame& frame, const Box& box, FaceLog& faces,
                           std::vector<std::string>& evidence) {
    const double top = std::min(box.topLeft, box.topRight);
    std::vector<double> alongs, leftAlongs, rightAlongs;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (p.z() > top + kRoofThickness || p.z() < top - kWallTopBand) continue;
        const double side = frame.side(p);
        const bool left = std::abs(side - box.left) <= kFootSideTolerance;
        const bool right = std::abs(side - box.right) <= kFootSideTolerance;
        if (!left && !right) continue;
        alongs.push_back(frame.along(p));
        (left ? leftAlongs : rightAlongs).push_back(alongs.back());
    }
    char text[200];
    const double cover = wallCoverUnderRoof(leftAlongs, rightAlongs, box);
    if (cover < kWallUnderRoofCover) {
        std::snprintf(text, sizeof text,
                      "a level top with a side wall under it along only %.0f %% of its length (cargo or a "
                      "cab roof over an open body?)",
                      100.0 * cover);
        faces.set(Face::Top, "plane", text, kNoWallUnderRoofSupport);
        evidence.push_back(std::string("top: ") + text);
    }
    if (alongs.size() < kMinimumWallTopPoints) return;
    const double first = quantile(alongs, 0.002);
    const double last = quantile(alongs, 0.998);
    if (last - box.front > kRoofShortOfWall) {
        std::snprintf(text, sizeof text, "the roof's outline, %.1f m short of the side wall's top", last - box.front);
        faces.set(Face::Front, "plane", text, kRoofShortSupport);
        evidence.push_back(std::string("front end: ") + text);
    }
    if (box.rear - first > kRoofShortOfWall) {
        std::snprintf(text, sizeof text, "the roof's outline, %.1f m short of the side wall's top", box.rear - first);
        faces.set(Face::Rear, "plane", text, kRoofShortSupport);
        evidence.push_back(std::string("rear end: ") + text);
    }
}

// The four longitudinal edges of the box: top-left, bottom-left, bottom-right, top-right.
EdgeQuad edgesOf(const Box& box, const Frame& frame) {
    auto edge = [&](double side, double height) {
        return LineSegment{frame.point(box.rear, side, height), frame.point(box.front, side, height)};
    };
    return EdgeQuad{edge(box.left, box.topLeft), edge(box.left, box.bottom), edge(box.right, box.bottom),
                    edge(box.right, box.topRight)};
}

// Only one fence's top found as a line (a slatted or cargo-hidden far fence breaks into pieces
// too small for planes): the far fence's top from the points at its height, added as an edge.
// The near rail is the highest edge; every edge must lie near its side, else the edges show
// more than one fence and the pair failed for another reason.
bool withFarRailFromPoints(const PointList& points, const Frame& frame, const CrossSectionSettings& settings,
                           std::vector<Edge>& edges, std::vector<std::string>& evidence) {
    constexpr double kOneSide = 0.3;
    if (edges.empty()) return false;
    const auto highest = std::max_element(edges.begin(), edges.end(),
                                          [](const Edge& a, const Edge& b) { return a.height < b.height; });
    for (const auto& e : edges)
        if (std::abs(e.side - highest->side) > kOneSide) return false;
    const TopRail nearRail{highest->side, highest->height, highest->first, highest->last, highest->covered};
    FarRailSearch search;
    search.minimumWidth = std::max(search.minimumWidth, settings.minimumWidth);
    const auto far = findFarTopRail(points, frame.forward, frame.left, nearRail, search);
    if (!far) return false;
    edges.push_back({far->side, far->height, far->first, far->last, far->covered});
    char text[160];
    std::snprintf(text, sizeof text, "far top rail from the points at its height (%.2f m), no line found on it",
                  far->height);
    evidence.push_back(text);
    return true;
}

// A vehicle parked between the scanner and a van hides the wall's lower part, as it hides a
// fence's foot: the wall's lowest covered band is then where the wall comes into sight over the
// neighbour. Something standing higher than that edge, kNeighbourGap to kShadowCasterReach out
// from the wall on the scanner's side, along at least half the body (in 25 cm cells: a mirror, a
// post or a car's corner hides a short piece only), makes it so.
struct ShadowCaster {
    double distance = 0, rise = 0;
};
constexpr double kShadowCasterReach = 3.0;
constexpr double kShadowCasterCell = 0.25;
constexpr double kShadowCasterCover = 0.5;

// `outward`: from the wall away from the body, towards the scanner.
std::optional<ShadowCaster> standingHigherBesideTheWall(const PointList& points, const Frame& frame, const Edge& lowest,
                                                        double outward) {
    const int cells = std::max(1, static_cast<int>((lowest.last - lowest.first) / kShadowCasterCell));
    std::vector<char> covered(static_cast<std::size_t>(cells), 0);
    std::vector<double> outs, rises;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double out = outward * (frame.side(p) - lowest.side);
        const int cell = static_cast<int>((frame.along(p) - lowest.first) / kShadowCasterCell);
        if (out < kNeighbourGap || out > kShadowCasterReach || cell < 0 || cell >= cells || p.z() <= lowest.height) continue;
        covered[static_cast<std::size_t>(cell)] = 1;
        outs.push_back(out);
        rises.push_back(p.z() - lowest.height);
    }
    if (std::count(covered.begin(), covered.end(), 1) < kShadowCasterCover * cells) return std::nullopt;
    return ShadowCaster{quantile(outs, 0.1), quantile(rises, 0.9)};
}

// With the scanner's place known (the site's), what a neighbour hides is measured, not guessed:
// the ray from the scanner over each of its points meets the wall at a height and an along
// position; in each 25 cm cell the highest of them is the shadow's line. Where that line lies
// within kShadowLineBand of the edge along half the body or more, the edge is the shadow's
// line. Where a shadow falls along half the body or more and misses the edge in most of it, the
// neighbour does not make the edge (a car too low to hide a high van's) and the edge is the
// bottom. Anything between, the points decide as without the scanner: the cloud holds only what
// lies in the parking area, so a neighbour is often seen along part of the body only, and a
// short shadow (a post's, a person's) can end at the edge's height by chance.
constexpr double kShadowLineBand = 0.15;
// A point this close to the scanner's side of the wall, or beyond it, casts no shadow onto it.
constexpr double kNearestToTheScanner = 0.2;

struct ShadowOnTheWall {
    int cells = 0, cast = 0, onTheEdge = 0;
};

ShadowOnTheWall shadowOnTheWall(const PointList& points, const Frame& frame, const Edge& lowest, double outward,
                                const Eigen::Vector3d& scanner) {
    const double scannerOut = outward * (frame.side(scanner) - lowest.side);
    const double scannerAlong = frame.along(scanner);
    const int cells = std::max(1, static_cast<int>((lowest.last - lowest.first) / kShadowCasterCell));
    std::vector<double> line(static_cast<std::size_t>(cells), -std::numeric_limits<double>::infinity());
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double out = outward * (frame.side(p) - lowest.side);
        if (out < kNeighbourGap || out > scannerOut - kNearestToTheScanner || p.z() >= scanner.z()) continue;
        // Similar triangles from the scanner, over the point, on to the wall.
        const double stretch = scannerOut / (scannerOut - out);
        const double along = scannerAlong + (frame.along(p) - scannerAlong) * stretch;
        const int cell = static_cast<int>(std::floor((along - lowest.first) / kShadowCasterCell));
        if (cell < 0 || cell >= cells) continue;
        auto& highest = line[static_cast<std::size_t>(cell)];
        highest = std::max(highest, scanner.z() + (p.z() - scanner.z()) * stretch);
    }
    ShadowOnTheWall shadow;
    shadow.cells = cells;
    for (double height : line) {
        if (!std::isfinite(height)) continue;
        ++shadow.cast;
        shadow.onTheEdge += std::abs(height - lowest.height) <= kShadowLineBand;
    }
    return shadow;
}

// A box body's floor stands at most about this high (1.45 m on the highest trucks); a wall whose
// lowest edge is higher, with no wheel or step seen under it, has its lower part hidden.
constexpr double kHighestBodyFloor = 1.5;

// Why a van's near wall's lowest edge, taken along the body (`lowest.first` to `.last`), may
// not be the body's bottom; nothing when the points do not doubt it. `scanner`: where it stood,
// in the fit's frame, when known.
std::optional<std::string> hiddenLowerWall(const PointList& points, const Frame& frame, const Box& box,
                                           const Edge& lowest, const std::optional<Eigen::Vector3d>& scanner) {
    const double outward = lowest.side > 0.5 * (box.left + box.right) ? 1.0 : -1.0;
    char text[220];
    bool shadowMissesTheEdge = false;
    if (scanner && outward * (frame.side(*scanner) - lowest.side) > kNeighbourGap + kNearestToTheScanner) {
        const ShadowOnTheWall shadow = shadowOnTheWall(points, frame, lowest, outward, *scanner);
        if (shadow.onTheEdge >= kShadowCasterCover * shadow.cells) {
            std::snprintf(text, sizeof text,
                          "seen from the scanner, the shadow of something beside the wall ends at that edge along "
                          "%.0f %% of the body: the wall's lower part may be hidden",
                          100.0 * shadow.onTheEdge / shadow.cells);
            return text;
        }
        shadowMissesTheEdge = shadow.cast >= kShadowCasterCover * shadow.cells && shadow.onTheEdge < 0.5 * shadow.cast;
    }
    if (!shadowMissesTheEdge) {
        if (const auto higher = standingHigherBesideTheWall(points, frame, lowest, outward)) {
            std::snprintf(text, sizeof text,
                          "something %.1f m out from the wall stands %.2f m higher and may hide the wall's lower part",
                          higher->distance, higher->rise);
            return text;
        }
    }
    if (lowest.height > kHighestBodyFloor && pointsUnderFoot(points, frame, lowest, box) == 0) {
        std::snprintf(text, sizeof text,
                      "it is %.2f m up with nothing of the vehicle seen under it (no wheel, no step): the wall's "
                      "lower part may be hidden",
                      lowest.height);
        return text;
    }
    return std::nullopt;
}

// A closed body whose roof is out of sight (algorithm.md): the near side wall and an end face.
CrossSectionFit fitFromSideWall(const std::vector<DetectedPlane>& planes, const PointList& points,
                                const Frame& frame, const std::optional<Eigen::Vector3d>& scanner) {
    CrossSectionFit fit;
    std::string why;
    const auto body = fitSideWallBody(planes, points, frame.forward, frame.left, why);
    if (!body) {
        fit.failure = "fewer than 4 longitudinal edges found (" + why + ")";
        return fit;
    }
    fit.bodyType = "box";
    Box box;
    box.left = std::max(body->nearSide, body->farSide);
    box.right = std::min(body->nearSide, body->farSide);
    box.bottom = body->bottom;
    box.topLeft = box.topRight = body->top;
    box.rear = body->rear;
    box.front = body->front;
    FaceLog faces;
    const bool nearIsLeft = body->nearSide > body->farSide;
    faces.set(nearIsLeft ? Face::Left : Face::Right, "plane", "the near side wall", 1.0);
    faces.set(nearIsLeft ? Face::Right : Face::Left, body->widthFromPrior ? "prior" : "plane", body->widthEvidence,
              body->widthFromPrior ? kPriorSupport : kEndFaceWidthSupport);
    faces.set(Face::Top, "edge", "the near side wall's top edge", kWallEdgeSupport);
    if (const auto doubt =
            hiddenLowerWall(points, frame, box, Edge{body->nearSide, body->bottom, box.rear, box.front, 0.0}, scanner))
        faces.set(Face::Bottom, "edge", "the near side wall's lower edge, but " + *doubt, kShadowedFootSupport);
    else
        faces.set(Face::Bottom, "edge", "the near side wall's lower edge", kWallEdgeSupport);
    faces.set(Face::Front, "edge", "the near side wall's end", kWallEdgeSupport);
    faces.set(Face::Rear, "edge", "the near side wall's end", kWallEdgeSupport);
    fit.evidence.push_back("closed body, roof not seen: near side, top, bottom and ends from the side wall, "
                           "the far side from " + body->widthEvidence);
    fit.edges = edgesOf(box, frame);
    fit.faces = faces.list();
    return fit;
}

}  // namespace

CrossSectionFit fitCrossSection(const std::vector<LineSegment>& lines,
                                const std::vector<DetectedPlane>& planes, const PointList& points,
                                const CrossSectionSettings& settings, const std::optional<Eigen::Vector3d>& scanner) {
    CrossSectionFit fit;
    const LineSegment* longest = nullptr;
    for (const auto& line : lines)
        if (std::abs(line.direction().z()) < kLevelSine && (!longest || line.length() > longest->length()))
            longest = &line;
    if (!longest) {
        fit.failure = "no level line segment found";
        return fit;
    }
    Frame frame;
    frame.forward = Eigen::Vector3d(longest->direction().x(), longest->direction().y(), 0).normalized();
    if (frame.forward.x() < 0) frame.forward = -frame.forward;
    frame.left = frame.up.cross(frame.forward);
    alignWithSideWalls(planes, frame);

    auto edges = candidateEdges(lines, *longest, frame, settings);
    Box box;
    FaceLog faces;
    RailReach rails;
    const DetectedPlane* roof = findRoof(planes, edges, frame, settings);
    const bool isBox = roof != nullptr;
    fit.bodyType = isBox ? "box" : "fence";
    const Edge* leftTop = nullptr;
    const Edge* rightTop = nullptr;
    bool railPair = !isBox && findTopPair(edges, settings, points, frame, box, leftTop, rightTop);
    bool farRailFromPoints = false;
    if (!isBox && !railPair && withFarRailFromPoints(points, frame, settings, edges, fit.evidence))
        railPair = farRailFromPoints = findTopPair(edges, settings, points, frame, box, leftTop, rightTop);
    auto railName = [&](const Edge* rail, const char* name) {
        return std::string(name) + (farRailFromPoints && rail == &edges.back() ? ", from the points at its height" : "");
    };
    if (isBox) {
        boxFromRoof(*roof, points, frame, box);
        fit.evidence.push_back("top, sides and ends from the roof plane");
        const double roofCover = std::min(1.0, roof->length / std::max(1e-9, box.front - box.rear));
        for (Face f : {Face::Left, Face::Right, Face::Top, Face::Front, Face::Rear})
            faces.set(f, "plane", "the roof's outline", roofCover);
    } else if (railPair) {
        const Box before = box;
        // The rails' reach depends on their sides and heights only, which stay fixed until the
        // wall planes refine the sides: measured once, for the ends, their support and the cut.
        rails = railReach(points, frame, box);
        endAtRails(rails, box);
        fit.evidence.push_back(describe("front end to the top rails", before.front, box.front));
        fit.evidence.push_back(describe("rear end to the top rails", before.rear, box.rear));
        // A rail's side and height are measured well by any long piece of it; its end is not.
        const double length = std::max(1e-9, box.front - box.rear);
        const double leftCover = std::min(1.0, leftTop->covered / length);
        const double rightCover = std::min(1.0, rightTop->covered / length);
        faces.set(Face::Left, "edge", railName(leftTop, "the left top rail"), kRailBase + leftCover);
        faces.set(Face::Right, "edge", railName(rightTop, "the right top rail"), kRailBase + rightCover);
        faces.set(Face::Top, "edge", "both top rails", kRailBase + std::min(leftCover, rightCover));
        const double frontSpread = rails.valid ? rails.frontEither - rails.frontBoth : 0.0;
        const double rearSpread = rails.valid ? rails.rearBoth - rails.rearEither : 0.0;
        const double scale = (length + (box.left - box.right) + std::min(box.topLeft, box.topRight)) / 3.0;
        if (rails.valid) {
            faces.set(Face::Front, "edge", railEndDetail(frontSpread), railEndSupport(frontSpread, scale));
            faces.set(Face::Rear, "edge", railEndDetail(rearSpread), railEndSupport(rearSpread, scale));
        } else {
            // Too few points at the rails' height to walk them: the ends are where the lines end,
            // and lines run on along a cab's side wall.
            for (Face face : {Face::Front, Face::Rear})
                faces.set(face, "edge", "where the top edges' lines end (too few points at the rails' height to follow them)",
                          kLineEndSupport);
        }
    } else {
        return fitFromSideWall(planes, points, frame, scanner);
    }
    if (isBox) extendToEdges(edges, box.topLeft, box);
    const double top = std::min(box.topLeft, box.topRight);
    const double sideCentre = 0.5 * (box.left + box.right);

    const Edge* footEdge = findBottomEdge(edges, box, isBox ? nullptr : &points, frame);
    const bool hasFoot = footEdge != nullptr;
    const double foot = hasFoot ? footEdge->height : 0.0;
    const DetectedPlane* floor =
        isBox ? nullptr : findFloor(planes, box, frame, settings, hasFoot ? &foot : nullptr);
    std::optional<FloorReach> floorEnds;
    if (floor) {
        box.bottom = floor->centroid.z();
        const double lowest = hasFoot ? foot - kFloorUnderCargo : box.bottom - kMaximumFloorAboveFoot - 0.3;
        if (const auto under = floorBandBelow(points, frame, box, box.bottom - kFloorUnderCargo, lowest, scanner)) {
            char text[160];
            std::snprintf(text, sizeof text, "the floor's points between the cargo, %.2f m under a cargo top's plane",
                          box.bottom - *under);
            box.bottom = *under;
            fit.evidence.push_back(std::string("bottom from ") + text);
            faces.set(Face::Bottom, "points", text, kFloorPlaneSupport);
        } else {
            fit.evidence.push_back("bottom from the floor plane");
            faces.set(Face::Bottom, "plane", "the floor plane", kFloorPlaneSupport);
        }
        const Box before = box;
        floorEnds = floorReach(box.bottom, points, frame, box);
        extendToFloorEnds(floorEnds, settings.endTolerance, box);
        confirmRailEndsByTheFloor(rails, floorEnds, box, faces);
        fit.evidence.push_back(describe("front end to the floor's end", before.front, box.front));
        fit.evidence.push_back(describe("rear end to the floor's end", before.rear, box.rear));
    } else if (hasFoot && isBox) {
        if (box.topLeft - foot < kLowestClosedBody) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "no truck compartment: a flat top only %.2f m above the body's lowest edge is "
                          "a flatbed's deck or a low load, not a closed body's roof",
                          box.topLeft - foot);
            fit.failure = text;
            return fit;
        }
        box.bottom = foot;
        fit.evidence.push_back("bottom from the lowest edge");
        extendToEdges(edges, box.bottom, box);
        const Edge alongTheBody{footEdge->side, foot, box.rear, box.front, 0.0};
        if (const auto doubt = hiddenLowerWall(points, frame, box, alongTheBody, scanner))
            faces.set(Face::Bottom, "edge", "the lowest edge of the body, but " + *doubt, kShadowedFootSupport);
        else
            faces.set(Face::Bottom, "edge", "the lowest edge of the body", 1.0);
    } else if (hasFoot) {
        box.bottom = foot + settings.typicalFloorThickness;
        fit.evidence.push_back("floor not seen: bottom from the wall foot plus a typical floor slab");
        char text[200];
        if (const Edge* shadow = shadowOverFoot(edges, *footEdge, box)) {
            std::snprintf(text, sizeof text,
                          "the wall's lowest edge plus a typical floor slab, but something %.1f m beside the wall "
                          "stands %.2f m higher and may hide the wall's foot",
                          std::abs(shadow->side - footEdge->side), shadow->height - footEdge->height);
            faces.set(Face::Bottom, "prior", text, kShadowedFootSupport);
        } else if (pointsUnderFoot(points, frame, *footEdge, box) == 0) {
            faces.set(Face::Bottom, "prior",
                      "the wall's lowest edge plus a typical floor slab, but nothing of the vehicle is seen under "
                      "that edge (no wheel, no step): it may be where the wall comes into sight over a nearer "
                      "fence, not its foot",
                      kShadowedFootSupport);
        } else {
            faces.set(Face::Bottom, "prior", "the wall foot plus a typical floor slab", kPriorSupport);
        }
    } else {
        fit.failure = "fewer than 4 longitudinal edges found (no floor and no bottom edge)";
        return fit;
    }
    if (!isBox) {
        confirmRailEndsByTheNearWall(rails, points, frame, box, faces);
        cutAtClosedEnds(points, frame, rails, floor != nullptr, box, faces, fit.evidence);
    }
    const double endCentre = 0.5 * (box.front + box.rear);
    const bool inner = !isBox;
    const Span alongBox{frame.forward, box.rear, box.front};
    const Span acrossBox{frame.left, box.right, box.left};
    if (refineWithPlanes(planes, frame.left, alongBox, box.left, sideCentre, inner,
                         settings.surfaceTolerance, box.bottom, top, "left side", fit.evidence))
        faces.set(Face::Left, "plane", "the left wall's plane", 1.0);
    if (refineWithPlanes(planes, frame.left, alongBox, box.right, sideCentre, inner,
                         settings.surfaceTolerance, box.bottom, top, "right side", fit.evidence))
        faces.set(Face::Right, "plane", "the right wall's plane", 1.0);
    const double frontTolerance = faces.closed(Face::Front) ? kClosedEndTolerance : settings.endTolerance;
    const double rearTolerance = faces.closed(Face::Rear) ? kClosedEndTolerance : settings.endTolerance;
    // A headboard or a gate ends the floor and the rails; a face with the floor running on past
    // it, or both rails running on over an open top, stands inside the compartment: cargo, and
    // the end lies beyond. (Both rails can run on past a headboard along a cab as high as the
    // fences, but the cab's roof closes the top there.)
    const auto nothingRunsPast = [&](double outward) {
        return [&, outward](double at) {
            if (isBox) return true;
            // The fences end at the headboard or the gate: a plane beyond where the rails end,
            // with that face standing inside it across an empty gap, is a cab's back wall seen
            // through the gap.
            if (rails.valid && outward * (at - (outward > 0 ? rails.frontEither : rails.rearEither)) > kPlaneBeyondTheRails &&
                faceInsideAcrossAGap(points, frame, box, at, outward))
                return false;
            const double railPast =
                rails.valid ? outward * ((outward > 0 ? rails.frontEither : rails.rearEither) - at) : 0.0;
            if (floor && floorRunsPast(points, frame, box, box.bottom, at, outward, railPast)) return false;
            if (!rails.valid) return true;
            const double railsEnd = outward > 0 ? rails.frontBoth : rails.rearBoth;
            if (outward * (railsEnd - at) < kRailsPastEndFace) return true;
            return openShareBetween(points, spanOf(box, frame), at, railsEnd) < kOpenBeyondCargo;
        };
    };
    // How far one rail runs on past an end face with the top beyond closed by something standing
    // above the rails (cargo taller than the fences, against the end); 0 when it does not.
    const auto railRunsPastUnderCargo = [&](double outward) {
        if (isBox || !rails.valid) return 0.0;
        const double end = outward > 0 ? box.front : box.rear;
        const double railEnd = outward > 0 ? rails.frontEither : rails.rearEither;
        const double past = outward * (railEnd - end);
        if (past <= kRailPastEndConstruction) return 0.0;
        // Along a cab as high as the fences a rail runs on past the headboard by the cab's length
        // at most; farther than that, the compartment goes on past the face.
        if (faces.railRunsOnPast(outward > 0 ? Face::Front : Face::Rear) && past > kLongestCab) return past;
        return closedAboveTheRails(points, frame, box, end, railEnd) ? past : 0.0;
    };
    if (refineWithPlanes(planes, frame.forward, acrossBox, box.front, endCentre, inner, frontTolerance,
                         box.bottom, top, "front end", fit.evidence, nothingRunsPast(1.0)))
        setEndPlane(Face::Front, "the front end's plane", railRunsPastUnderCargo(1.0), faces);
    if (refineWithPlanes(planes, frame.forward, acrossBox, box.rear, endCentre, inner, rearTolerance,
                         box.bottom, top, "rear end", fit.evidence, nothingRunsPast(-1.0)))
        setEndPlane(Face::Rear, "the rear end's plane", railRunsPastUnderCargo(-1.0), faces);
    if (isBox) checkRoofAgainstWalls(points, frame, box, faces, fit.evidence);
    if (box.left - box.right < settings.minimumWidth || box.front - box.rear <= 0.0 ||
        box.topLeft <= box.bottom || box.topRight <= box.bottom) {
        fit.failure = "degenerate cross-section";
        return fit;
    }
    if (!isBox) {
        const double closed = longestClosedStretch(points, spanOf(box, frame));
        if (closed > kMaximumClosedStretch) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "a %.1f m stretch of the box is covered across its width above the rails: "
                          "a roof or a cab lies inside it",
                          closed);
            fit.doubts.push_back(text);
        }
    }
    fit.edges = edgesOf(box, frame);
    fit.faces = faces.list();
    if (!isBox) {
        const CompartmentSpan span = spanOf(box, frame);
        for (auto& face : fit.faces) {
            if (face.face == "front") face.nearWallPast = nearWallPast(points, span, box.bottom, box.front, 1.0, kWallPastReach);
            if (face.face == "rear") face.nearWallPast = nearWallPast(points, span, box.bottom, box.rear, -1.0, kWallPastReach);
        }
    }
    return fit;
}

}  // namespace wltcl::core
