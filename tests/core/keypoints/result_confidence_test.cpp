// The confidence: what a result rests on decides whether it reaches the robot.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "wltcl/core/keypoints/locator_result_json.h"
#include "wltcl/core/keypoints/result_confidence.h"

namespace wltcl::core {
namespace {

LocatorResult locatedWith(std::vector<FaceEvidence> faces, bool cabSeen) {
    LocatorResult result;
    result.status = LocateStatus::Located;
    result.quality = 0.95;
    result.faces = std::move(faces);
    result.frontFromEvidence = cabSeen;
    return result;
}

std::vector<FaceEvidence> wellSupported() {
    return {{"left", "plane", "the left wall's plane", 1.0}, {"right", "plane", "the right wall's plane", 1.0},
            {"bottom", "plane", "the floor plane", 0.9},     {"top", "edge", "both top rails", 1.0},
            {"front", "points", "where the open top closes", 1.0}, {"rear", "plane", "the rear end's plane", 1.0}};
}

TEST(ResultConfidenceTest, ABoxOnMeasuredFacesWithTheCabSeenIsHandedOn) {
    LocatorResult result = locatedWith(wellSupported(), true);
    assessConfidence(result, true, ConfidenceSettings{});
    EXPECT_TRUE(result.located()) << result.reason;
    EXPECT_NEAR(result.confidence, 0.9, 1e-9);
}

// On the development sets 4 of 7 results handed on at confidence 0.50-0.55 were more than 10 %
// off: corners 4-5 cm from a box (quality 0.52-0.55) are not handed on, however well each face
// is supported; a rail end that disagrees (0.55) still is.
TEST(ResultConfidenceTest, ABoxWhoseCornersAreFourCentimetresFromABoxIsWithheld) {
    LocatorResult result = locatedWith(wellSupported(), true);
    result.quality = 1.0 / (1.0 + 0.045 / 0.05);
    assessConfidence(result, true, ConfidenceSettings{});
    EXPECT_TRUE(result.uncertain());
    EXPECT_NE(result.reason.find("far from a box"), std::string::npos) << result.reason;

    auto faces = wellSupported();
    faces[4] = {"front", "edge", "where the top rails end, which disagree by 0.30 m", 0.55};
    LocatorResult disagreeing = locatedWith(faces, true);
    assessConfidence(disagreeing, true, ConfidenceSettings{});
    EXPECT_TRUE(disagreeing.located()) << disagreeing.reason;
}

TEST(ResultConfidenceTest, AGuessedCabEndIsUncertainAndSaysSo) {
    LocatorResult result = locatedWith(wellSupported(), false);
    assessConfidence(result, true, ConfidenceSettings{});
    EXPECT_TRUE(result.uncertain());
    EXPECT_NE(result.reason.find("cab end cannot be told"), std::string::npos) << result.reason;
}

TEST(ResultConfidenceTest, TheWeakestFaceIsTheReason) {
    auto faces = wellSupported();
    faces[5] = {"rear", "points", "where the open top closes, with a rail running on past it", 0.4};
    LocatorResult result = locatedWith(faces, true);
    assessConfidence(result, true, ConfidenceSettings{});
    ASSERT_TRUE(result.uncertain());
    EXPECT_NE(result.reason.find("the rear rests on where the open top closes"), std::string::npos) << result.reason;
}

TEST(ResultConfidenceTest, FacesAreNamedInTheVehicleFrameWhenTheCabIsAtTheFitsRear) {
    LocatorResult result = locatedWith(wellSupported(), true);
    assessConfidence(result, false, ConfidenceSettings{});
    EXPECT_EQ(result.faces[4].face, "rear");   // the fit's front is the vehicle's rear
    EXPECT_EQ(result.faces[0].face, "right");
}

TEST(ResultConfidenceTest, AFailedConsistencyCheckIsUncertain) {
    LocatorResult result = locatedWith(wellSupported(), true);
    result.doubts.push_back("a 1.5 m stretch of the box is covered across its width above the rails");
    assessConfidence(result, true, ConfidenceSettings{});
    ASSERT_TRUE(result.uncertain());
    EXPECT_NE(result.reason.find("1.5 m stretch"), std::string::npos);
}

// Past the rear the body ends; along a cab as wide as the fences the near wall runs on past
// the front. Which end is the rear is known only once the cab is.
TEST(ResultConfidenceTest, ARearWithTheNearWallRunningOnPastItIsWithheldOnceTheCabIsSeen) {
    auto faces = wellSupported();
    faces[5].nearWallPast = 0.9;
    LocatorResult result = locatedWith(faces, true);
    result.frontEvidence = "cab points beyond the compartment end";
    assessConfidence(result, true, ConfidenceSettings{});
    ASSERT_TRUE(result.uncertain());
    EXPECT_NE(result.reason.find("the near wall running on 0.9 m past it"), std::string::npos) << result.reason;
    EXPECT_NE(nlohmann::json::parse(locatorResultToJson(result))["faces"][5].value("near_wall_past_m", 0.0), 0.0);

    // The same wall past the front (a cab as wide as the fences) leaves it handed on.
    faces = wellSupported();
    faces[4].nearWallPast = 0.9;
    LocatorResult front = locatedWith(faces, true);
    assessConfidence(front, true, ConfidenceSettings{});
    EXPECT_TRUE(front.located()) << front.reason;

    // As does a wall ending within a gate's thickness and the rails' scatter past the rear.
    faces = wellSupported();
    faces[5].nearWallPast = 0.16;
    LocatorResult close = locatedWith(faces, true);
    assessConfidence(close, true, ConfidenceSettings{});
    EXPECT_TRUE(close.located()) << close.reason;
}

// A truck has one cab: an end that is either a cab roof or cargo against the end is cargo at the
// rear once the cab is seen beyond the front, and stays withheld while the cab end is unknown.
TEST(ResultConfidenceTest, AnEndBetweenACabAndCargoIsCargoAtTheRearOnceTheCabIsSeen) {
    auto faces = wellSupported();
    faces[5] = {"rear", "edge", "where the rails end (a cab roof as high as the fences, or cargo against the end)", 0.4};
    faces[5].supportAwayFromTheCab = 0.6;
    faces[5].detailAwayFromTheCab = "where the rails end: cargo against the end, the cab standing beyond the front";
    LocatorResult result = locatedWith(faces, true);
    result.frontEvidence = "cab points beyond the compartment end";
    assessConfidence(result, true, ConfidenceSettings{});
    EXPECT_TRUE(result.located()) << result.reason;
    EXPECT_NEAR(result.faces[5].support, 0.6, 1e-9);
    EXPECT_NE(result.faces[5].detail.find("cargo against the end"), std::string::npos) << result.faces[5].detail;

    LocatorResult atTheCabEnd = locatedWith(faces, true);
    assessConfidence(atTheCabEnd, false, ConfidenceSettings{});  // that end is the front after all
    EXPECT_TRUE(atTheCabEnd.uncertain());
    EXPECT_NE(atTheCabEnd.reason.find("the front rests on where the rails end"), std::string::npos) << atTheCabEnd.reason;
}

TEST(ResultConfidenceTest, AnUncertainResultShowsItsCornersOnlyAsACandidate) {
    LocatorResult result = locatedWith(wellSupported(), false);
    assessConfidence(result, true, ConfidenceSettings{});
    const auto document = nlohmann::json::parse(locatorResultToJson(result));
    EXPECT_EQ(document["status"], "uncertain");
    EXPECT_TRUE(document["keypoints"].empty());
    EXPECT_EQ(document["candidate_keypoints"].size(), 8u);
    EXPECT_EQ(document["faces"].size(), 6u);
    EXPECT_LT(document["confidence"].get<double>(), 0.5);
}

}  // namespace
}  // namespace wltcl::core
