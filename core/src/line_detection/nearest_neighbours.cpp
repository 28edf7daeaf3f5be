#include "wltcl/core/line_detection/nearest_neighbours.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace wltcl::core {
namespace {

// Consecutive points searched together: at most this many, and only those within
// kGroupExtent neighbourhood radii of the first, so a jump along the Z-order curve starts a new
// group instead of widening this one.
constexpr std::size_t kGroupSize = 24;
constexpr float kGroupExtent = 1.5f;
// The group's candidate ball reaches this many of the previous point's neighbourhood radii past
// the members. Each member then knows every point within its own remaining margin; when fewer
// than k lie within it (the neighbourhood grew), the member gets a search of its own.
constexpr float kCandidateReach = 1.25f;
// A member first keeps only the candidates within this many of its predecessor's radii, which
// usually already holds k of them; selecting from a short list is the costly step.
constexpr float kFirstGuess = 1.08f;
// Bounds are widened a hair, so float rounding can never drop the k-th neighbour itself.
constexpr float kBoundMargin = 1.0001f;

// Sort key: the squared distance's bits (non-negative floats order like their bit patterns)
// above the index, so one integer sort orders by distance and breaks ties by index.
std::uint64_t sortKey(float squaredDistance, std::uint32_t index) {
    std::uint32_t bits;
    std::memcpy(&bits, &squaredDistance, sizeof bits);
    return (static_cast<std::uint64_t>(bits) << 32) | index;
}

float keyDistance(std::uint64_t key) {
    const auto bits = static_cast<std::uint32_t>(key >> 32);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// Per-thread working memory of one searchRange call.
struct Scratch {
    explicit Scratch(int k)
        : row(static_cast<std::size_t>(k)), rowDistances(static_cast<std::size_t>(k)),
          placed(static_cast<std::size_t>(k)) {}
    std::vector<std::uint32_t> row;
    std::vector<float> rowDistances;
    PointArray<std::uint32_t> candidates;
    std::vector<float> x, y, z, distances;
    std::vector<float> keptDistances;
    std::vector<std::uint32_t> keptIndices;
    std::vector<std::uint8_t> placed;
    std::vector<std::uint64_t> keys;
};

}  // namespace

NearestNeighbourSearch::NearestNeighbourSearch(const PointList& points, int k) : points_(points), k_(k), boxes_(points) {}

namespace {

// Every point within `radius` of `centre`, with its coordinates copied into flat arrays for the
// distance loop.
void collectCandidates(const BoxHierarchy& tree, const PointList& points, const Eigen::Vector3f& centre,
                       float radius, Scratch& scratch) {
    scratch.candidates.clear();
    tree.collectWithin(centre, radius, scratch.candidates);
    const std::size_t count = scratch.candidates.size();
    scratch.x.resize(count);
    scratch.y.resize(count);
    scratch.z.resize(count);
    scratch.distances.resize(count);
    for (std::size_t c = 0; c < count; ++c) {
        const Eigen::Vector3f& p = points[scratch.candidates[c]];
        scratch.x[c] = p.x();
        scratch.y[c] = p.y();
        scratch.z[c] = p.z();
    }
}

void measureCandidates(const Eigen::Vector3f& point, Scratch& scratch) {
    const std::size_t count = scratch.candidates.size();
    const float px = point.x(), py = point.y(), pz = point.z();
    float* distances = scratch.distances.data();
    const float* x = scratch.x.data();
    const float* y = scratch.y.data();
    const float* z = scratch.z.data();
    for (std::size_t c = 0; c < count; ++c) {
        const float dx = x[c] - px, dy = y[c] - py, dz = z[c] - pz;
        distances[c] = dx * dx + dy * dy + dz * dz;
    }
}

// The measured candidates within `bound`, compacted; branch-free, since about half pass.
std::size_t keepWithin(float bound, Scratch& scratch) {
    const std::size_t count = scratch.candidates.size();
    scratch.keptDistances.resize(count);
    scratch.keptIndices.resize(count);
    float* keptDistances = scratch.keptDistances.data();
    std::uint32_t* keptIndices = scratch.keptIndices.data();
    const float* distances = scratch.distances.data();
    const std::uint32_t* candidates = scratch.candidates.data();
    std::size_t kept = 0;
    for (std::size_t c = 0; c < count; ++c) {
        keptDistances[kept] = distances[c];
        keptIndices[kept] = candidates[c];
        kept += distances[c] <= bound ? 1 : 0;
    }
    return kept;
}

// Sorting a few dozen values is dominated by mispredicted branches; counting, for each value,
// how many are smaller is branch-free and vectorises, and gives each its place directly.
// Equal distances share a rank; those (rare) lists are sorted with the index as tie-break.
__attribute__((target_clones("avx2", "default"))) bool placeByRank(std::size_t kept, int k, Scratch& scratch) {
    const float* distances = scratch.keptDistances.data();
    const auto slots = static_cast<std::size_t>(k);
    std::fill(scratch.placed.begin(), scratch.placed.end(), 0);
    for (std::size_t i = 0; i < kept; ++i) {
        const float distance = distances[i];
        std::uint32_t rank = 0;
        for (std::size_t j = 0; j < kept; ++j) rank += distances[j] < distance ? 1u : 0u;
        if (rank >= slots) continue;
        if (scratch.placed[rank]) return false;
        scratch.placed[rank] = 1;
        scratch.row[rank] = scratch.keptIndices[i];
        scratch.rowDistances[rank] = distance;
    }
    return true;
}

void placeBySorting(std::size_t kept, int k, Scratch& scratch) {
    scratch.keys.resize(kept);
    for (std::size_t i = 0; i < kept; ++i) scratch.keys[i] = sortKey(scratch.keptDistances[i], scratch.keptIndices[i]);
    const auto found = std::min(kept, static_cast<std::size_t>(k));
    std::partial_sort(scratch.keys.begin(), scratch.keys.begin() + static_cast<std::ptrdiff_t>(found), scratch.keys.end());
    for (std::size_t j = 0; j < found; ++j) {
        scratch.row[j] = static_cast<std::uint32_t>(scratch.keys[j]);
        scratch.rowDistances[j] = keyDistance(scratch.keys[j]);
    }
}

// The k nearest of the kept candidates, sorted by distance then index, into scratch.row.
int takeNearest(std::size_t kept, int k, Scratch& scratch) {
    if (kept < static_cast<std::size_t>(k) || !placeByRank(kept, k, scratch)) placeBySorting(kept, k, scratch);
    return static_cast<int>(std::min(kept, static_cast<std::size_t>(k)));
}

// A full search for one point: candidates within a radius that grows until at least k are in;
// the k nearest of those are exact, since every point within the radius is a candidate. The
// radius starts at `hint` when the caller has an estimate, else at a quarter of the point's
// leaf diagonal: a leaf straddling a jump of the Z-order curve can be far larger than the
// neighbourhood, and a few small queries cost less than one huge candidate list.
int searchCold(const BoxHierarchy& tree, const PointList& points, std::size_t point, int k, float hint,
               Scratch& scratch) {
    const std::size_t wanted = std::min(points.size(), static_cast<std::size_t>(k));
    float radius = std::max(hint > 0.0f ? hint : 0.25f * tree.leafDiagonal(point), 1e-6f);
    for (;; radius *= 1.5f) {
        collectCandidates(tree, points, points[point], radius * kBoundMargin, scratch);
        measureCandidates(points[point], scratch);
        std::size_t kept = keepWithin(radius * radius, scratch);
        if (kept < wanted) continue;
        // The leaf's box may be far larger than the neighbourhood: cut the list down to the
        // k-th distance before ranking, which costs the square of the list's length.
        if (kept > 2 * wanted) {
            auto& distances = scratch.keptDistances;
            std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(wanted - 1),
                             distances.begin() + static_cast<std::ptrdiff_t>(kept));
            kept = keepWithin(distances[wanted - 1], scratch);
        }
        return takeNearest(kept, k, scratch);
    }
}

// The end of the group that starts at `first`: consecutive points within kGroupExtent
// neighbourhood radii of it, at most kGroupSize.
std::size_t groupAfter(const PointList& points, std::size_t first, std::size_t end, float radius) {
    std::size_t groupEnd = first + 1;
    const std::size_t limit = std::min(end, first + kGroupSize);
    while (groupEnd < limit && (points[groupEnd] - points[first]).norm() <= kGroupExtent * radius) ++groupEnd;
    return groupEnd;
}

// The ball whose points are candidates for the whole group: around the members' centre,
// reaching kCandidateReach neighbourhood radii past the farthest member.
struct CandidateBall {
    Eigen::Vector3f centre;
    float reach;
};

CandidateBall candidateBall(const PointList& points, std::size_t begin, std::size_t end, float radius) {
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (std::size_t p = begin; p < end; ++p) centre += points[p];
    centre /= static_cast<float>(end - begin);
    float spread = 0.0f;
    for (std::size_t p = begin; p < end; ++p) spread = std::max(spread, (points[p] - centre).norm());
    return {centre, spread + kCandidateReach * radius};
}

}  // namespace

void NearestNeighbourSearch::searchRange(std::size_t begin, std::size_t end,
                                         const std::function<void(const NeighbourRow&)>& visit) const {
    const BoxHierarchy& tree = boxes_;
    const PointList& points = points_;
    const int k = k_;
    Scratch scratch(k);
    const auto emit = [&](std::size_t point, int found) {
        visit(NeighbourRow{point, scratch.row.data(), scratch.rowDistances.data(), found});
    };

    int found = searchCold(tree, points, begin, k, 0.0f, scratch);
    emit(begin, found);
    std::size_t next = begin + 1;
    while (next < end) {
        // Too few points for the margins to mean anything: every point searched in full.
        if (found < k) {
            found = searchCold(tree, points, next, k, 0.0f, scratch);
            emit(next++, found);
            continue;
        }
        const float radius = std::sqrt(scratch.rowDistances[static_cast<std::size_t>(k - 1)]);
        std::size_t groupEnd = groupAfter(points, next, end, radius);
        const CandidateBall ball = candidateBall(points, next, groupEnd, radius);
        const Eigen::Vector3f& centre = ball.centre;
        const float reach = ball.reach;
        collectCandidates(tree, points, centre, reach * kBoundMargin + 1e-6f, scratch);

        for (std::size_t p = next; p < groupEnd; ++p) {
            // Every point within `margin` of p is a candidate.
            const float margin = reach - (points[p] - centre).norm();
            const float safe = margin * margin;
            const float previousReach = scratch.rowDistances[static_cast<std::size_t>(k - 1)];
            const float guess = std::min(safe, kFirstGuess * kFirstGuess * previousReach);
            measureCandidates(points[p], scratch);
            std::size_t kept = keepWithin(guess, scratch);
            if (kept < static_cast<std::size_t>(k) && guess < safe) kept = keepWithin(safe, scratch);
            if (kept >= static_cast<std::size_t>(k)) {
                found = takeNearest(kept, k, scratch);
            } else {
                // The neighbourhood reaches past the candidates; the remaining members are
                // regrouped around this point's fresh answer.
                found = searchCold(tree, points, p, k, 1.5f * std::sqrt(previousReach), scratch);
                emit(p, found);
                groupEnd = p + 1;
                break;
            }
            emit(p, found);
        }
        next = groupEnd;
    }
}

}  // namespace wltcl::core
