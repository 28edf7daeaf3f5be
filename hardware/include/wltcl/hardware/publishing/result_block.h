#pragma once

#include <array>
#include <cstdint>

#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::hardware {

// Block R of the PC<->PLC register map (hardware-interface.md 3.2): addresses 100-167, written
// in one request so a reader never sees half a result.
constexpr int kResultBlockAddress = 100;
constexpr int kResultBlockRegisters = 68;

enum class ResultStatus : std::uint16_t {
    None = 0,          // invalid: a sweep is running, or nothing was located yet
    Ok = 1,
    NoVehicle = 2,
    ParkingAreaNotFound = 3,
    KeyPointsFailed = 4,
    Degraded = 5,
    // A box was found but the evidence is too thin to load by (confidence below the threshold):
    // the corners are zero, like every status but Ok; the GUI shows the candidate and the reason.
    Uncertain = 6,
};

using ResultBlock = std::array<std::uint16_t, kResultBlockRegisters>;

// The block for a result (status Ok, or KeyPointsFailed when nothing was located or a value is
// not a finite number of millimetres), in mm and
// float32 high word first. sequence is RESULT_SEQ, unixSeconds RESULT_TIME, scanId SCAN_ID.
ResultBlock encodeResultBlock(const core::LocatorResult& result, std::uint16_t sequence, std::uint32_t unixSeconds,
                              std::uint16_t scanId);

// "No result" with corners zeroed: at start-up, after a reconnect, at each sweep start and on
// any abort, so old corners are never left under status 1 (hardware-interface.md 3.4).
ResultBlock encodeNoResult(ResultStatus status, std::uint16_t sequence, std::uint32_t unixSeconds, std::uint16_t scanId);

// Block R read back as a robot reads it: the header, and the corners K1..K8 in mm (frame A).
struct ResultBlockContents {
    std::uint16_t sequence = 0, status = 0, scanId = 0;
    std::uint32_t unixSeconds = 0;
    std::array<std::array<float, 3>, 8> cornersMm{};
};
ResultBlockContents decodeResultBlock(const ResultBlock& block);

// RESULT_STATUS as the CLI's JSON names it ("ok", "no_result", ...); "unknown" for a code the
// register map does not define (another PC program wrote the block).
const char* resultStatusName(std::uint16_t status);

// RESULT_SEQ after `sequence`: 65535 wraps to 1, as 0 would read as "never written".
std::uint16_t nextResultSequence(std::uint16_t sequence);

// RESULT_TIME: the PC's Unix seconds now.
std::uint32_t resultTimeNow();

}  // namespace wltcl::hardware
