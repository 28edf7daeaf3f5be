#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/core/world_frame/reflector_fit.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/core/world_frame/world_frame.h"

namespace wltcl::core {
namespace {

// A fixed platform pose: scanner 3.3 m up beside the bay, platform x 20 deg off world X.
Eigen::Isometry3d platformFromWorld() { return platformFromWorldOf(ScannerSettings{}, 20.0); }

std::array<Eigen::Vector3d, 4> inPlatform(const std::array<Eigen::Vector3d, 4>& world) {
    std::array<Eigen::Vector3d, 4> result;
    for (std::size_t i = 0; i < 4; ++i) result[i] = platformFromWorld() * world[i];
    return result;
}

const std::array<Eigen::Vector3d, 4> kCorners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(16, 0, 0),
                                                  Eigen::Vector3d(16, 4.5, 0), Eigen::Vector3d(0, 4.5, 0)};

TEST(WorldFrameTest, RecoversTheWorldFromTheFourCentres) {
    const WorldFrame frame = buildWorldFrame(inPlatform(kCorners));
    EXPECT_TRUE(frame.worldFromPlatform.isApprox(platformFromWorld().inverse(), 1e-9));
    EXPECT_TRUE((frame.worldFromPlatform * frame.platformFromWorld).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
    EXPECT_NEAR(frame.parkingLength, 16.0, 1e-9);
    EXPECT_NEAR(frame.parkingWidth, 4.5, 1e-9);
    for (const double angle : frame.cornerAngles) EXPECT_NEAR(angle, 90.0, 1e-6);
    EXPECT_TRUE(frame.warnings.empty());
    // The scanner (platform origin) is 3.3 m above the ground of the new frame.
    EXPECT_NEAR((frame.worldFromPlatform * Eigen::Vector3d::Zero()).z(), 3.3, 1e-9);
}

TEST(WorldFrameTest, ClockwiseNumberingIsRefused) {
    auto swapped = kCorners;
    std::swap(swapped[1], swapped[3]);
    try {
        buildWorldFrame(inPlatform(swapped));
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("boards given in the wrong order"), std::string::npos);
    }
}

TEST(WorldFrameTest, CoincidentBoardsAreRefused) {
    auto same = kCorners;
    same[2] = same[1];
    EXPECT_THROW(buildWorldFrame(inPlatform(same)), InputError);
}

TEST(WorldFrameTest, AWarpedLayoutIsReported) {
    auto warped = kCorners;
    warped[2] += Eigen::Vector3d(0.3, 0.0, 0.05);
    const WorldFrame frame = buildWorldFrame(inPlatform(warped));
    EXPECT_FALSE(frame.warnings.empty());
}

class ReflectorSceneTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        std::mt19937_64 random(31);
        const TruckScene yard = makeEmptyYard(YardSettings{}, random);
        ScannerSettings fine;  // the site set-up's high-resolution sweep
        fine.thetaStepDegrees = 0.1;
        fine.phiStepDegrees = 0.1;
        scene() = scanScene(yard, fine, platformFromWorld(), 12);
    }
    static Cloud& scene() {
        static Cloud cloud;
        return cloud;
    }
    static SelectionRegion boxAround(const Eigen::Vector3d& world, double half) {
        // A box drawn in the platform frame around the board, as an operator would.
        const Eigen::Vector3d centre = platformFromWorld() * world;
        return SelectionRegion::box(centre - Eigen::Vector3d::Constant(half), centre + Eigen::Vector3d::Constant(half));
    }
};

TEST_F(ReflectorSceneTest, BoardCentresAreFoundWithinACentimetre) {
    std::array<Eigen::Vector3d, 4> centres;
    for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector3d truth = kCorners[i] + Eigen::Vector3d(0, 0, 0.004);
        const ReflectorFit fit = fitReflector(scene(), boxAround(truth, 0.6), {}, "P" + std::to_string(i + 1));
        centres[i] = fit.centre;
        const double error = (fit.centre - platformFromWorld() * truth).norm();
        std::cout << "P" << i + 1 << ": " << fit.pointCount << " points, error " << error * 1000 << " mm, spacing "
                  << fit.spacing * 1000 << " mm\n";
        if (fit.pointCount >= 100)
            EXPECT_LT(error, 0.01) << "P" << i + 1 << " with " << fit.pointCount << " points";
        else
            EXPECT_LT(error, 0.5 * fit.spacing) << "P" << i + 1 << " with " << fit.pointCount << " points";
        EXPECT_GE(fit.threshold, 150.0);
    }
    const WorldFrame frame = buildWorldFrame(centres);
    EXPECT_NEAR(frame.parkingLength, 16.0, 0.02);
    EXPECT_NEAR(frame.parkingWidth, 4.5, 0.02);
}

TEST(SparseReflectorTest, BoardsInAStandardSweepAreWithinHalfTheirPointSpacing) {
    std::mt19937_64 random(32);
    const Cloud scene = scanScene(makeEmptyYard(YardSettings{}, random), ScannerSettings{}, platformFromWorld(), 13);
    for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector3d truth = platformFromWorld() * (kCorners[i] + Eigen::Vector3d(0, 0, 0.004));
        const SelectionRegion region =
            SelectionRegion::box(truth - Eigen::Vector3d::Constant(0.6), truth + Eigen::Vector3d::Constant(0.6));
        ReflectorFitSettings settings;
        settings.minimumPoints = 10;
        const ReflectorFit fit = fitReflector(scene, region, settings, "P" + std::to_string(i + 1));
        const double error = (fit.centre - truth).norm();
        std::cout << "sparse P" << i + 1 << ": " << fit.pointCount << " points, error " << error * 1000
                  << " mm, spacing " << fit.spacing * 1000 << " mm\n";
        EXPECT_LT(error, 0.5 * fit.spacing) << "P" << i + 1;
        if (fit.uncertainty > settings.warnedUncertainty) {
            EXPECT_FALSE(fit.warnings.empty());
        }
    }
}

TEST_F(ReflectorSceneTest, AFrustumSelectionWorksLikeABox) {
    const Eigen::Vector3d truth = platformFromWorld() * Eigen::Vector3d(0, 4.5, 0.004);
    const Eigen::Vector3d scanner = Eigen::Vector3d::Zero();
    // Four planes through the scanner around the board, as a rubber band in the view gives.
    const Eigen::Vector3d axis = (truth - scanner).normalized();
    const Eigen::Vector3d a = axis.unitOrthogonal(), b = axis.cross(a);
    std::vector<Eigen::Vector4d> planes;
    for (const Eigen::Vector3d& side : {a, Eigen::Vector3d(-a), b, Eigen::Vector3d(-b)}) {
        const Eigen::Vector3d edge = (truth + 0.5 * side - scanner).normalized();
        Eigen::Vector3d normal = edge.cross(side.cross(axis)).normalized();
        if (normal.dot(truth - scanner) < 0) normal = -normal;
        if (normal.dot(truth - scanner) < 0 || normal.dot(-side) < 0) normal = -normal;
        planes.emplace_back(normal.x(), normal.y(), normal.z(), -normal.dot(scanner));
    }
    const ReflectorFit fit = fitReflector(scene(), SelectionRegion::frustum(planes), {}, "P4");
    EXPECT_LT((fit.centre - truth).norm(), 0.02);
}

TEST_F(ReflectorSceneTest, AnEmptyOrDullSelectionNamesTheBoard) {
    try {
        fitReflector(scene(), boxAround(Eigen::Vector3d(8, 2, 0), 0.4), {}, "P3");  // bare asphalt
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("board P3: only 0 bright points"), std::string::npos) << error.what();
    }
    try {
        fitReflector(scene(), boxAround(Eigen::Vector3d(8, 2, 5), 0.4), {}, "P2");  // thin air
        FAIL();
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(), "board P2: no points inside its selection");
    }
}

TEST(OtsuThresholdTest, SplitsTwoPopulations) {
    std::vector<float> values(100, 30.0f);
    values.insert(values.end(), 20, 240.0f);
    const double threshold = otsuThreshold(values);
    EXPECT_GT(threshold, 30.0);
    EXPECT_LE(threshold, 240.0);
}

TEST(ParkingAreaTest, KeepsOnlyPointsInsideTheAreaInTheWorldFrame) {
    Cloud platform;
    for (const Eigen::Vector3d& world : {Eigen::Vector3d(5, 2, 1.0), Eigen::Vector3d(5, 2, 0.1),
                                        Eigen::Vector3d(-1, 2, 1.0), Eigen::Vector3d(5, 5, 1.0),
                                        Eigen::Vector3d(15.9, 4.4, 3.9)}) {
        Point p;
        p.getVector3fMap() = (platformFromWorld() * world).cast<float>();
        platform.push_back(p);
    }
    const Cloud vehicle = cropToParkingArea(platform, platformFromWorld().inverse(), {16, 4.5, 0.3, 4.0});
    ASSERT_EQ(vehicle.size(), 2u);
    EXPECT_NEAR(vehicle[0].x, 5.0f, 1e-4f);
    EXPECT_NEAR(vehicle[0].z, 1.0f, 1e-4f);
}

TEST(SiteFileTest, WrittenSiteReadsBackAndKeepsThePreviousFile) {
    Site site;
    site.reflectorCentres = inPlatform(kCorners);
    site.worldFromPlatform = platformFromWorld().inverse();
    site.parkingArea = {16, 4.5, 0.3, 4.0};
    site.created = utcNow();
    const auto folder = std::filesystem::temp_directory_path() / "wltcl_site_test";
    std::filesystem::remove_all(folder);
    saveSite(site, folder / "site.json");
    site.parkingArea.highest = 3.5;
    saveSite(site, folder / "site.json");
    const Site back = loadSite(folder / "site.json");
    EXPECT_TRUE(back.worldFromPlatform.isApprox(site.worldFromPlatform, 1e-12));
    EXPECT_DOUBLE_EQ(back.parkingArea.highest, 3.5);
    EXPECT_TRUE(back.reflectorCentres[2].isApprox(site.reflectorCentres[2]));
    EXPECT_DOUBLE_EQ(loadSite(folder / "site.json.previous").parkingArea.highest, 4.0);
    std::filesystem::remove_all(folder);
}

TEST(SiteFileTest, BrokenSiteFilesNameTheField) {
    auto errorOf = [](const std::string& text) {
        try {
            parseSite(text, "site.json");
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(errorOf("{}"), "site.json: not a WLTCL site file (field 'format' must be \"wltcl-site\")");
    Site site;
    site.parkingArea = {16, 4.5, 0.3, 4.0};
    std::string text = siteToJson(site);
    EXPECT_EQ(errorOf(text), "no error");
    const std::string sheared = [&] {
        auto document = text;
        const auto at = document.find("\"T_world_from_platform\"");
        const auto one = document.find("1.0", at);
        return document.replace(one, 3, "2.0");
    }();
    EXPECT_EQ(errorOf(sheared),
              "site.json: field 'T_world_from_platform': expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
    EXPECT_NE(errorOf("{\"format\": \"wltcl-site\", \"version\": 1}").find("missing field 'reflector_centres'"),
              std::string::npos);
    // Fields of the wrong kind and numbers that do not fit once aborted the CLI and the GUI.
    EXPECT_EQ(errorOf("{\"format\": 5}"), "site.json: field 'format' must be text, not 5");
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string document = text;
        return document.replace(document.find(from), from.size(), to);
    };
    EXPECT_NE(errorOf(replaced("\"created\": \"", "\"created\": 5, \"x\": \"")).find("field 'created' must be text"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced("\"length\": 16", "\"length\": 1e999")).find("site.json: not valid JSON"),
              std::string::npos);
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

// The whole chain in the core: board centres from an empty-bay sweep, the frame, then the crop
// of a truck scene: the truck stays whole, the ground and the boards go.
TEST(ParkingAreaTest, CropKeepsTheWholeTruckAndNoGroundOrBoards) {
    std::mt19937_64 yardRandom(33);
    ScannerSettings fine;
    fine.thetaStepDegrees = 0.1;
    fine.phiStepDegrees = 0.1;
    const Cloud empty = scanScene(makeEmptyYard(YardSettings{}, yardRandom), fine, platformFromWorld(), 14);
    std::array<Eigen::Vector3d, 4> centres;
    for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector3d truth = platformFromWorld() * (kCorners[i] + Eigen::Vector3d(0, 0, 0.004));
        centres[i] = fitReflector(empty, SelectionRegion::box(truth - Eigen::Vector3d::Constant(0.6), truth + Eigen::Vector3d::Constant(0.6)),
                                  {}, "P" + std::to_string(i + 1))
                         .centre;
    }
    const WorldFrame frame = buildWorldFrame(centres);

    std::mt19937_64 truckRandom(34);
    const TruckScene scene = makeTruckScene(SizeClass::Large, BodyType::Fence, YardSettings{}, truckRandom);
    const Cloud platform = scanScene(scene, ScannerSettings{}, platformFromWorld(), 15);
    const Cloud vehicle = cropToParkingArea(platform, frame.worldFromPlatform, {frame.parkingLength, frame.parkingWidth, 0.3, 4.0});
    ASSERT_GT(vehicle.size(), 10000u);
    double lowestX = 1e9, highestX = -1e9;
    for (const auto& p : vehicle) {
        EXPECT_GE(p.z, 0.3f);      // no ground, no boards (they lie on it)
        EXPECT_LT(p.intensity, 225.0f) << "a reflector point survived the crop";
        lowestX = std::min(lowestX, double(p.x));
        highestX = std::max(highestX, double(p.x));
    }
    double truckLow = 1e9, truckHigh = -1e9;
    for (const auto& k : scene.truth.keyPoints) {
        truckLow = std::min(truckLow, k.x());
        truckHigh = std::max(truckHigh, k.x());
    }
    // The compartment reaches the crop's ends (its far ends are sparsely scanned, hence 0.15 m) and
    // the estimated frame keeps what the true frame keeps.
    EXPECT_LT(lowestX, truckLow + 0.15);
    EXPECT_GT(highestX, truckHigh - 0.15);
    const Cloud exact = cropToParkingArea(platform, platformFromWorld().inverse(), {16.0, 4.5, 0.3, 4.0});
    EXPECT_NEAR(static_cast<double>(vehicle.size()), static_cast<double>(exact.size()), 0.005 * exact.size());
}

}  // namespace
}  // namespace wltcl::core

#include "wltcl/core/world_frame/screen_selection.h"

namespace wltcl::core {
namespace {

// A perspective camera at `eye` looking at `target`, z up, 40 deg field of view.
Eigen::Matrix4d lookAtProjection(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double aspect) {
    const Eigen::Vector3d f = (target - eye).normalized(), s = f.cross(Eigen::Vector3d::UnitZ()).normalized(), u = s.cross(f);
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = s.transpose();
    view.block<1, 3>(1, 0) = u.transpose();
    view.block<1, 3>(2, 0) = -f.transpose();
    view(0, 3) = -s.dot(eye);
    view(1, 3) = -u.dot(eye);
    view(2, 3) = f.dot(eye);
    const double n = 0.1, far = 100.0, t = std::tan(20.0 * M_PI / 180.0);
    Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
    projection(0, 0) = 1.0 / (aspect * t);
    projection(1, 1) = 1.0 / t;
    projection(2, 2) = -(far + n) / (far - n);
    projection(2, 3) = -2.0 * far * n / (far - n);
    projection(3, 2) = -1.0;
    return projection * view;
}

TEST(ScreenSelectionTest, TheFrustumHoldsExactlyThePointsThatProjectIntoTheRectangle) {
    const Eigen::Matrix4d camera = lookAtProjection({-5, -8, 6}, {8, 2, 0}, 1.5);
    const ScreenRectangle rectangle{-0.2, 0.35, -0.1, 0.4, -1, 1};
    const SelectionRegion region = frustumFromScreen(camera, rectangle);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> coordinate(-10, 20);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random) * 0.3);
        const Eigen::Vector4d s = projectToScreen(camera, p);
        const bool projects = s.w() > 0 && s.x() >= rectangle.left && s.x() <= rectangle.right && s.y() >= rectangle.bottom &&
                              s.y() <= rectangle.top && s.z() >= -1 && s.z() <= 1;
        ASSERT_EQ(region.contains(p), projects) << p.transpose();
        inside += projects;
    }
    EXPECT_GT(inside, 100);
}

TEST(ScreenSelectionTest, ADepthLimitCutsWhatLiesBehindTheBoard) {
    const Eigen::Matrix4d camera = lookAtProjection({0, -10, 3.3}, {0, 0, 0}, 1.0);
    const Eigen::Vector4d board = projectToScreen(camera, {0, 0, 0});
    ScreenRectangle rectangle{board.x() - 0.05, board.x() + 0.05, board.y() - 0.05, board.y() + 0.05, -1,
                              projectToScreen(camera, {0, 1, 0}).z()};
    const SelectionRegion region = frustumFromScreen(camera, rectangle);
    EXPECT_TRUE(region.contains({0, 0, 0}));
    EXPECT_FALSE(region.contains(Eigen::Vector3d(0, 5, -1.65)));  // further along the same ray
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

TEST(ScreenSelectionTest, ADepthLimitCutsTheFrustumAlongTheView) {
    const SelectionRegion everything = SelectionRegion::frustum({});
    const SelectionRegion near = limitDepth(everything, Eigen::Vector3d(0, 0, 10), Eigen::Vector3d(0, 0, -2), 4.0);
    EXPECT_TRUE(near.contains(Eigen::Vector3d(3, 1, 7)));    // 3 m in front of the eye
    EXPECT_FALSE(near.contains(Eigen::Vector3d(0, 0, 5)));   // 5 m: beyond the limit
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

TEST(WorldFrameTest, DiagonalsThatDifferMoreThanTheBoardsSigmaAllowAreReported) {
    auto stretched = kCorners;
    stretched[2] += Eigen::Vector3d(16, 4.5, 0).normalized() * 0.05;  // P3 5 cm out along the diagonal
    const WorldFrame sharp = buildWorldFrame(inPlatform(stretched), Eigen::Vector3d::Zero(), {0.002, 0.002, 0.002, 0.002});
    EXPECT_NEAR(sharp.diagonalDifference, 0.05, 1e-3);
    ASSERT_FALSE(sharp.warnings.empty());
    EXPECT_NE(sharp.warnings.front().find("the diagonals differ by 5.0 cm"), std::string::npos) << sharp.warnings.front();
    // Boards known to 3 cm each cannot tell a 5 cm difference from their own error: no warning.
    const WorldFrame blurred = buildWorldFrame(inPlatform(stretched), Eigen::Vector3d::Zero(), {0.03, 0.03, 0.03, 0.03});
    EXPECT_GT(blurred.diagonalAllowance, 0.05);
    EXPECT_TRUE(blurred.warnings.empty()) << blurred.warnings.front();
}

}  // namespace
}  // namespace wltcl::core
