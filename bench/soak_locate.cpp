// Soak: many "Locate truck" cycles on the simulated bay (real Modbus TCP and UDP on loopback,
// real time), with emergency stops and dropped PLC links injected mid-sweep at random. After
// every cycle the block the robot reads must hold either this truck's corners (within 5 % by
// label) or no result at all; heap in use and resident memory are reported along the way and must stay
// flat. Exit code 1 when a wrong result was published or memory grew.
//
//   wltcl_bench_soak [--cycles 100] [--seed 1] [--speed 30] [--fault-share 0.4] [--keep-wrong DIR]
#include <QCommandLineParser>
#include <QCoreApplication>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>
#include <thread>

#include "heap_counter.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/hardware/publishing/plc_result_publisher.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/truck_locating.h"

namespace {

using namespace wltcl;
using namespace std::chrono_literals;

std::size_t residentKilobytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) / 1024;
}

enum class Fault { None, EmergencyStop, LinkDrop };

const char* nameOf(Fault fault) {
    return fault == Fault::None ? "none" : fault == Fault::EmergencyStop ? "emergency stop" : "link drop";
}

struct Tally {
    int located = 0, noResult = 0, wrong = 0;
};

// The vehicle cloud of a cycle published wrong, and the truth beside it in the dataset's truth
// format, so `wltcl-cli locate` and the evaluation scripts can study it.
void keepWrongCycle(const std::filesystem::path& folder, int cycle, const core::Cloud& vehicle, const core::TruckTruth& truth) {
    const std::string name = "cycle_" + std::to_string(cycle);
    core::saveCloud(vehicle, folder / (name + ".pcd"));
    std::ofstream out(folder / (name + ".json"));
    out << "{\"id\": \"" << name << "\", \"length\": " << truth.length << ", \"width\": " << truth.width
        << ", \"height\": " << truth.height << ", \"forward\": [" << truth.forward.x() << ", " << truth.forward.y() << ", "
        << truth.forward.z() << "], \"keypoints\": [";
    for (std::size_t i = 0; i < truth.keyPoints.size(); ++i)
        out << (i ? ", " : "") << "[" << truth.keyPoints[i].x() << ", " << truth.keyPoints[i].y() << ", " << truth.keyPoints[i].z() << "]";
    out << "]}\n";
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    parser.addOptions({{"cycles", "Locate cycles.", "n", "100"},
                       {"seed", "Bay and fault seed.", "s", "1"},
                       {"speed", "Sweep speed, deg/s.", "v", "30"},
                       {"fault-share", "Share of cycles with a fault injected.", "p", "0.4"},
                       {"keep-wrong", "Save the vehicle cloud of every cycle published wrong here (cycle_N.pcd), to study.",
                        "dir"}});
    parser.process(app);
    const int cycles = parser.value("cycles").toInt();
    const auto seed = parser.value("seed").toULongLong();
    const double faultShare = parser.value("fault-share").toDouble();
    try {
        hardware::LakibeamReceiver receiver;
        if (!receiver.start(QHostAddress::LocalHost, 0)) throw std::runtime_error(receiver.errorString().toStdString());
        hardware::SimulatedDevices devices;
        hardware::SimulatedDevices::Settings settings;
        settings.seed = seed;
        settings.lidarPort = receiver.boundPort();
        if (!devices.start(settings)) throw std::runtime_error(devices.error());
        const core::Site site = core::commissionSite(devices.bay(), seed);
        hardware::PlcClient::Settings client;
        client.port = devices.plcPort();
        hardware::PlcClient plc(client);
        if (!plc.connect()) throw std::runtime_error(plc.lastError().message);
        hardware::PlcResultPublisher publisher(plc);
        if (!publisher.begin()) throw std::runtime_error("the result block cannot be written");
        hardware::ScanSettings scan;
        scan.plan.speedMdps = static_cast<std::int32_t>(parser.value("speed").toDouble() * 1000.0);
        scan.plan.accelerationMdps2 = 60'000;
        scan.lidarSilenceLimit = 3000ms;
        const core::CompartmentLocator locator;
        const auto& truth = devices.bay().scene.truth;

        std::mt19937_64 random(seed);
        Tally tally;
        std::size_t heapFirst = 0, residentFirst = 0;
        std::printf("| cycle | fault | published | heap in use (kB) | resident (kB) |\n|---|---|---|---|---|\n");
        for (int cycle = 1; cycle <= cycles; ++cycle) {
            const bool inject = std::uniform_real_distribution<double>(0, 1)(random) < faultShare;
            const Fault fault = !inject ? Fault::None : (random() % 2 == 0 ? Fault::EmergencyStop : Fault::LinkDrop);
            const double atAngle = std::uniform_real_distribution<double>(20, 150)(random);
            // One cycle in its own scope: its cloud and result are freed before memory is read.
            const auto [ok, right] = [&] {
                std::atomic<bool> done{false};
                std::thread injector([&] {
                    if (fault == Fault::None) return;
                    while (!done && devices.plc().angleDegrees() > 5.0) std::this_thread::sleep_for(10ms);
                    while (!done && devices.plc().angleDegrees() < atAngle) std::this_thread::sleep_for(10ms);
                    if (done) return;
                    if (fault == Fault::EmergencyStop) devices.plc().setEmergencyStop(true);
                    else devices.plc().dropConnection();
                });
                core::NullProgress progress;
                hardware::SweepOrchestrator orchestrator(receiver, scan);
                const hardware::LocateTruckOutcome outcome =
                    hardware::locateTruck(plc, orchestrator, site, locator, &publisher, progress);
                done = true;
                injector.join();
                // What the robot reads now, straight from the PLC's registers.
                const hardware::ResultBlock block = devices.plc().resultBlock();
                const auto status = static_cast<hardware::ResultStatus>(block[1]);
                const bool ok = status == hardware::ResultStatus::Ok;
                double error = 100.0;  // by label, percent; status OK without a located result is wrong
                if (outcome.located())
                    error = core::scoreKeyPoints(outcome.result->keyPoints, truth.keyPoints, truth.forward,
                                                 truth.length, truth.width, truth.height)
                                .labelledError;
                const bool right = ok && error < 5.0;
                if (ok && !right) {
                    std::printf("| %d | | ok, %.1f %% off by label: %s | | |\n", cycle, error, outcome.summary.c_str());
                    if (parser.isSet("keep-wrong"))
                        keepWrongCycle(std::filesystem::path(parser.value("keep-wrong").toStdString()), cycle, outcome.vehicle, truth);
                }
                return std::pair<bool, bool>{ok, right};
            }();
            if (ok && !right) ++tally.wrong;
            else if (ok) ++tally.located;
            else ++tally.noResult;
            if (fault == Fault::EmergencyStop) {  // the operator releases it and resets the fault
                devices.plc().setEmergencyStop(false);
                plc.send(hardware::plc::Command::ResetFault);
            }
            if (!plc.connected()) plc.connect();
            const std::size_t heap = bench::heapInUse() / 1024, resident = residentKilobytes();
            if (cycle == 1) heapFirst = heap, residentFirst = resident;
            if (cycle == 1 || cycle % 10 == 0 || fault != Fault::None || (ok && !right))
                std::printf("| %d | %s | %s%s | %zu | %zu |\n", cycle, nameOf(fault), ok ? "ok" : "no result",
                            ok && !right ? " (WRONG)" : "", heap, resident);
            std::fflush(stdout);
        }
        const std::size_t heapLast = bench::heapInUse() / 1024, residentLast = residentKilobytes();
        std::printf("\n%d cycles: %d located right, %d no result, %d wrong; heap in use %zu -> %zu kB, resident %zu -> %zu kB\n",
                    cycles, tally.located, tally.noResult, tally.wrong, heapFirst, heapLast, residentFirst, residentLast);
        std::fflush(stdout);  // before a leak checker's report at exit
        // Flat: within 10 % (and 4 MB) of the first cycle's.
        const bool grew = heapLast > heapFirst + std::max<std::size_t>(heapFirst / 10, 4096);
        return tally.wrong == 0 && !grew ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "wltcl_bench_soak: %s\n", error.what());
        return 2;
    }
}
