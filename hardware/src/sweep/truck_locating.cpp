#include "wltcl/hardware/sweep/truck_locating.h"

#include <cstdio>

#include "wltcl/core/keypoints/result_confidence.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/core/world_frame/vehicle_presence.h"

namespace wltcl::hardware {
namespace {

constexpr double kScanShare = 0.8;  // of the progress bar; locating takes the rest
// Lines missing across the vehicle beyond which the result is not sent. One line of a standard
// sweep is 0.3 deg, a hand's width on a truck 10 m away; two missing side by side hide enough of
// an end that the gap's edge can pass for the end itself.
constexpr double kLargestTolerableHole = 1.5;
constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

void publishNoResult(ResultPublisher* publisher, ResultStatus status, std::uint16_t scanId, LocateTruckOutcome& outcome) {
    outcome.published = status;
    if (publisher && !publisher->publishNoResult(status, scanId)) outcome.publishFailed = true;
}

// Why the sweep cannot be trusted across the vehicle, or nothing: a hole of lost LiDAR packets
// or of lines dropped off cruise speed, where the vehicle's end may lie unseen.
std::string holeAcrossVehicle(const ScanOutcome& scan, const std::vector<int>& vehiclePoints) {
    const std::optional<core::CoverageHole> hole = core::largestHoleAcross(scan.lines, vehiclePoints);
    if (!hole || hole->missingLines < kLargestTolerableHole) return {};
    char what[160];
    std::snprintf(what, sizeof what, "the sweep misses %.1f lines across the vehicle (platform at %.1f-%.1f deg)",
                  hole->missingLines, hole->fromPhi * kDegreesPerRadian, hole->toPhi * kDegreesPerRadian);
    std::string cause = scan.lidar.lostPackets > 0 ? std::to_string(scan.lidar.lostPackets) + " LiDAR packets were lost"
                        : scan.platformUnsteady    ? "lines were dropped where the platform left its cruise speed"
                                                   : "lines were dropped";
    return std::string(what) + ": " + cause + "; scan again";
}

}  // namespace

LocateTruckOutcome locateTruck(PlcClient& plc, SweepOrchestrator& orchestrator, const core::Site& site,
                               const core::CompartmentLocator& locator, ResultPublisher* publisher, core::Progress& progress) {
    LocateTruckOutcome outcome;
    core::ProgressShare scanProgress(progress, 0.0, kScanShare);
    outcome.scan = orchestrator.run(plc, scanProgress, [&] { publishNoResult(publisher, ResultStatus::None, 0, outcome); });
    const auto scanId = static_cast<std::uint16_t>(outcome.scan.sweepId & 0xFFFF);
    if (outcome.scan.state != SweepState::Done) {
        publishNoResult(publisher, ResultStatus::None, scanId, outcome);
        outcome.summary = std::string(outcome.scan.state == SweepState::Cancelled ? "Scan cancelled: " : "Scan failed: ") +
                          outcome.scan.reason;
        return outcome;
    }
    std::vector<int> vehiclePoints;
    outcome.vehicle = core::cropToParkingArea(outcome.scan.cloud, site.worldFromPlatform, site.parkingArea, vehiclePoints);
    const core::VehiclePresence presence = core::checkVehiclePresence(outcome.vehicle);
    if (!presence.present) {
        publishNoResult(publisher, ResultStatus::NoVehicle, scanId, outcome);
        outcome.summary = "No vehicle: " + presence.reason;
        return outcome;
    }
    core::ProgressShare locateProgress(progress, kScanShare, 1.0 - kScanShare);
    try {
        // The PLC client beats on its own timer while this runs (a long locate once latched
        // PC_COMM_LOST).
        outcome.result = locator.locate(outcome.vehicle, site.worldFromPlatform.translation(), locateProgress);
    } catch (const core::Cancelled&) {
        publishNoResult(publisher, ResultStatus::None, scanId, outcome);
        outcome.summary = "Locating cancelled";
        return outcome;
    } catch (const std::exception& error) {
        // Too few usable points (InputError) or anything else the locator throws: the robot is
        // told "no result" and the operator why, instead of the program ending.
        outcome.result.reset();
        publishNoResult(publisher, ResultStatus::KeyPointsFailed, scanId, outcome);
        outcome.summary = std::string("No compartment found: ") + error.what();
        return outcome;
    }
    if (const std::string hole = holeAcrossVehicle(outcome.scan, vehiclePoints); !hole.empty())
        core::withholdForDoubt(*outcome.result, hole, locator.parameters().confidence);
    if (outcome.result->uncertain()) {
        publishNoResult(publisher, ResultStatus::Uncertain, scanId, outcome);
        outcome.summary = "Uncertain, not sent to the robot: " + outcome.result->reason;
        return outcome;
    }
    if (!outcome.result->located()) {
        publishNoResult(publisher, ResultStatus::KeyPointsFailed, scanId, outcome);
        outcome.summary = "No compartment found: " + outcome.result->reason;
        return outcome;
    }
    outcome.published = ResultStatus::Ok;
    if (publisher && !publisher->publish(*outcome.result, scanId)) outcome.publishFailed = true;
    outcome.summary = "Located in " + std::to_string(static_cast<int>(outcome.result->timingMs["total"])) + " ms";
    return outcome;
}

}  // namespace wltcl::hardware
