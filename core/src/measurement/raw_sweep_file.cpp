#include "wltcl/core/measurement/raw_sweep_file.h"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <string>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"

namespace wltcl::core {
namespace {

constexpr char kMagic[8] = {'W', 'L', 'T', 'C', 'L', 'R', 'A', 'W'};
constexpr std::uint32_t kVersion = 2;  // 2 added the PLC time of each angle reading
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 4;
constexpr std::size_t kSampleBytes = 24;
constexpr std::size_t kAngleBytesV1 = 16;
constexpr std::size_t kAngleBytes = 24;
// A 360 deg calibration sweep at the finest settings is about 4 M samples.
constexpr std::uint64_t kMaximumSamples = 100'000'000;

// Explicit little-endian fields, whatever the host.
class Writer {
public:
    void bytes(const void* data, std::size_t size) {
        const std::size_t at = buffer_.size();
        buffer_.resize(at + size);
        std::memcpy(buffer_.data() + at, data, size);
    }
    void u8(std::uint8_t v) { buffer_.push_back(v); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) buffer_.push_back(static_cast<unsigned char>(v >> (8 * i)));
    }
    void u64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) buffer_.push_back(static_cast<unsigned char>(v >> (8 * i)));
    }
    void f32(float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, 4);
        u32(bits);
    }
    void f64(double v) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, 8);
        u64(bits);
    }
    void crcSince(std::size_t start) {
        u32(static_cast<std::uint32_t>(crc32(0L, buffer_.data() + start, static_cast<uInt>(buffer_.size() - start))));
    }
    std::size_t size() const { return buffer_.size(); }
    const std::vector<unsigned char>& data() const { return buffer_; }

private:
    std::vector<unsigned char> buffer_;
};

class Reader {
public:
    Reader(const std::vector<unsigned char>& data, std::string file) : data_(data), file_(std::move(file)) {}
    std::uint8_t u8() { return data_[position_++]; }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= std::uint32_t{data_[position_++]} << (8 * i);
        return v;
    }
    std::uint64_t u64() {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t{data_[position_++]} << (8 * i);
        return v;
    }
    float f32() {
        const std::uint32_t bits = u32();
        float v;
        std::memcpy(&v, &bits, 4);
        return v;
    }
    double f64() {
        const std::uint64_t bits = u64();
        double v;
        std::memcpy(&v, &bits, 8);
        return v;
    }
    void checkCrc(std::size_t start, const char* section) {
        const auto expected = static_cast<std::uint32_t>(crc32(0L, data_.data() + start, static_cast<uInt>(position_ - start)));
        const bool matches = u32() == expected;
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
        // A fuzzer cannot forge checksums; built for one, the parser goes on past them so that
        // the size checks and the sections behind them get explored too.
        if (!matches) throw InputError(file_ + ": the " + std::string(section) + " section is corrupt (checksum mismatch)");
#else
        (void)matches;
#endif
    }
    std::size_t position() const { return position_; }
    void skip(std::size_t n) { position_ += n; }

private:
    const std::vector<unsigned char>& data_;
    std::string file_;
    std::size_t position_ = 0;
};

}  // namespace

void saveRawSweep(const RawSweep& sweep, const std::filesystem::path& path) {
    Writer w;
    w.bytes(kMagic, 8);
    w.u32(kVersion);
    w.u32(0);
    w.u64(sweep.samples.size());
    w.u64(sweep.angles.size());
    w.crcSince(0);
    std::size_t start = w.size();
    for (const auto& s : sweep.samples) {
        w.u64(s.timeUs);
        w.f32(s.theta);
        w.f32(s.range);
        w.u8(s.intensity);
        w.u8(0);
        w.u8(0);
        w.u8(0);
        w.u32(s.line);
    }
    w.crcSince(start);
    start = w.size();
    for (const auto& a : sweep.angles) {
        w.u64(a.timeUs);
        w.f64(a.phi);
        w.u64(a.deviceTimeUs);
    }
    w.crcSince(start);
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out.write(reinterpret_cast<const char*>(w.data().data()), static_cast<std::streamsize>(w.size()));
        if (!out) throw InputError(path.string() + ": cannot write the raw sweep");
    });
}

RawSweep loadRawSweep(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw InputError(file + ": is a folder, not a raw sweep");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file + ": cannot open the raw sweep");
    const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parseRawSweep(data, file);
}

RawSweep parseRawSweep(const std::vector<unsigned char>& data, const std::string& file) {
    if (data.size() < kHeaderBytes || std::memcmp(data.data(), kMagic, 8) != 0)
        throw InputError(file + ": not a WLTCL raw sweep (no WLTCLRAW header)");
    Reader r(data, file);
    r.skip(8);
    const std::uint32_t version = r.u32();
    r.u32();
    const std::uint64_t samples = r.u64(), angles = r.u64();
    r.checkCrc(0, "header");
    if (version != 1 && version != kVersion)
        throw InputError(file + ": raw sweep version " + std::to_string(version) + " is not supported (expected 1 or 2)");
    const std::size_t angleBytes = version == 1 ? kAngleBytesV1 : kAngleBytes;
    if (samples > kMaximumSamples || angles > kMaximumSamples)
        throw InputError(file + ": the header claims more samples than any sweep has");
    const std::uint64_t expected = kHeaderBytes + samples * kSampleBytes + 4 + angles * angleBytes + 4;
    if (data.size() != expected)
        throw InputError(file + ": the file is " + std::to_string(data.size()) + " bytes, its header needs " +
                         std::to_string(expected) + " (truncated?)");
    RawSweep sweep;
    sweep.samples.resize(samples);
    std::size_t start = r.position();
    for (auto& s : sweep.samples) {
        s.timeUs = r.u64();
        s.theta = r.f32();
        s.range = r.f32();
        s.intensity = r.u8();
        r.skip(3);
        s.line = r.u32();
    }
    r.checkCrc(start, "sample");
    sweep.angles.resize(angles);
    start = r.position();
    for (auto& a : sweep.angles) {
        a.timeUs = r.u64();
        a.phi = r.f64();
        if (version >= 2) a.deviceTimeUs = r.u64();
    }
    r.checkCrc(start, "platform-angle");
    return sweep;
}

}  // namespace wltcl::core
