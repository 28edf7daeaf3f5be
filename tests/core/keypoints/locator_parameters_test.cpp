#include <gtest/gtest.h>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/keypoints/locator_parameters.h"

namespace wltcl::core {
namespace {

std::string errorOf(const std::string& json) {
    try {
        parseLocatorParameters(json, "p.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "no error";
}

TEST(LocatorParametersTest, DefaultsAreThePapers) {
    const LocatorParameters p;
    EXPECT_EQ(p.neighbours, 33);
    EXPECT_DOUBLE_EQ(p.regionAngleDegrees, 19.0);
    EXPECT_TRUE(p.fusion);
    EXPECT_TRUE(p.completion);
}

TEST(LocatorParametersTest, ReadsKnownKeys) {
    const LocatorParameters p = parseLocatorParameters(
        R"({"neighbours": 31, "region_angle_deg": 17.5, "fusion": false, "edge_method": "paper",
            "cab_direction": "-x", "voxel_size_m": 0})",
        "p.json");
    EXPECT_EQ(p.neighbours, 31);
    EXPECT_DOUBLE_EQ(p.regionAngleDegrees, 17.5);
    EXPECT_FALSE(p.fusion);
    EXPECT_EQ(p.edgeMethod, EdgeMethod::Paper);
    EXPECT_EQ(p.cabDirection, CabDirection::MinusX);
    EXPECT_DOUBLE_EQ(p.voxelSize, 0.0);
}

TEST(LocatorParametersTest, ErrorsNameTheFileAndTheKey) {
    EXPECT_EQ(errorOf(R"({"neigbours": 33})"), "p.json: unknown parameter 'neigbours'");
    EXPECT_EQ(errorOf(R"({"neighbours": 3})"),
              "p.json: parameter 'neighbours': expected an integer in [8, 100], got 3");
    EXPECT_EQ(errorOf(R"({"region_angle_deg": "19"})"), "p.json: parameter 'region_angle_deg': expected a number");
    EXPECT_EQ(errorOf(R"({"fusion": 1})"), "p.json: parameter 'fusion': expected true or false");
    EXPECT_EQ(errorOf(R"([1, 2])"), "p.json: expected a JSON object of parameters");
    EXPECT_NE(errorOf(R"({"neighbours": )").find("p.json: not valid JSON"), std::string::npos);
}

TEST(LocatorParametersTest, WrittenParametersReadBackTheSame) {
    LocatorParameters p;
    p.neighbours = 35;
    p.snapEnds = true;
    p.cabDirection = CabDirection::PlusX;
    const LocatorParameters back = parseLocatorParameters(locatorParametersToJson(p), "written");
    EXPECT_EQ(back.neighbours, 35);
    EXPECT_TRUE(back.snapEnds);
    EXPECT_EQ(back.cabDirection, CabDirection::PlusX);
}

TEST(LocatorParametersTest, AMinimumAboveItsMaximumIsRefusedWithBothKeys) {
    try {
        parseLocatorParameters(R"({"min_length_m": 9, "max_length_m": 8})", "p.json");
        FAIL() << "crossed limits were accepted";
    } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("'min_length_m'"), std::string::npos) << what;
        EXPECT_NE(what.find("'max_length_m'"), std::string::npos) << what;
    }
    EXPECT_THROW(parseLocatorParameters(R"({"max_floor_height_m": 0.3})", "p.json"), InputError);
    EXPECT_DOUBLE_EQ(parseLocatorParameters(R"({"max_floor_height_m": 2.2})", "p.json").limits.maximumFloorHeight, 2.2);
    // A cap above the threshold would let a guessed cab end through.
    EXPECT_THROW(parseLocatorParameters(R"({"confidence_threshold": 0.2})", "p.json"), InputError);
    const auto lowered = parseLocatorParameters(
        R"({"confidence_threshold": 0.2, "confidence_cab_guess_cap": 0.1, "confidence_doubt_cap": 0.1})", "p.json");
    EXPECT_DOUBLE_EQ(lowered.confidence.threshold, 0.2);
}

TEST(LocatorParametersTest, MissingFileIsNamed) {
    try {
        loadLocatorParameters("/nonexistent/params.json");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(), "/nonexistent/params.json: cannot open the parameter file");
    }
}

}  // namespace
}  // namespace wltcl::core
