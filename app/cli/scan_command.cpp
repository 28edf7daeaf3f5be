// wltcl-cli scan: one sweep on the devices (or the simulated bay), then, with a site, locate the
// truck and publish the corners into the PLC, as the operator's "Locate truck" does.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <utility>
#include <cmath>

#include "cli_command.h"
#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/locator_result_json.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/world_frame/locate_sweep_plan.h"
#include "wltcl/hardware/publishing/plc_result_publisher.h"
#include "wltcl/hardware/simulation/mesh_truck_options.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/board_detail_sweep.h"
#include "wltcl/hardware/sweep/truck_locating.h"

namespace wltcl::cli {
namespace {

using Json = nlohmann::json;

// Ctrl+C or SIGTERM during a scan: the platform must not finish its move unattended. The
// handler only raises a flag; the sweep sees it as a cancel at its next poll, sends STOP and
// waits for it to be acknowledged, and the scan ends as "cancelled" (exit 1).
std::atomic<bool> stopRequested{false};

extern "C" void requestStop(int) { stopRequested.store(true); }

class StopOnSignals {
public:
    StopOnSignals() {
        stopRequested.store(false);
        struct sigaction action {};
        action.sa_handler = requestStop;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previousInterrupt_);
        sigaction(SIGTERM, &action, &previousTerminate_);
    }
    ~StopOnSignals() {
        sigaction(SIGINT, &previousInterrupt_, nullptr);
        sigaction(SIGTERM, &previousTerminate_, nullptr);
    }
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;

private:
    struct sigaction previousInterrupt_ {}, previousTerminate_ {};
};

class SignalProgress final : public core::Progress {
public:
    void report(double, std::string_view) override {}
    bool cancelRequested() const override { return stopRequested.load(); }
};

std::pair<std::string, core::SweepDensity> densityOption(const QCommandLineParser& parser) {
    const std::string name = parser.isSet(QStringLiteral("density")) ? parser.value(QStringLiteral("density")).toStdString() : "fine";
    const auto density = core::sweepDensityNamed(name);
    if (!density) throw core::InputError("--density expects fine or fast, not '" + name + "'");
    return {name, *density};
}

Json scanJson(const hardware::ScanOutcome& scan) {
    return {{"state", hardware::toString(scan.state)},
            {"reason", scan.reason},
            {"sweep_id", scan.sweepId},
            {"points", scan.cloud.size()},
            {"lines_kept", scan.linesKept},
            {"lines_off_speed", scan.linesOffSpeed},
            {"platform_unsteady", scan.platformUnsteady},
            {"last_line_to_cloud_ms", scan.lastLineToCloudMs},
            {"lidar",
             {{"packets", scan.lidar.packets},
              {"malformed", scan.lidar.malformed},
              {"lost_packets", scan.lidar.lostPackets},
              {"out_of_order", scan.lidar.outOfOrder}}}};
}

// What the simulation knows and a real site does not: the true corners, and how far off we were.
Json simulationJson(const core::LoadingBay& bay, const hardware::LocateTruckOutcome& outcome) {
    if (!bay.truthKnown) return Json{{"truth", "not known (a mesh truck without --truck-truth)"}};
    const core::TruckTruth& truth = bay.scene.truth;
    Json corners = Json::array();
    for (const auto& corner : truth.keyPoints) corners.push_back({corner.x(), corner.y(), corner.z()});
    Json document{{"truth_keypoints", corners}, {"length", truth.length}, {"width", truth.width}, {"height", truth.height}};
    if (outcome.located()) {
        const core::AddScore score =
            core::scoreKeyPoints(outcome.result->keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
        document["add_m"] = score.add;
        document["relative_error_percent"] = score.relativeError;
    }
    return document;
}

void addOptions(QCommandLineParser& parser) {
    parser.setApplicationDescription(QStringLiteral(
        "Sweep the platform and assemble the cloud; with a site, also locate the truck and write the "
        "corners into the PLC's result block. --simulated runs the simulated loading bay in-process."));
    parser.addOption({QStringLiteral("plc"), QStringLiteral("PLC address, IPv4[:port]."), QStringLiteral("address")});
    parser.addOption({QStringLiteral("simulated"), QStringLiteral("Scan the simulated loading bay instead of devices.")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Simulated bay: which truck (default 1)."), QStringLiteral("n")});
    parser.addOption({QStringLiteral("empty-bay"), QStringLiteral("Simulated bay: nothing parked, as for the site step.")});
    hardware::addMeshTruckOptions(parser);
    parser.addOption({QStringLiteral("lidar-address"),
                      QStringLiteral("Accept LiDAR packets only from this address (the sensor's; default: any sender, "
                                     "or 127.0.0.1 with --simulated)."),
                      QStringLiteral("address")});
    parser.addOption({QStringLiteral("lidar-port"), QStringLiteral("UDP port the LiDAR sends to (default 2368)."),
                      QStringLiteral("port")});
    parser.addOption({QStringLiteral("site"), QStringLiteral("Site file: locate and publish after the scan."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("calibration"), QStringLiteral("Calibration file (default: nominal mounting)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("params"), QStringLiteral("Locator parameters (JSON)."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("start"), QStringLiteral("Sweep start, degrees (default 0)."), QStringLiteral("deg")});
    parser.addOption({QStringLiteral("end"), QStringLiteral("Sweep end, degrees (default 180)."), QStringLiteral("deg")});
    parser.addOption({QStringLiteral("speed"),
                      QStringLiteral("Sweep speed, deg/s (default: with a site, the fastest the --density allows; "
                                     "without one, 7.5)."),
                      QStringLiteral("deg/s")});
    parser.addOption({QStringLiteral("density"),
                      QStringLiteral("With a site: fine (6 cm between scan lines at the parking area's far corner, "
                                     "the default) or fast (8 cm: quicker, about one truck in ten withheld instead)."),
                      QStringLiteral("name")});
    parser.addOption({QStringLiteral("no-publish"), QStringLiteral("Locate, but leave the PLC's result block alone.")});
    parser.addOption({QStringLiteral("cloud-out"), QStringLiteral("Save the platform-frame cloud (.pcd/.ply)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("raw-out"), QStringLiteral("Save the raw sweep (for re-assembly)."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("detail-boards"),
                      QStringLiteral("Board detail sweep for the site step: sweep slowly, with the LiDAR at 10 Hz "
                                     "(0.1 deg), only across the platform angles of these boxes (a boxes file "
                                     "{\"boxes\": [...]} or a site file); save the cloud with --cloud-out and give it "
                                     "to 'wltcl-cli site' as a second --cloud."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("lidar-http"),
                      QStringLiteral("The LiDAR's configuration API, host[:port] (default: the --lidar-address, or "
                                     "the simulated sensor's)."),
                      QStringLiteral("host")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the JSON here."), QStringLiteral("file")});
}

// The board detail sweep in place of a scan: the plan, what was swept, the cloud.
int runDetailSweep(const QCommandLineParser& parser, hardware::PlcClient& plc, hardware::LakibeamReceiver& receiver,
                   const hardware::ScanSettings& settings, const std::vector<Eigen::AlignedBox3d>& boxes,
                   const QString& lidarHttp, SignalProgress& progress) {
    hardware::LakibeamConfigClient::Settings http;
    http.base = QUrl(QStringLiteral("http://") + lidarHttp);
    if (!http.base.isValid() || http.base.host().isEmpty())
        throw core::InputError("--lidar-http expects host[:port], not '" + lidarHttp.toStdString() + "'");
    hardware::LakibeamConfigClient configuration(http);
    hardware::BoardDetailSettings detail;
    detail.scan = settings;
    const hardware::BoardDetailOutcome outcome = hardware::sweepBoardsInDetail(
        plc, receiver, &configuration, boxes, detail, progress, [](hardware::SweepState state, const std::string& why) {
            std::cerr << "wltcl-cli: detail sweep: " << hardware::toString(state) << (why.empty() ? "" : ": " + why) << '\n';
        });
    Json windows = Json::array();
    for (const auto& window : outcome.windows) windows.push_back({window.startDegrees, window.endDegrees});
    const Json document{{"detail_sweep",
                         {{"completed", outcome.completed},
                          {"reason", outcome.reason},
                          {"windows_deg", windows},
                          {"windows_swept", outcome.windowsSwept},
                          {"seconds", outcome.seconds},
                          {"points", outcome.cloud.size()}}}};
    if (parser.isSet(QStringLiteral("cloud-out")) && !outcome.cloud.empty())
        core::saveCloud(outcome.cloud, parser.value(QStringLiteral("cloud-out")).toStdString());
    writeOutput(parser.value(QStringLiteral("output")), document.dump(2));
    if (!outcome.completed) printError(outcome.reason);
    return outcome.completed ? kSuccess : kFailure;
}

hardware::ScanSettings scanSettings(const QCommandLineParser& parser) {
    hardware::ScanSettings settings;
    const double start = numberOption(parser, QStringLiteral("start"), 0.0, -5.0, 365.0);
    const double end = numberOption(parser, QStringLiteral("end"), 180.0, -5.0, 365.0);
    const double speed = numberOption(parser, QStringLiteral("speed"), 7.5, 0.5, 90.0);
    if (end <= start) throw core::InputError("--end must be above --start");
    settings.plan.startMdeg = static_cast<std::int32_t>(std::lround(start * 1000));
    settings.plan.endMdeg = static_cast<std::int32_t>(std::lround(end * 1000));
    settings.plan.speedMdps = static_cast<std::int32_t>(std::lround(speed * 1000));
    settings.plan.accelerationMdps2 = std::max(30'000, settings.plan.speedMdps * 4);
    if (parser.isSet(QStringLiteral("calibration")))
        settings.mounting = core::loadCalibration(parser.value(QStringLiteral("calibration")).toStdString()).mounting;
    return settings;
}

quint16 portOption(const QCommandLineParser& parser, const QString& name, quint16 fallback) {
    if (!parser.isSet(name)) return fallback;
    bool ok = false;
    const uint value = parser.value(name).toUInt(&ok);
    if (!ok || value > 65535) throw core::InputError("--" + name.toStdString() + " expects a port 0..65535");
    return static_cast<quint16>(value);
}

}  // namespace

int runScan(const QStringList& arguments) {
    QCommandLineParser parser;
    addOptions(parser);
    if (!parseArguments(parser, arguments, {})) return kBadInput;
    const bool simulated = parser.isSet(QStringLiteral("simulated"));
    if (simulated == parser.isSet(QStringLiteral("plc"))) {
        printError("give either --plc ADDRESS[:PORT] or --simulated");
        return kBadInput;
    }
    try {
        hardware::ScanSettings settings = scanSettings(parser);
        std::vector<Eigen::AlignedBox3d> detailBoxes;  // read first: bad input fails before any device moves
        if (parser.isSet(QStringLiteral("detail-boards"))) {
            for (const auto& region : core::readBoardBoxes(parser.value(QStringLiteral("detail-boards")).toStdString()))
                detailBoxes.emplace_back(region.low, region.high);
            core::boardDetailWindows(detailBoxes, settings.mounting);  // refuses a box around the scanner
        }
        std::optional<core::Site> site;
        if (parser.isSet(QStringLiteral("site"))) site = core::loadSite(parser.value(QStringLiteral("site")).toStdString());
        core::LocatorParameters parameters;
        if (parser.isSet(QStringLiteral("params")))
            parameters = core::loadLocatorParameters(parser.value(QStringLiteral("params")).toStdString());

        hardware::LakibeamReceiver receiver;
        if (parser.isSet(QStringLiteral("lidar-address"))) {
            const QHostAddress sensor(parser.value(QStringLiteral("lidar-address")));
            if (sensor.isNull()) {
                printError("--lidar-address: '" + parser.value(QStringLiteral("lidar-address")).toStdString() +
                           "' is not an IP address");
                return kBadInput;
            }
            receiver.setSensorAddress(sensor);
        } else if (simulated) {
            receiver.setSensorAddress(QHostAddress::LocalHost);
        }
        const quint16 lidarPort = portOption(parser, QStringLiteral("lidar-port"), simulated ? 0 : 2368);
        if (!receiver.start(simulated ? QHostAddress::LocalHost : QHostAddress::Any, lidarPort)) {
            printError("LiDAR receiver: " + receiver.errorString().toStdString());
            return kFailure;
        }
        std::unique_ptr<hardware::SimulatedDevices> devices;
        std::optional<hardware::PlcClient::Settings> plcAddress;
        if (simulated) {
            hardware::SimulatedDevices::Settings simulation;
            simulation.seed = parser.value(QStringLiteral("seed")).toULongLong();
            if (simulation.seed == 0) simulation.seed = 1;
            if (parser.isSet(QStringLiteral("empty-bay"))) simulation.truck.reset();
            if (parser.isSet(QStringLiteral("truck-mesh")) && parser.isSet(QStringLiteral("empty-bay")))
                throw core::InputError("--truck-mesh parks a truck; --empty-bay asks for none: give one of them");
            simulation.meshTruck = hardware::meshTruckFrom(parser);
            simulation.lidarPort = receiver.boundPort();
            devices = std::make_unique<hardware::SimulatedDevices>();
            if (!devices->start(simulation)) {
                printError(devices->error());
                return kFailure;
            }
            plcAddress = hardware::PlcClient::Settings{};
            plcAddress->port = devices->plcPort();
            if (!site) site = core::commissionSite(devices->bay(), simulation.seed);
        } else {
            plcAddress = hardware::parsePlcAddress(parser.value(QStringLiteral("plc")).toStdString());
            if (!plcAddress) throw core::InputError("--plc expects <IPv4 address>[:port], e.g. 192.168.0.10:502");
        }

        // With a site, Locate truck sweeps only the angles that see the parking area, at the fastest
        // speed that keeps the line spacing the locator needs at the area's far corner (issue 14).
        const bool fromSite = site && !parser.isSet(QStringLiteral("start")) && !parser.isSet(QStringLiteral("end")) &&
                              !parser.isSet(QStringLiteral("detail-boards"));
        Json plan = {{"from_site", fromSite}};
        if (fromSite) {
            const auto [densityName, density] = densityOption(parser);
            const core::LocateSweepPlan located =
                parser.isSet(QStringLiteral("speed"))
                    ? core::planLocateSweepAt(*site, settings.mounting, settings.plan.speedMdps / 1000.0, density)
                    : core::planLocateSweep(*site, settings.mounting, density);
            settings.plan = hardware::followingLocatePlan(settings.plan, located);
            plan.update({{"density", parser.isSet(QStringLiteral("speed")) ? "speed given" : densityName},
                         {"line_spacing_m", located.lineSpacingMetres},
                         {"farthest_m", located.farthestMetres},
                         {"expected_s", located.seconds},
                         {"summary", located.summary()}});
            std::cerr << "wltcl-cli: plan: " << located.summary() << '\n';
        }
        plan.update({{"start_deg", settings.plan.startMdeg / 1000.0},
                     {"end_deg", settings.plan.endMdeg / 1000.0},
                     {"speed_deg_per_s", settings.plan.speedMdps / 1000.0}});
        hardware::PlcClient plc(*plcAddress);
        if (!plc.connect()) {
            printError(plc.lastError().message);
            return kFailure;
        }
        hardware::SweepOrchestrator orchestrator(receiver, settings, [](hardware::SweepState state, const std::string& detail) {
            std::cerr << "wltcl-cli: " << hardware::toString(state) << (detail.empty() ? "" : ": " + detail) << '\n';
        });
        const StopOnSignals stopOnSignals;
        SignalProgress progress;
        if (parser.isSet(QStringLiteral("detail-boards"))) {
            const QString lidarHttp =
                parser.isSet(QStringLiteral("lidar-http")) ? parser.value(QStringLiteral("lidar-http"))
                : devices ? QStringLiteral("127.0.0.1:%1").arg(devices->lidarHttpPort())
                : parser.isSet(QStringLiteral("lidar-address")) ? parser.value(QStringLiteral("lidar-address"))
                                                                : QStringLiteral("192.168.198.2");
            return runDetailSweep(parser, plc, receiver, settings, detailBoxes, lidarHttp, progress);
        }
        Json document;
        int exitCode = kSuccess;
        hardware::ScanOutcome scan;
        if (site) {
            hardware::PlcResultPublisher publisher(plc);
            const bool publish = !parser.isSet(QStringLiteral("no-publish")) && publisher.begin();
            const core::CompartmentLocator locator(parameters);
            const auto pressed = std::chrono::steady_clock::now();
            const hardware::LocateTruckOutcome outcome =
                hardware::locateTruck(plc, orchestrator, *site, locator, publish ? &publisher : nullptr, progress);
            // Press to corners at the PLC: what the operator and the robot wait for; and from the
            // last line to the corners there, what locating while the platform turns could save.
            const auto cornersAtPlc = std::chrono::steady_clock::now();
            document["press_to_corners_s"] = std::chrono::duration<double>(cornersAtPlc - pressed).count();
            if (outcome.scan.state == hardware::SweepState::Done)
                document["last_line_to_corners_ms"] =
                    std::chrono::duration<double, std::milli>(cornersAtPlc - outcome.scan.sweepDone).count();
            scan = outcome.scan;
            document["summary"] = outcome.summary;
            document["published"] = publish && !outcome.publishFailed ? hardware::resultStatusName(static_cast<std::uint16_t>(outcome.published)) : "not_published";
            if (outcome.result) document["result"] = Json::parse(core::locatorResultToJson(*outcome.result, false));
            if (devices && devices->bay().hasTruck) document["simulation"] = simulationJson(devices->bay(), outcome);
            exitCode = scan.state != hardware::SweepState::Done ? kFailure : outcome.located() ? kSuccess : kNotFound;
        } else {
            // A plain scan makes any corners in block R stale (hardware-interface.md 3.4).
            if (!parser.isSet(QStringLiteral("no-publish"))) hardware::PlcResultPublisher(plc).begin();
            scan = orchestrator.run(plc, progress);
            exitCode = scan.state == hardware::SweepState::Done ? kSuccess : kFailure;
        }
        document["scan"] = scanJson(scan);
        document["scan"]["plan"] = plan;
        if (parser.isSet(QStringLiteral("cloud-out")) && !scan.cloud.empty())
            core::saveCloud(scan.cloud, parser.value(QStringLiteral("cloud-out")).toStdString());
        if (parser.isSet(QStringLiteral("raw-out")) && !scan.raw.samples.empty())
            core::saveRawSweep(scan.raw, parser.value(QStringLiteral("raw-out")).toStdString());
        writeOutput(parser.value(QStringLiteral("output")), document.dump(2));
        if (scan.state != hardware::SweepState::Done) printError(scan.reason);
        return exitCode;
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
}

}  // namespace wltcl::cli
