#include "wltcl/hardware/publishing/result_block.h"

#include <chrono>
#include <cmath>

#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

constexpr WordOrder kOrder = WordOrder::HighWordFirst;  // S7 REAL and DINT: ABCD

// Register offsets in the block (addresses 100 + offset), hardware-interface.md 3.2.
constexpr int kTimeOffset = 2;
constexpr int kScanIdOffset = 5;
constexpr int kCornersOffset = 6;

void putHeader(ResultBlock& block, ResultStatus status, std::uint16_t sequence, std::uint32_t unixSeconds,
               std::uint16_t scanId) {
    block[0] = sequence;
    block[1] = static_cast<std::uint16_t>(status);
    const auto time = packUint32(unixSeconds, kOrder);
    block[kTimeOffset] = time.first;
    block[kTimeOffset + 1] = time.second;
    block[4] = 1;  // FRAME_UNITS: world frame A, millimetres
    block[kScanIdOffset] = scanId;
}

void putFloat(ResultBlock& block, int offset, double value) {
    const auto words = packFloat(static_cast<float>(value), kOrder);
    block[static_cast<std::size_t>(offset)] = words.first;
    block[static_cast<std::size_t>(offset + 1)] = words.second;
}

// The last gate before the robot: a corner that is not a finite number of millimetres a float32
// holds (a NaN passes every < and > check upstream) is never written under status Ok.
bool fitsTheBlock(const core::LocatorResult& result) {
    constexpr double kLargestMillimetres = 1.0e7;  // 10 km: far beyond any bay, well inside float32
    const auto fits = [](double metres) { return std::isfinite(metres) && std::abs(metres * 1000.0) < kLargestMillimetres; };
    for (const auto& corner : result.keyPoints)
        for (int axis = 0; axis < 3; ++axis)
            if (!fits(corner[axis])) return false;
    const auto& box = result.loadableRegion;
    for (const double value : {box.centre.x(), box.centre.y(), box.centre.z(), box.length, box.width, box.height, box.yawDegrees})
        if (!fits(value)) return false;
    return true;
}

}  // namespace

ResultBlock encodeNoResult(ResultStatus status, std::uint16_t sequence, std::uint32_t unixSeconds, std::uint16_t scanId) {
    ResultBlock block{};
    putHeader(block, status, sequence, unixSeconds, scanId);
    return block;
}

ResultBlock encodeResultBlock(const core::LocatorResult& result, std::uint16_t sequence, std::uint32_t unixSeconds,
                              std::uint16_t scanId) {
    if (result.uncertain()) return encodeNoResult(ResultStatus::Uncertain, sequence, unixSeconds, scanId);
    if (!result.located() || !fitsTheBlock(result))
        return encodeNoResult(ResultStatus::KeyPointsFailed, sequence, unixSeconds, scanId);
    ResultBlock block{};
    putHeader(block, ResultStatus::Ok, sequence, unixSeconds, scanId);
    int offset = kCornersOffset;  // address 106: K1..K8 as x, y, z
    for (const auto& corner : result.keyPoints)
        for (int axis = 0; axis < 3; ++axis, offset += 2) putFloat(block, offset, corner[axis] * 1000.0);
    const auto& box = result.loadableRegion;  // address 154
    for (const double value : {box.centre.x() * 1000.0, box.centre.y() * 1000.0, box.centre.z() * 1000.0,
                               box.length * 1000.0, box.width * 1000.0, box.height * 1000.0, box.yawDegrees}) {
        putFloat(block, offset, value);
        offset += 2;
    }
    return block;
}

ResultBlockContents decodeResultBlock(const ResultBlock& block) {
    const auto pair = [&](int at) { return RegisterPair{block[static_cast<std::size_t>(at)], block[static_cast<std::size_t>(at + 1)]}; };
    ResultBlockContents contents;
    contents.sequence = block[0];
    contents.status = block[1];
    contents.unixSeconds = unpackUint32(pair(kTimeOffset), kOrder);
    contents.scanId = block[kScanIdOffset];
    int offset = kCornersOffset;
    for (auto& corner : contents.cornersMm)
        for (auto& value : corner) {
            value = unpackFloat(pair(offset), kOrder);
            offset += 2;
        }
    return contents;
}

const char* resultStatusName(std::uint16_t status) {
    switch (static_cast<ResultStatus>(status)) {
        case ResultStatus::None: return "no_result";
        case ResultStatus::Ok: return "ok";
        case ResultStatus::NoVehicle: return "no_vehicle";
        case ResultStatus::ParkingAreaNotFound: return "parking_area_not_found";
        case ResultStatus::KeyPointsFailed: return "key_points_failed";
        case ResultStatus::Degraded: return "degraded";
        case ResultStatus::Uncertain: return "uncertain";
    }
    return "unknown";
}

std::uint16_t nextResultSequence(std::uint16_t sequence) {
    return sequence == 0xFFFF ? std::uint16_t{1} : static_cast<std::uint16_t>(sequence + 1);
}

std::uint32_t resultTimeNow() {
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace wltcl::hardware
