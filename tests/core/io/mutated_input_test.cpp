// Every reader of files the field hands us, fed thousands of damaged versions of a valid file:
// each one is read or refused with an InputError, never a crash, a hang or another exception.
// (The MSOP decoder has a libFuzzer target under ASan/UBSan; these readers depend on PCL and
// nlohmann/json, so they are exercised here, in the normal build, from seeds and fixed
// mutations that reproduce run for run.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::core {
namespace {

constexpr int kMutationsPerSeed = 2000;

std::string readAll(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One damaged copy: flipped bytes, a cut, a repeated slice, or a number made extreme.
std::string mutated(const std::string& seed, std::mt19937_64& random) {
    std::string text = seed;
    auto at = [&](std::size_t size) { return std::uniform_int_distribution<std::size_t>(0, size ? size - 1 : 0)(random); };
    static const char* const kExtremes[] = {"1e999", "-1", "nan", "99999999999", "0", "-0", "\"x\"", "[]", "{}", "null"};
    const int rounds = 1 + static_cast<int>(random() % 3);
    for (int round = 0; round < rounds && !text.empty(); ++round) {
        switch (random() % 5) {
        case 0: text[at(text.size())] = static_cast<char>(random() & 0xFF); break;
        case 1: text.resize(at(text.size())); break;
        case 2: {
            const std::size_t from = at(text.size()), length = std::min<std::size_t>(at(64) + 1, text.size() - from);
            text.insert(at(text.size()), text.substr(from, length));
            break;
        }
        case 3: {  // a number replaced
            const std::size_t digit = text.find_first_of("0123456789", at(text.size()));
            if (digit == std::string::npos) break;
            std::size_t end = digit;
            while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
            text.replace(digit, end - digit, kExtremes[random() % std::size(kExtremes)]);
            break;
        }
        default: text.insert(at(text.size()), 1, static_cast<char>(random() & 0xFF)); break;
        }
    }
    return text;
}

// Feeds the mutations of `seed` to `read`; returns how many were refused (the rest were read).
int exercise(const std::string& seed, const std::string& extension, const std::function<void(const std::filesystem::path&)>& read,
             std::uint64_t rngSeed) {
    const auto path = std::filesystem::temp_directory_path() / ("wltcl_mutated_" + std::to_string(rngSeed) + extension);
    std::mt19937_64 random(rngSeed);
    int refused = 0;
    for (int i = 0; i < kMutationsPerSeed; ++i) {
        const std::string text = mutated(seed, random);
        std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
        try {
            read(path);
        } catch (const InputError&) {
            ++refused;
        } catch (const std::exception& other) {
            ADD_FAILURE() << "mutation " << i << " of " << extension << " threw " << typeid(other).name() << ": " << other.what();
        }
    }
    std::filesystem::remove(path);
    return refused;
}

TEST(MutatedInputTest, CloudFilesAreReadOrRefusedNamingTheProblem) {
    Cloud cloud;
    for (int i = 0; i < 200; ++i) {
        Point p;
        p.x = 0.01f * static_cast<float>(i);
        p.y = 1.0f;
        p.z = 0.5f * static_cast<float>(i % 7);
        p.intensity = static_cast<float>(i % 255);
        cloud.push_back(p);
    }
    const auto folder = std::filesystem::temp_directory_path();
    for (const char* name : {"wltcl_seed.pcd", "wltcl_seed.ply"}) {
        saveCloud(cloud, folder / name);
        const std::string seed = readAll(folder / name);
        std::filesystem::remove(folder / name);
        const std::string extension = std::filesystem::path(name).extension().string();
        const int refused = exercise(seed, extension, [](const auto& path) { loadCloud(path); }, 11);
        EXPECT_GT(refused, 0) << extension << ": the damage must be noticed at least sometimes";
    }
}

TEST(MutatedInputTest, RawSweepsAreReadOrRefused) {
    RawSweep sweep;
    for (int i = 0; i < 300; ++i) {
        RawSample sample;
        sample.timeUs = static_cast<std::uint64_t>(1000 * i);
        sample.theta = 0.01f * static_cast<float>(i);
        sample.range = 2.0f + 0.001f * static_cast<float>(i);
        sample.line = static_cast<std::uint32_t>(i / 30);
        sweep.samples.push_back(sample);
        if (i % 10 == 0) sweep.angles.push_back({static_cast<std::uint64_t>(1000 * i), 0.001 * i, 0});
    }
    const auto path = std::filesystem::temp_directory_path() / "wltcl_seed.wraw";
    saveRawSweep(sweep, path);
    const std::string seed = readAll(path);
    std::filesystem::remove(path);
    EXPECT_GT(exercise(seed, ".wraw", [](const auto& p) { loadRawSweep(p); }, 12), 0);
}

TEST(MutatedInputTest, JsonFilesAreReadOrRefusedNamingTheField) {
    const std::string parameters = R"({"neighbours": 33, "region_angle_deg": 19, "voxel_size": 0.015,
        "confidence": {"threshold": 0.5, "front_guess_cap": 0.3, "doubt_cap": 0.2}})";
    exercise(parameters, ".json", [](const auto& p) { loadLocatorParameters(p); }, 13);
    const std::string calibration = R"({"format": "wltcl-calibration", "id": "cal-1", "w_deg": [-1.46, 5.36, -0.45],
        "t_mm": [14.56, -0.16, 119.67]})";
    EXPECT_GT(exercise(calibration, ".json", [](const auto& p) { loadCalibration(p); }, 14), 0);

    Site site;
    const auto path = std::filesystem::temp_directory_path() / "wltcl_seed_site.json";
    saveSite(site, path);
    const std::string seed = readAll(path);
    std::filesystem::remove(path);
    EXPECT_GT(exercise(seed, ".json", [](const auto& p) { loadSite(p); }, 15), 0);
}

}  // namespace
}  // namespace wltcl::core
