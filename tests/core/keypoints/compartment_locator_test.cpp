#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>

#include "support/synthetic_clouds.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"

namespace wltcl::core {
namespace {

double largestError(const KeyPoints& found, const std::array<Eigen::Vector3d, 8>& truth) {
    double worst = 0.0;
    for (std::size_t i = 0; i < 8; ++i) worst = std::max(worst, (found[i] - truth[i]).norm());
    return worst;
}

TEST(CompartmentLocatorTest, IdealOpenBoxIsLocatedWithinTwoCentimetres) {
    const testing::OpenBox box;
    const LocatorResult result = CompartmentLocator().locate(testing::sampleOpenBox(box));
    ASSERT_TRUE(result.located()) << result.reason << "; " << ::testing::PrintToString(result.evidence);
    EXPECT_LT(largestError(result.keyPoints, testing::openBoxKeyPoints(box)), 0.02);
    EXPECT_EQ(result.bodyType, "fence");
    EXPECT_EQ(result.frontEvidence, "cab points beyond the compartment end");
    EXPECT_NEAR(result.loadableRegion.length, 6.0, 0.02);
    EXPECT_NEAR(result.loadableRegion.width, 2.3, 0.02);
    EXPECT_NEAR(result.loadableRegion.height, 0.8, 0.02);
    EXPECT_GT(result.quality, 0.9);
    EXPECT_GT(result.timingMs.at("total"), 0.0);
}

TEST(CompartmentLocatorTest, NoisySmallTruckIsStillWithinTwoCentimetres) {
    testing::OpenBox box;
    box.length = 3.8;
    box.width = 1.8;
    box.height = 0.4;
    box.floor = 0.9;
    box.noise = 0.005;
    const LocatorResult result = CompartmentLocator().locate(testing::sampleOpenBox(box, 3));
    ASSERT_TRUE(result.located()) << result.reason;
    EXPECT_LT(largestError(result.keyPoints, testing::openBoxKeyPoints(box)), 0.02);
}

TEST(CompartmentLocatorTest, RigidMotionAndShuffledPointsGiveTheSameCompartment) {
    const testing::OpenBox box;
    const Cloud cloud = testing::sampleOpenBox(box);
    const LocatorResult reference = CompartmentLocator().locate(cloud);
    ASSERT_TRUE(reference.located());

    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.translate(Eigen::Vector3d(3.7, -2.1, 0.0));
    motion.rotate(Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()));
    const LocatorResult moved = CompartmentLocator().locate(testing::shuffled(testing::transformed(cloud, motion), 5));
    ASSERT_TRUE(moved.located()) << moved.reason;
    for (std::size_t i = 0; i < 8; ++i)
        EXPECT_LT((moved.keyPoints[i] - motion * reference.keyPoints[i]).norm(), 0.01) << kKeyPointLabels[i];

    const LocatorResult reordered = CompartmentLocator().locate(testing::shuffled(cloud, 11));
    for (std::size_t i = 0; i < 8; ++i) EXPECT_LT((reordered.keyPoints[i] - reference.keyPoints[i]).norm(), 1e-6);
}

// A bay sloping under the level world frame pitches the truck: fitted level, its ends would be
// 8 cm off in height at each end of a 6 m box.
TEST(CompartmentLocatorTest, APitchedTruckOnASlopedBayIsLocatedWithItsPitch) {
    const testing::OpenBox box;
    const auto truth = testing::openBoxKeyPoints(box);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : truth) centre += p / 8.0;
    const double pitch = 1.5 * M_PI / 180.0;
    const Eigen::Isometry3d slope =
        Eigen::Translation3d(centre) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::Translation3d(-centre);
    const LocatorResult result = CompartmentLocator().locate(testing::transformed(testing::sampleOpenBox(box), slope));
    ASSERT_TRUE(result.located()) << result.reason;
    std::array<Eigen::Vector3d, 8> pitched;
    for (std::size_t i = 0; i < 8; ++i) pitched[i] = slope * truth[i];
    EXPECT_LT(largestError(result.keyPoints, pitched), 0.03);
    EXPECT_NEAR(std::abs(result.loadableRegion.pitchDegrees), 1.5, 0.2);
    EXPECT_NEAR(result.loadableRegion.length, 6.0, 0.03);
    EXPECT_NE(result.evidence.front().find("slope"), std::string::npos);

    // A level truck is not tilted.
    const LocatorResult level = CompartmentLocator().locate(testing::sampleOpenBox(box));
    EXPECT_EQ(level.loadableRegion.pitchDegrees, 0.0);
}

// Point counts favour what is near the scanner: a dense post close behind the rear must not
// outvote a cab-wide body beyond the front.
TEST(CompartmentLocatorTest, ANarrowDenseObjectBehindTheRearDoesNotTakeTheCabsPlace) {
    const testing::OpenBox box;
    Cloud cloud = testing::sampleOpenBox(box);
    std::size_t cabPoints = 0;
    for (const auto& p : cloud) cabPoints += p.x > box.length + 0.3;
    for (double x = -1.8; x <= -1.5; x += 0.002)
        for (double y = 0.3; y <= 0.6; y += 0.02)
            for (double z = 0.2; z <= 1.0; z += 0.02) cloud.push_back(testing::pointAt(x, y, z));
    std::size_t postPoints = 0;
    for (const auto& p : cloud) postPoints += p.x < -0.3;
    ASSERT_GT(postPoints, 2 * cabPoints) << "the post must outnumber the cab for this test to mean anything";
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    const LocatorResult result = CompartmentLocator().locate(cloud);
    ASSERT_TRUE(result.located()) << result.reason;
    EXPECT_GT(result.vehicleAxes.forward.x(), 0.9) << "front must be the cab end (+x)";
    EXPECT_LT(largestError(result.keyPoints, testing::openBoxKeyPoints(box)), 0.03);
}

// A pallet or a low trailer behind the rear is as wide as a cab and, seen from above, covers
// far more ground; but it stays below the compartment's floor, where no cab ends.
TEST(CompartmentLocatorTest, AWideLowPalletBehindTheRearIsNotTakenForTheCab) {
    const testing::OpenBox box;
    Cloud cloud = testing::sampleOpenBox(box);
    for (double x = -2.4; x <= -1.2; x += 0.03)
        for (double y = 0.0; y <= box.width; y += 0.03) cloud.push_back(testing::pointAt(x, y, 0.9));
    for (double y = 0.0; y <= box.width; y += 0.03)
        for (double z = 0.1; z <= 0.9; z += 0.03) cloud.push_back(testing::pointAt(-1.2, y, z));
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    const LocatorResult result = CompartmentLocator().locate(cloud);
    ASSERT_TRUE(result.located()) << result.reason;
    EXPECT_GT(result.vehicleAxes.forward.x(), 0.9) << "front must be the cab end (+x), not the pallet's";
    EXPECT_LT(largestError(result.keyPoints, testing::openBoxKeyPoints(box)), 0.03);
}

// No truck's floor is 2 m up: a body seen only above that (its lower part hidden by a vehicle
// in front of it) has no measured bottom, and is refused with the reason.
TEST(CompartmentLocatorTest, ABodyWhoseBottomIsTwoMetresUpIsRefusedSayingWhy) {
    testing::OpenBox box;
    box.floor = 2.0;
    const LocatorResult result = CompartmentLocator().locate(testing::sampleOpenBox(box));
    EXPECT_FALSE(result.located());
    EXPECT_FALSE(result.uncertain());
    EXPECT_NE(result.reason.find("above 1.70 m"), std::string::npos) << result.reason;

    LocatorParameters parameters;
    parameters.limits.maximumFloorHeight = 2.5;  // a site with a raised bay, configured
    EXPECT_TRUE(CompartmentLocator(parameters).locate(testing::sampleOpenBox(box)).located());
}

TEST(CompartmentLocatorTest, ThePaperMethodLocatesTheIdealBoxToo) {
    LocatorParameters parameters;
    parameters.edgeMethod = EdgeMethod::Paper;
    parameters.snapEnds = true;
    const testing::OpenBox box;
    const LocatorResult result = CompartmentLocator(parameters).locate(testing::sampleOpenBox(box));
    ASSERT_TRUE(result.located()) << result.reason;
    // The paper's edges run along the outermost raster cells and the near foot is outside.
    EXPECT_LT(largestError(result.keyPoints, testing::openBoxKeyPoints(box)), 0.15);
}

TEST(CompartmentLocatorTest, EmptyAndTinyCloudsAreBadInput) {
    EXPECT_THROW(CompartmentLocator().locate(Cloud{}), InputError);
    EXPECT_THROW(CompartmentLocator().locate(testing::horizontalPatch(0.1, 0.05, 1)), InputError);
}

TEST(CompartmentLocatorTest, ANoiseBlobIsNoCompartment) {
    Cloud cloud;
    std::mt19937_64 random(4);
    std::uniform_real_distribution<float> unit(0.0f, 2.0f);
    for (int i = 0; i < 5000; ++i) {
        Point p;
        p.x = unit(random);
        p.y = unit(random);
        p.z = unit(random) + 0.5f;
        cloud.push_back(p);
    }
    const LocatorResult result = CompartmentLocator().locate(cloud);
    EXPECT_FALSE(result.located());
    EXPECT_FALSE(result.reason.empty());
}

TEST(CompartmentLocatorTest, AFlatSlabOnTheGroundIsNoCompartment) {
    const LocatorResult result = CompartmentLocator().locate(testing::horizontalPatch(4.0, 0.03, 0.5));
    EXPECT_FALSE(result.located());
}

class CancelAfterFirstReport final : public Progress {
public:
    void report(double, std::string_view) override { reports_++; }
    bool cancelRequested() const override { return reports_ > 0; }

private:
    std::atomic<int> reports_{0};
};

TEST(CompartmentLocatorTest, CancelStopsTheJob) {
    CancelAfterFirstReport progress;
    EXPECT_THROW(CompartmentLocator().locate(testing::sampleOpenBox({}), progress), Cancelled);
}

// Real LiDAR cars from PCL's data: not trucks, so no compartment may be made up.
TEST(CompartmentLocatorRealDataTest, ParkedCarsAreNoCompartment) {
    const std::filesystem::path folder = std::filesystem::path(WLTCL_SHARED_DATA_DIR) / "pcl";
    int checked = 0;
    for (const char* name : {"car6.pcd", "min_cut_segmentation_tutorial.pcd", "lamppost.pcd"}) {
        const auto path = folder / name;
        if (!std::filesystem::exists(path)) continue;
        const LocatorResult result = CompartmentLocator().locate(*loadCloud(path).cloud);
        EXPECT_FALSE(result.located()) << name << " gave a compartment of length "
                                       << result.loadableRegion.length;
        ++checked;
    }
    if (checked == 0) GTEST_SKIP() << "third-party data absent: " << folder;
}

}  // namespace
}  // namespace wltcl::core
