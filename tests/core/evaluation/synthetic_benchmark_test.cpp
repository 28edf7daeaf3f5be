// End to end on freshly generated trucks: the seeds here are neither the development seeds
// (1001-1004) nor the evaluation seeds of docs/benchmarks.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/evaluation/dataset.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/simulation/loading_bay.h"

namespace wltcl::core {
namespace {

class SyntheticBenchmarkTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("wltcl_bench_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    // Generates the scenes and locates each of them with the default parameters.
    // `only`: just those trucks of the `count` (the results then come in that order).
    std::vector<TruckEvaluation> evaluate(ScanVariant variant, std::size_t count, std::uint64_t seed,
                                          TruckPopulation population = TruckPopulation::Classic,
                                          std::vector<std::size_t> only = {}) {
        DatasetSettings settings;
        settings.count = count;
        settings.seed = seed;
        settings.variant = variant;
        settings.yard.population = population;
        settings.onlyScenes = only;
        NullProgress progress;
        writeDataset(folder_, settings, progress);
        const auto entries = readDataset(folder_);
        EXPECT_EQ(entries.size(), only.empty() ? count : only.size());
        return evaluateDataset(entries, LocatorParameters{}, progress);
    }

    // One truck of a wide development dataset, regenerated exactly as it was in the dataset of
    // `count` trucks (a dataset's trucks depend on its count).
    TruckEvaluation developmentTruck(ScanVariant variant, std::uint64_t seed, std::size_t index, std::size_t count = 200) {
        std::filesystem::remove_all(folder_);
        const auto results = evaluate(variant, count, seed, TruckPopulation::Wide, {index});
        if (results.size() != 1) {
            ADD_FAILURE() << "truck " << index << " of " << count << " of seed " << seed << " was not generated";
            return {};
        }
        return results.front();
    }

    std::map<std::string, ClassSummary> run(ScanVariant variant, std::size_t count, std::uint64_t seed,
                                            TruckPopulation population = TruckPopulation::Classic) {
        return summarise(evaluate(variant, count, seed, population));
    }

    // Withheld, not handed on, and the reason names the evidence that was too thin.
    static void expectWithheldFor(const TruckEvaluation& truck, const std::string& why) {
        EXPECT_FALSE(truck.falseLocalisation()) << truck.reason;
        EXPECT_FALSE(truck.located) << truck.reason;
        EXPECT_NE(truck.reason.find(why), std::string::npos) << truck.reason;
    }

    static void expectLocatedWithinFivePercent(const std::vector<TruckEvaluation>& results, std::size_t index) {
        ASSERT_LT(index, results.size());
        const auto& truck = results[index];
        EXPECT_TRUE(truck.located) << truck.id << ": " << truck.reason;
        EXPECT_TRUE(truck.score.correctByLabelAt(0.05)) << truck.id;
    }

    std::filesystem::path folder_;
};

TEST_F(SyntheticBenchmarkTest, FenceTrucksAreLocatedWithinFivePercent) {
    const auto summary = run(ScanVariant::Standard, 9, 5005);
    EXPECT_GE(summary.at("all").correct5, 0.9);
    EXPECT_EQ(summary.count("small"), 1u);
    EXPECT_EQ(summary.count("large"), 1u);
}

TEST_F(SyntheticBenchmarkTest, TrucksWithoutFrontAndRearFacesAreLocatedWithinFivePercent) {
    const auto summary = run(ScanVariant::NoEnds, 8, 5006);
    EXPECT_GE(summary.at("all").correct5, 0.87);
}

TEST_F(SyntheticBenchmarkTest, VansAreLocatedWithinFivePercent) {
    const auto summary = run(ScanVariant::Box, 8, 5007);
    EXPECT_GE(summary.at("all").correct5, 0.87);
}

TEST_F(SyntheticBenchmarkTest, FlatbedsAndBaysWithACarAndAMachineGiveNoCompartment) {
    for (const ScanVariant variant : {ScanVariant::Flatbed, ScanVariant::EmptyBay}) {
        const auto summary = run(variant, 4, 5009, TruckPopulation::Wide);
        ASSERT_EQ(summary.count("none"), 1u) << toString(variant);
        EXPECT_EQ(summary.at("none").trucks, 4u);
        EXPECT_EQ(summary.at("none").falseLocalisations, 0u) << toString(variant);
        EXPECT_EQ(summary.count("all"), 0u) << "no-compartment scenes are not counted as trucks";
        std::filesystem::remove_all(folder_);
    }
}

// Two of the first 20 flatbeds of development seed 5101 were once handed on as vans: the deck
// (a level plane above every edge) as a roof 0.21 m above the chassis, and a neighbour's van
// wall seen across the flatbed, its body put on the flatbed's side by load at the wall's ends.
TEST_F(SyntheticBenchmarkTest, AFlatbedsDeckOrANeighboursWallIsNotHandedOnAsAVan) {
    const auto summary = run(ScanVariant::Flatbed, 20, 5101, TruckPopulation::Wide);
    ASSERT_EQ(summary.count("none"), 1u);
    EXPECT_EQ(summary.at("none").falseLocalisations, 0u);
}

// Vans of 3-4 m seen from 3.3 m: truck_0001 of development seed 5102 was once handed on 15 %
// short, its roof's outline stopping 1.3 m before the side wall's end. Such an end is not
// measured: withheld, saying so.
TEST_F(SyntheticBenchmarkTest, AVanWhoseRoofIsSeenShortOfItsWallIsWithheld) {
    const auto results = evaluate(ScanVariant::Box, 13, 5102, TruckPopulation::Wide);
    std::size_t withheldShort = 0;
    for (const auto& truck : results) {
        EXPECT_FALSE(truck.falseLocalisation()) << truck.id << " handed on more than 10 % off";
        withheldShort += truck.uncertain && truck.reason.find("short of the side wall") != std::string::npos;
    }
    EXPECT_GE(withheldShort, 1u);
}

// truck_0002 of development seed 5102 (no-ends): cargo standing above 0.8 m fences and the cab
// roof made a level top taken for a van's roof, handed on at confidence 1.0 with front and rear
// swapped. No side wall reaches up under that top, as a van's near wall would.
TEST_F(SyntheticBenchmarkTest, ALevelTopWithNoWallUnderItIsNoVansRoof) {
    const auto results = evaluate(ScanVariant::NoEnds, 9, 5102, TruckPopulation::Wide);
    ASSERT_EQ(results.size(), 9u);
    EXPECT_FALSE(results[2].falseLocalisation()) << results[2].id << " handed on more than 10 % off";
    EXPECT_NE(results[2].reason.find("side wall under it"), std::string::npos) << results[2].reason;
    for (const auto& truck : results) EXPECT_FALSE(truck.falseLocalisation()) << truck.id;
}

// truck_0035 of 36 trucks of development seed 5101 (a dataset's trucks depend on its count): a
// large truck with slatted fences, the scanner beside
// it. Only the near fence's top and foot came out as lines; the far fence, slatted and behind
// seven cargo items, formed no plane, and the truck was refused ("no pair of top edges"). Its
// top rail is still in the points, one compartment width across.
TEST_F(SyntheticBenchmarkTest, AFarFenceSeenOnlyAsScatteredPointsStillGivesItsTopRail) {
    const auto results = evaluate(ScanVariant::Standard, 36, 5101, TruckPopulation::Wide);
    expectLocatedWithinFivePercent(results, 35);
    for (const auto& each : results) EXPECT_FALSE(each.falseLocalisation()) << each.id;
}

// truck_0041 of 120 trucks of development seed 5101: a vehicle parked close beside the truck
// added its own long edges outside the truck's fence tops, so no pair of edges enclosed every
// other one and the truck was refused. Open ground between the two sets them apart.
TEST_F(SyntheticBenchmarkTest, AVehicleParkedBesideDoesNotHideTheFenceTops) {
    const auto results = evaluate(ScanVariant::Standard, 120, 5101, TruckPopulation::Wide);
    expectLocatedWithinFivePercent(results, 41);
}

// trucks 150 and 197 of 200 of development seed 5101: small trucks without a rear gate, cargo
// standing across the compartment 0.7-0.8 m short of the rear. Its face was taken for the rear
// end, and both were handed on at confidence 0.9, 14-18 % off. The floor runs on past a cargo
// face, and never past a gate or a headboard.
// (truck_0150 is now fitted in the world frame, where its rails lie level, and withheld: see
// EndsFromLinesAloneAreNamedSoAndWithheld.)
TEST_F(SyntheticBenchmarkTest, ACargoFaceWithTheFloorRunningOnPastItIsNotTheEnd) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 197)}, 0);
}

// truck_0133 of 200 of development seed 5102: tall fences hide the floor, and a cargo item's
// face 1 m inside the rear gate was taken for the rear (16 % off, confidence 0.6). Both rails
// run on past it over an open top; past a headboard they run on only along a cab, whose roof
// closes the top.
TEST_F(SyntheticBenchmarkTest, ACargoFaceWithBothRailsRunningOnOverAnOpenTopIsNotTheEnd) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 133)}, 0);
}

// truck_0037 of 200 of development seed 5102: on a sloped bay the fit in the world frame won on
// its evidence, with front and rear the wrong way round; the fit along the slope puts the
// corners 0.85 m elsewhere. Two fits of one vehicle that disagree cannot both be handed on.
TEST_F(SyntheticBenchmarkTest, ALevelFitThatDisagreesWithTheFitAlongTheSlopeIsWithheld) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Standard, 5102, 37);
    EXPECT_FALSE(truck.falseLocalisation());
    EXPECT_TRUE(truck.uncertain) << truck.reason;
    EXPECT_NE(truck.reason.find("the fit along the vehicle's slope and the level fit disagree"), std::string::npos)
        << truck.reason;
}

// truck_0039 of 200 of development seed 5102: a 12.7 m truck on a sloped bay. Fitted in the
// world frame, the rails' band at one height lost the rails 3 m from the rear and a cargo item
// was taken for the end (15 % off, confidence 0.9), and the disagreement with the fit along the
// slope withheld it. The near wall runs on 1.5 m past that rear, and past a rear the body ends:
// the level fit's rear is withheld on its own evidence, and the fit along the slope, which
// reaches the rear, is handed on.
TEST_F(SyntheticBenchmarkTest, ARearWithTheNearWallRunningOnPastItIsNotTheEnd) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 39)}, 0);
}

// truck_0058 of 200 of development seed 5101: a vehicle parked close beside, its body showing
// two long edges, the second behind the first, and the truck was refused ("no pair of top
// edges"): the strip up to the second held the neighbour's own body. A corridor of open ground
// along the whole truck is enough to set the two apart.
TEST_F(SyntheticBenchmarkTest, ANeighbourWithTwoEdgesLeavesACorridorOfOpenGround) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 58)}, 0);
}

// truck_0152 of 200 of development seed 5102: the neighbour's body leans towards the truck above
// its long edge, into the strip beside the fence top; a corridor 0.4 m wide stays open.
TEST_F(SyntheticBenchmarkTest, ANeighbourLeaningTowardsTheTruckLeavesACorridorOfOpenGround) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 152)}, 0);
}

// truck_0194 of 200 of development seed 5102: a small truck with its floor out of sight and a
// vehicle parked between it and the scanner. The near fence's lowest edge was the line where the
// fence came into sight over the neighbour, the far fence's where it came into sight over the
// near fence; taken for the foot, the bottom lay 0.6 m too high (11 % off, confidence 0.6). A
// foot with something taller beside it, or with nothing of the vehicle under it, is no foot.
TEST_F(SyntheticBenchmarkTest, AWallsLowestEdgeThatMayBeAShadowLineIsNotTakenForItsFoot) {
    for (const ScanVariant variant : {ScanVariant::Standard, ScanVariant::NoEnds}) {
        const TruckEvaluation truck = developmentTruck(variant, 5102, 194);
        EXPECT_FALSE(truck.falseLocalisation()) << truck.id;
        EXPECT_TRUE(truck.uncertain) << truck.reason;
        EXPECT_NE(truck.reason.find("the bottom rests on the wall's lowest edge"), std::string::npos) << truck.reason;
    }
}

// The soak's bay (seed 1): a medium truck with 0.8 m fences and cargo, swept at 30 deg/s
// (1.2 deg between lines). In about one sweep in 30 the lines fell so that a cargo item's top
// made a larger level plane than the floor strips between the items, or the floor formed no
// plane at all, and the top was taken for the floor: handed on 7-8.5 % off at confidence 0.7.
// With the floor unseen, a wheel's long edge was taken for the wall's foot (9.4 % off). Whatever
// the lines' phase (48 phases), the floor is the lowest sizeable level surface well inside the
// box, and a foot has the wall standing on it.
TEST_F(SyntheticBenchmarkTest, ACargoTopLargerThanTheFloorStripsBetweenCargoIsNotTheFloor) {
    const LoadingBay bay = makeLoadingBay(1);
    ASSERT_TRUE(bay.hasTruck);
    ScannerSettings scanner = bay.scanner;
    scanner.phiStepDegrees = 1.2;
    const CompartmentLocator locator;
    for (int phase = 0; phase < 48; ++phase) {
        scanner.phiStartDegrees = 0.025 * phase;
        const Cloud cloud = scanVehicle(bay.scene, ScanVariant::Standard, bay.yard, scanner, 100 + phase);
        const LocatorResult result = locator.locate(cloud);
        const auto& truth = bay.scene.truth;
        const AddScore score =
            scoreKeyPoints(result.keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
        EXPECT_TRUE(!result.located() || score.correctByLabelAt(0.05))
            << "phase " << 0.025 * phase << " deg: handed on " << score.labelledError << " % off; "
            << ::testing::PrintToString(result.evidence);
    }
}

// The simulated bay of device seed 7103: cargo hides the far fence's top rail over its last
// 5.5 m, so the two rails' ends disagree and the end at the near rail's was withheld at any
// sweep speed (support 0.4), though the box was right within 5 cm. The floor ends there too:
// two independent faces show the end.
TEST_F(SyntheticBenchmarkTest, AnEndWhereTheFloorAndTheLongerRailEndIsHandedOn) {
    const LoadingBay bay = makeLoadingBay(7103);
    ASSERT_TRUE(bay.hasTruck);
    const Cloud cloud = scanVehicle(bay.scene, ScanVariant::Standard, bay.yard, bay.scanner, 7103);
    const LocatorResult result = CompartmentLocator().locate(cloud);
    const auto& truth = bay.scene.truth;
    const AddScore score = scoreKeyPoints(result.keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
    EXPECT_TRUE(result.located()) << result.reason;
    EXPECT_TRUE(score.correctByLabelAt(0.05)) << score.labelledError << " % off";
}

// truck_0015 of 200 of development seed 5101: the cab stands 7 cm inside the fences' outer faces
// on either side and its roof 0.5 m above the fence tops. Its side wall rising over the near
// rail was not counted (cargo standing above the fences inside the compartment is not), so the
// rail ran on along the cab and the front was withheld. The cab's wall stands where the rail's
// own points lie there; cargo stands inside the fence's thickness.
TEST_F(SyntheticBenchmarkTest, ACabSlightlyNarrowerThanTheFencesEndsTheRails) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 15)}, 0);
}

// truck_0060 of 200 of development seed 5101, without its end faces: both rails end where the
// cab's side wall rises over them, but the box's lines ran on 1 m along the cab, and the end
// stayed at the lines (ok at confidence 0.7, 10 % off). Where a rail ends at something rising
// over it, an end past both rails comes in to them.
TEST_F(SyntheticBenchmarkTest, AnEndPastRailsThatACabRisesOverComesInToTheRails) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::NoEnds, 5101, 60)}, 0);
}

// truck_0120 of 200 of development seed 5101: cargo taller than the fences stands against the
// headboard and hides the far rail; its face, 1 m inside the end, was taken for the end's plane
// at support 1.0 while the near rail ran on past it under the cargo (ok, 12 % off). The plane
// places that end, but whether it is the end the points do not tell.
TEST_F(SyntheticBenchmarkTest, AnEndFaceWithARailRunningOnUnderCargoTallerThanTheFencesIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Standard, 5101, 120), "with a top rail running on");
}

// truck_0061 of 200 of development seed 5102: a cargo row across an 11 m compartment with low
// fences, 4.6 m inside the headboard, was taken for the front's plane and handed on at
// confidence 0.9, 51 % off, while the near rail ran on 4.7 m past it. Past the cargo the top
// opens again and closes where that rail ends: the headboard.
TEST_F(SyntheticBenchmarkTest, ACargoRowWithTheTopOpenBeyondItIsNotTakenForTheEnd) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 61)}, 0);
}

// truck_0111 of 200 of development seed 5101: the cab's roof lies at the fence tops and its sides
// line up with the fences, so the rails run on along it, the top stays closed up to their end,
// and the box ran 2 m into the cab with front and rear unknown. Nothing of the vehicle stands
// beyond the rails' end, so the closed stretch holds the cab; the headboard closes its own
// window in front of it, and the cab then tells the front.
TEST_F(SyntheticBenchmarkTest, ACabAsHighAndAsWideAsTheFencesEndsTheCompartmentAtTheHeadboard) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 111)}, 0);
}

// truck_0029 of 200 of development seed 5101: cargo taller than the fences hides the far rail
// over the front 4.3 m; the top closes at the cargo, opens again for 2.9 m, and closes where the
// near rail ends, at the headboard. The first closing stretch was kept, withheld with the rail
// running on past it. Where the top opens again for longer than a cab's gap and closes again at
// the longer rail's end, the first stretch is cargo.
TEST_F(SyntheticBenchmarkTest, ATopThatClosesAgainWhereTheLongerRailEndsMakesTheFirstClosingCargo) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 29)}, 0);
}

// truck_0166 of 200 of development seed 5102: past a taller headboard the near rail runs on
// 0.8 m along a cab as wide as the body, whose roof, 0.2 m over the fence tops, is seen too
// sparsely to close the top at once. The top "opened again" for 0.75 m and closed on the cab,
// and the front went 0.84 m into it (17 % off at 0.6). Nothing of a compartment shows under the
// rails in that stretch, and it is shorter than a cab's roof can go unseen.
TEST_F(SyntheticBenchmarkTest, TheGapBeforeACabIsNotTakenForTheCompartmentGoingOn) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 166)}, 0);
}

// truck_0024 of 200 of development seed 5101: a cab as high and as wide as the fences stands
// 0.14 m behind the headboard, a gap too narrow to open the top, so the top closes at the
// headboard and stays closed along the cab roof to where the rails end. The walk out looked on
// inside that stretch and took the cab roof's last scan lines for the end, 2.5 m into the cab.
// Inside a stretch that stays closed for a cab's length up to the rails' end no window is a
// face of its own; the near wall breaks just past where the top closes, so that is the headboard.
TEST_F(SyntheticBenchmarkTest, ACabBehindAGapTooNarrowToOpenTheTopEndsTheCompartmentAtTheHeadboard) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 24)}, 0);
}

// truck_0027 of 200 of development seed 5101: a 10.4 m truck whose cab is as high and as wide as
// its 1.7 m fences, 3 cm behind the headboard: the top closes at the headboard and stays closed
// 2.1 m to where the rails end, the near wall runs on unbroken, and nothing stands beyond either
// end of the rails. Withheld before as "the cab end cannot be told" with the box 2 m too long.
// A truck has a cab, and cargo against one end leaves it beyond the other: with nothing cab-like
// beyond the other end, the level roof ending the vehicle is the cab's.
TEST_F(SyntheticBenchmarkTest, AFlushCabWithNothingBeyondTheOtherEndIsTakenForTheCab) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 27)}, 0);
}

// truck_0098 of 200 of development seed 5102: the same, with the gap behind the headboard open
// to the scanner for 0.35 m: the roof starts 0.5 m past the headboard, whose top closes a window
// of its own in front of the gap; the front is there, not where the roof begins (0.5 m long).
TEST_F(SyntheticBenchmarkTest, AFlushCabsHeadboardIsFoundInFrontOfAnOpenGap) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 98)}, 0);
}

// truck_0115 of 200 of development seed 5101: cargo standing over the rails against a 3 cm fence
// rose over the rail as a cab's wall would, so the rail walk ended there and the box was 2.7 m
// long ("no truck compartment"). Past cargo the rail resumes at its side and height and runs on
// farther than a cab is long; past a cab the vehicle has ended.
TEST_F(SyntheticBenchmarkTest, CargoStandingOverTheRailsAgainstAThinFenceDoesNotEndTheRail) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 115)}, 0);
}

// truck_0012 of 200 of seed 7115 (held out until session 19, now development): the same with the
// cargo 4.5 m before the headboard of a 10.5 m truck, handed on at 0.9, 63 % off.
TEST_F(SyntheticBenchmarkTest, CargoOverTheRailsHalfWayAlongIsNotTheCab) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Standard, 7115, 12);
    EXPECT_FALSE(truck.falseLocalisation()) << truck.reason;
    EXPECT_TRUE(truck.located) << truck.reason;
}

// truck_0031 of 200 of development seed 5101: the shadow of cargo taller than the fences breaks
// the far rail for more than the 1.5 m bridged beside an open top; the rail resumes and runs on
// farther than any cab, so the compartment goes on (withheld before, with the rails disagreeing).
TEST_F(SyntheticBenchmarkTest, ARailThatResumesPastAGapForLongerThanACabGoesOn) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 31)}, 0);
}

// truck_0088 of 200 of seed 7115 (held out until session 19): cargo 0.33 m over the fences 3.5 m
// along an 8.5 m truck closes the top like a headboard, and its shadow hides the rest; the rails
// break off there and, seen sparsely, go on 1.6-2.7 m past it beside a top with nothing in it.
// The box ended at the cargo, at 0.6, 58 % off. A headboard ends the rails; a flush cab's roof
// edges go on too, but its roof shows between them.
TEST_F(SyntheticBenchmarkTest, AClosingWithTheRailsGoingOnPastItBesideNothingIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Standard, 7115, 88), "with a rail's points going on");
}

// truck_0102 of 200 of development seed 5101: cargo against the rear gate has a level top
// 8 cm over the fences, 1.4 m deep, with another item in front of it whose top closes a window
// like a headboard's: taken for a cab as high as the fences, it moved the rear 1.85 m in (false
// at 0.6). The near fence runs on unbroken beside it; between a headboard and a cab it breaks.
TEST_F(SyntheticBenchmarkTest, ALevelCargoTopAgainstTheGateIsNotTakenForACabRoof) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 102)}, 0);
}

// truck_0023 of 200 of development seed 5102: the top closes at cargo 5.4 m before the far end
// of a 12 m truck, where the rails are seen sparsely; one rail runs on 5.4 m past it, and a plane
// on the cargo's face made it the front end at 1.0 (27 % off). Along a cab as high as the fences
// a rail runs on past the headboard by a cab's length at most.
TEST_F(SyntheticBenchmarkTest, AnEndFaceWithARailRunningOnFartherThanACabIsLongIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Standard, 5102, 23), "with a top rail running on 5.4 m past it");
}

// truck_0028 of 200 of development seed 5101: the near rail runs on 1-2 m past the headboard
// along a cab as high as the fences, so the front where the top closes was withheld at 0.4 ("with
// a rail running on past it"), 0.5 % off. The near wall runs unbroken up to the headboard and
// breaks at the cab's gap just past it: the fence ends there, and the rail runs on along the cab.
TEST_F(SyntheticBenchmarkTest, AClosingWhereTheNearWallEndsIsTheEndThoughARailRunsOnAlongTheCab) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 28)}, 0);
}

// truck_0175 of 200 of development seed 5102: a small truck on a 1.6 deg slope with a cab as high
// and as wide as the fences. Fitted along the slope, the top closed on the cab's roof 0.76 m past
// the headboard, where the cab's wall ends; fitted level, the box was 1 % off. Both fits would
// be handed on at 0.6, and the one along the slope was (16 % off). Two boxes of one vehicle that
// disagree cannot both be right.
TEST_F(SyntheticBenchmarkTest, TwoFitsThatWouldBothBeHandedOnButDisagreeAreWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Standard, 5102, 175),
                      "the fit along the vehicle's slope and the level fit disagree");
}

// truck_0012 of 200 of development seed 5101, without its end faces: the far rail's points stop
// 4.9 m short of the rear, so the rails disagree and the rear was withheld at 0.4 though it was
// right. The near side wall runs on unbroken past the shorter rail's end and ends where the
// longer rail ends; with the cab seen beyond the front, that end is the rear's (at the front a
// cab as wide as the fences can carry the wall on).
TEST_F(SyntheticBenchmarkTest, ARearWhereTheNearWallEndsWithTheLongerRailIsHandedOnOnceTheCabIsSeen) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::NoEnds, 5101, 12)}, 0);
}

// truck_0077 of 200 of development seed 5101, without its end faces: a cab 1.3 m taller than the
// fences, its roof seen sparsely from the far end of the bay, closes the top only gradually,
// and the first window covered enough lay 0.93 m into the cab (handed on at 0.63, 15 % off once
// the rear was confirmed by the wall). A headboard closes the top within a window or two.
TEST_F(SyntheticBenchmarkTest, AClosingThatBuildsUpGraduallyIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::NoEnds, 5101, 77), "gradually over");
}

// truck_0125 of 200 of development seed 5101, vans: a 3.9 m van with a vehicle parked between it
// and the scanner, 0.8 m out, standing over the van's wall. The wall's lowest covered band was
// where it came into sight over the neighbour, 0.6 m above the body's bottom, and the result
// was handed on at 0.7, 10 % off.
TEST_F(SyntheticBenchmarkTest, AVanWallsLowerEdgeBehindAVehicleBesideIsNotTakenForTheBottom) {
    expectWithheldFor(developmentTruck(ScanVariant::Box, 5101, 125), "may hide the wall's lower part");
}

// truck_0170 of 200 of development seed 5101, without its end faces: the thinned cloud leaves too
// few points at the rails' height to follow them, so the ends came from where the lines end,
// which ran 0.8 m on along the cab, and the result said "where both top rails end" at 0.7
// (17 % off). A line's extent is the weakest end there is, and the result now says that it
// rests on one.
// Since the top rails check the levelling, 5101/0170 (level, its lines reading +2.5 deg) is
// fitted in the world frame, where its rail ends disagree by 1.2 m: still withheld. truck_0150
// of the same seed with its end faces (level, its lines -0.4 deg) was handed on within 5 % by
// the fit along that slope; in the world frame the rails' points are too few to follow and
// both ends rest on the lines' extent.
TEST_F(SyntheticBenchmarkTest, EndsFromLinesAloneAreNamedSoAndWithheld) {
    const TruckEvaluation noEnds = developmentTruck(ScanVariant::NoEnds, 5101, 170);
    EXPECT_FALSE(noEnds.located) << noEnds.reason;
    EXPECT_FALSE(noEnds.falseLocalisation()) << noEnds.reason;
    expectWithheldFor(developmentTruck(ScanVariant::Standard, 5101, 150), "where the top edges' lines end");
}

// truck_0163 of 200 of development seed 5102 (a headboard 0.24 m over slatted fences, a cab
// beyond it) and truck_0192 of seed 5101 (a headboard 0.47 m over the fences): the far rail's
// points were searched a metre past the near rail's ends, and the headboard and the cab there
// counted as something rising over the far rail, as a neighbour's wall would along its whole
// length. The far rail was not taken and the trucks were refused ("no pair of top edges").
TEST_F(SyntheticBenchmarkTest, AHeadboardBeyondTheNearRailsEndDoesNotHideTheFarRail) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5102, 163)}, 0);
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 5101, 192)}, 0);
}

// truck_0038 of 200 of development seed 5101: a 3.9 m van whose roof is out of sight, the scanner
// almost in line with its rear face. The face's points come in one column per scan line, 0.2 m
// apart near the wall and 0.5 m at the far side; the width stopped at the first gap over 0.3 m,
// 1.62 m of 2.44, and the van was handed on at 0.7, 10.4 % off. Gaps that grow steadily are
// scan lines, not a break.
TEST_F(SyntheticBenchmarkTest, AnEndFaceSeenEdgeOnGivesTheVansWholeWidth) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Box, 5101, 38)}, 0);
}

// truck_0182 of 200 of development seed 5102: a cab 0.23 m behind a headboard as high as the
// fences. From beside, the cab's back wall shows through the side of the gap and forms a plane
// where the headboard, seen more sparsely, forms none; the front went to that plane, 0.26 m into
// the gap (independent scene 000 the same, 5.0 % off). The fences end at the headboard: a plane
// beyond where the rails end, with a face standing inside it across an empty gap, is not the end.
TEST_F(SyntheticBenchmarkTest, ACabsBackWallSeenThroughItsGapIsNotTheFront) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Standard, 5102, 182);
    expectLocatedWithinFivePercent({truck}, 0);
    EXPECT_LT(truck.score.labelledError, 2.0) << truck.id;
}

// truck_0005 of 200 of development seed 5101: a van with its roof above the scanner, seen from
// beside between its ends, so that no end face is in sight. It was refused ("no end face shows
// its width"), as were 40 % of the development vans. The cab beyond the wall's end tells the side
// the body lies on; the far side comes from a typical body's width for its length.
TEST_F(SyntheticBenchmarkTest, AVanWithNoEndFaceInSightTakesATypicalWidthOnTheCabsSide) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Box, 5101, 5);
    expectLocatedWithinFivePercent({truck}, 0);
    // A prior is not a seen face: the confidence stays at the prior's support.
    EXPECT_LE(truck.confidence, 0.6 + 1e-9) << truck.id;
}

// truck_0152 of 200 of seed 7115 (development since session 19): a flatbed with a vehicle
// parked beside it. The neighbour's wall, its ends out of sight, with the flatbed's cab beyond
// one end, would pass for a van taking the typical width; but that cab stands a gap away from
// the wall's line, as no van's own cab does.
TEST_F(SyntheticBenchmarkTest, ANeighboursWallWithAFlatbedsCabBeyondItIsNoVan) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Flatbed, 7115, 152);
    EXPECT_FALSE(truck.located) << truck.reason;
    EXPECT_FALSE(truck.uncertain) << truck.reason;
}

// truck_0105 of 200 of wide seed 7116 (held out until its first read in session 20): a vehicle
// parked beside a van, mostly outside the parking area, hides the lower 0.7 m of the van's near
// wall along all of it; the wall's lowest edge, 1.69 m up, was taken for the bottom and the van
// handed on at 0.6, 10.0 % off. No box body's floor stands that high, and nothing of the van
// (a wheel, a step) is seen under that edge.
TEST_F(SyntheticBenchmarkTest, AVanWallsLowerEdgeHighUpWithNothingUnderItIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Box, 7116, 105), "nothing of the vehicle seen under it");
}

// truck_0132 of 200 of wide seed 7117 (held out until session 21): a slatted fence truck with
// no rear gate and six cargo items, one of them 0.22 m taller than the fences across the width,
// 1.0 m in from the open rear. The top closes there, and the cargo's face toward the scanner was
// taken for the rear end: the box 2.2 m short, front and rear swapped, 183 % off at confidence
// 0.9. The floor shows on past the cargo, between the slats, along the rail that runs on.
TEST_F(SyntheticBenchmarkTest, CargoTallerThanTheFencesWithTheFloorSeenBeyondItIsNotTheEnd) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::Standard, 7117, 132)}, 0);
}

// truck_0001 of 200 of wide seed 7117 (held out until session 21): a vehicle parked between
// the scanner and a 11.4 m van hides the lower 0.7-0.9 m of the van's near wall along most of
// it; the line where the wall comes into sight over it was taken for the bottom and the van
// handed on at confidence 0.99, 12.5 % off. From the scanner's place (the truth's, as the site
// gives it in the product) the neighbour's shadow on the wall ends at that edge.
TEST_F(SyntheticBenchmarkTest, AVanWallsLowerEdgeAtANeighboursShadowLineIsWithheld) {
    expectWithheldFor(developmentTruck(ScanVariant::Box, 7117, 1), "the shadow of something beside the wall ends at that edge");
}

// truck_0122 of 200 of wide seed 7116: a vehicle 2.7 m tall stands beside the front half of a
// van and hides its wall up to 2.45 m there; the rear half is seen down to the wheels. Judged
// from the points alone, something standing higher than the wall's lowest edge may hide the
// wall's lower part, and the van was withheld. From the scanner's place, that shadow falls along
// more than half the body and nowhere ends at the edge: the edge is seen, and is the bottom.
TEST_F(SyntheticBenchmarkTest, AShadowThatNowhereEndsAtAVansLowerEdgeLeavesItTheBottom) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Box, 7116, 122);
    expectLocatedWithinFivePercent({truck}, 0);
}

// truck_0181 of 200 of wide seed 7117 (held out until session 21): a small slatted truck with
// three cargo items and no rear gate. Its floor plane was taken for a cargo top, and a level band
// 0.56 m lower, well inside the box, for the floor between the cargo: the chassis under the
// deck, which the scanner beside the truck sees below the deck's edge. Handed on at 0.7, 10.6 %
// off. Seen from the scanner's place, the rays to that band pass under the deck.
TEST_F(SyntheticBenchmarkTest, TheChassisSeenUnderTheDecksEdgeIsNotTheFloorBetweenCargo) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Standard, 7117, 181);
    expectLocatedWithinFivePercent({truck}, 0);
}

// truck_0108 of 200 of wide development seed 5101 (no end faces): a few points at the floor's
// height beyond the front, a cell or two wide (the cab's walls there), set the floor's reach,
// and the front was moved out to it by 0.97 m: handed on at 0.7, 13.8 % off. A floor's row
// spreads across the body. (Held-out 7117: a person standing at a truck's rear corner made its
// rear 0.5 m too long the same way, and a no-ends truck's front 0.6 m.)
TEST_F(SyntheticBenchmarkTest, AFewPointsAtTheFloorsHeightBeyondAnEndAreNoFloor) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::NoEnds, 5101, 108)}, 0);
}

// truck_0012 of 200 of wide seed 7118 (read once as held out, development since): a level truck
// seen from 12 m behind its rear, whose near wall's lower edge (-0.65 deg, the longest line)
// and top rail (+0.36 deg) disagree. Levelled by the lines' -0.65 deg, the fit lost the rails'
// points 3 m before the front and took the body's own front for a cab: handed on at 0.6, 32 %
// off. In that frame the rails slope by -0.8 deg; a body's rails lie level in its own frame, so
// they level it instead (+0.1 deg in all: level), and the world fit, which cannot tell the cab
// end, is withheld. truck_0099 of wide 5102 (no end faces) is the same, and right.
TEST_F(SyntheticBenchmarkTest, ALevelTruckIsNotTiltedByTheSlopeOfAWallsLowerEdge) {
    const TruckEvaluation truck = developmentTruck(ScanVariant::Standard, 7118, 12);
    EXPECT_FALSE(truck.falseLocalisation()) << truck.reason;
    EXPECT_FALSE(truck.located) << truck.reason;
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::NoEnds, 5102, 99)}, 0);
}

// truck_0123 of 200 of wide seed 7115 (no end faces): a truck pitched by 1.9 deg whose lines
// read 1.3 deg; levelled by them its rails still sloped by 0.5 deg, the cab beyond its end was
// not found and the result was withheld. Levelled by the lines' slope plus the rails' (1.8 deg)
// it is handed on within 5 %.
TEST_F(SyntheticBenchmarkTest, TheTopRailsCorrectAPitchTheLinesMisread) {
    expectLocatedWithinFivePercent({developmentTruck(ScanVariant::NoEnds, 7115, 123)}, 0);
}

TEST_F(SyntheticBenchmarkTest, ACorruptTruthFileIsNamed) {
    std::filesystem::create_directories(folder_);
    std::ofstream(folder_ / "truck_0000.json") << R"({"size_class": "huge"})";
    try {
        readDataset(folder_);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("truck_0000.json: field 'size_class'"), std::string::npos);
    }
}

}  // namespace
}  // namespace wltcl::core
