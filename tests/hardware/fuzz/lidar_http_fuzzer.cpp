// libFuzzer target for what the LiDAR's HTTP server answers to GET /api/v1/sensor/overview: a
// sensor with other firmware, a proxy's error page or a truncated reply must give an overview
// or a reason, never a crash, and a reason only when there is no overview. Qt is not
// instrumented, so coverage cannot lead the fuzzer into the JSON: half the inputs are edits to
// a valid answer (byte pairs: position, new value; the first byte cuts it short), the rest go in
// as they are.
#include <cstddef>
#include <cstdint>

#include "wltcl/hardware/lidar/lakibeam_config.h"

namespace {

const char kValidAnswer[] =
    R"({"scanfreq":30,"motor_rpm":1800,"laser_enable":true,"resolution":0.25,)"
    R"("scan_range":{"start":45,"stop":315},"host":{"ip":"192.168.198.1","port":2368}})";

QByteArray answerFrom(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || (data[0] & 1) != 0)
        return QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QByteArray answer(kValidAnswer);
    for (std::size_t i = 1; i + 1 < size; i += 2) answer[data[i] % answer.size()] = static_cast<char>(data[i + 1]);
    answer.truncate(answer.size() - (data[0] >> 1) % 8);
    return answer;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    QString error;
    const auto overview = wltcl::hardware::parseLakibeamOverview(answerFrom(data, size), error);
    if (!overview && error.isEmpty()) __builtin_trap();
    if (overview) (void)overview->laserStopped();
    return 0;
}
