#pragma once

#include <optional>
#include <string>

#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/hardware/publishing/result_publisher.h"
#include "wltcl/hardware/sweep/sweep_orchestrator.h"

namespace wltcl::hardware {

struct LocateTruckOutcome {
    ScanOutcome scan;
    core::Cloud vehicle;                         // world frame, cut to the parking area
    std::optional<core::LocatorResult> result;   // when the scan completed and a vehicle was there
    ResultStatus published = ResultStatus::None; // what the robot reads now
    bool publishFailed = false;                  // the block could not be written (link lost)
    std::string summary;                         // one line for the operator and the log

    bool located() const { return result && result->located(); }
};

// "Locate truck" (hardware-interface.md 3.5, all seven steps): invalidates the published
// result when the sweep starts, scans, cuts the vehicle out with the site, locates the
// compartment and publishes the corners. With no vehicle-sized object in the parking area
// (core::checkVehiclePresence) it publishes "no vehicle" instead of trying; any abort or
// failure publishes "no result" or the failure, so the robot never takes corners of an
// earlier truck. `publisher` may be null (scan and locate
// only). Runs on the thread that owns the PLC client.
LocateTruckOutcome locateTruck(PlcClient& plc, SweepOrchestrator& orchestrator, const core::Site& site,
                               const core::CompartmentLocator& locator, ResultPublisher* publisher, core::Progress& progress);

}  // namespace wltcl::hardware
