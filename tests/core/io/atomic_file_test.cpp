#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wltcl/core/io/atomic_file.h"

namespace wltcl::core {
namespace {

std::string readAll(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

class AtomicFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("wltcl_atomic_" + std::string(::testing::UnitTest::GetInstance()
                                                      ->current_test_info()
                                                      ->name()));
        std::filesystem::remove_all(folder_);
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }
    std::filesystem::path folder_;
};

TEST_F(AtomicFileTest, ReplacesContentAndKeepsThePreviousVersion) {
    const auto target = folder_ / "site.json";
    writeTextAtomically(target, "first");
    writeTextAtomically(target, "second", /*keepPrevious=*/true);
    EXPECT_EQ(readAll(target), "second");
    EXPECT_EQ(readAll(folder_ / "site.json.previous"), "first");
}

TEST_F(AtomicFileTest, AFailingWriterLeavesTheOldFileUntouched) {
    const auto target = folder_ / "calibration.json";
    writeTextAtomically(target, "good");
    EXPECT_THROW(writeFileAtomically(target,
                                     [](const std::filesystem::path& temporary) {
                                         std::ofstream(temporary) << "half";
                                         throw std::runtime_error("disk full");
                                     }),
                 std::runtime_error);
    EXPECT_EQ(readAll(target), "good");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_),
                            std::filesystem::directory_iterator{}),
              1);
}

TEST_F(AtomicFileTest, CreatesMissingFolders) {
    const auto target = folder_ / "a" / "b" / "result.json";
    writeTextAtomically(target, "{}");
    EXPECT_EQ(readAll(target), "{}");
}

}  // namespace
}  // namespace wltcl::core
