// Commissioning with real, sparse boards (issue 13): the reflector fit on simulated sites of the
// wide bay, scored against where the boards truly lie.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/evaluation/site_evaluation.h"
#include "wltcl/core/world_frame/reflector_fit.h"
#include "wltcl/core/world_frame/site_setup.h"

namespace wltcl::core {
namespace {

// Test seeds of their own: development used 1-40, the held-out benchmark 9001 on.
constexpr std::uint64_t kFirstSeed = 601;

TEST(BoardFitTest, EverySiteIsBuiltAndEveryBoardIsWithinTargetAndItsSigma) {
    SiteEvaluationSettings settings;
    settings.survey.strayShare = 0.3;
    std::vector<SiteEvaluation> sites;
    for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + 12; ++seed) sites.push_back(evaluateSite(seed, settings));
    std::size_t sparse = 0, strays = 0;
    for (const auto& site : sites) {
        EXPECT_TRUE(site.built) << "site " << site.seed << ": " << site.refusal;
        for (std::size_t i = 0; i < 4; ++i) {
            const BoardEvaluation& board = site.boards[i];
            const std::string where = "site " + std::to_string(site.seed) + " P" + std::to_string(i + 1) + " (" +
                                      std::to_string(board.points) + " points)";
            if (!board.fitted) continue;
            EXPECT_LE(board.error, 3.0 * board.sigma) << where << ": sigma " << board.sigma * 1000 << " mm";
            // A board of a dozen points two scan rows apart cannot always be placed within 2 cm;
            // then it must say so.
            if (board.points >= 30 || !board.warned) {
                EXPECT_TRUE(boardWithinTarget(board)) << where << ": " << board.error * 1000 << " mm off";
            }
            sparse += board.points < 100;
            strays += board.strayPoints >= 5;
            if (board.strayPoints >= 5) {
                EXPECT_TRUE(board.warned) << where << ": " << board.strayPoints << " stray bright points went unmentioned";
            }
        }
    }
    // The sample holds what the issue is about: sparse far boards and stray reflectors.
    EXPECT_GE(sparse, 5u);
    EXPECT_GE(strays, 5u);
}

TEST(BoardFitTest, AFarBoardWithFewPointsIsFittedAndSaysHowUncertainItIs) {
    // Site 603's boards include ones of 10-30 points, which the old fit refused outright ("only 26
    // bright points, at least 30 needed", or "26 of 26 within 3 cm do not lie on a plane").
    for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + 12; ++seed) {
        const SiteSurvey survey = makeSiteSurvey(seed);
        for (std::size_t i = 0; i < 4; ++i) {
            ReflectorFitSettings settings;
            settings.nominalRadius = survey.yard.reflectorRadius;
            const ReflectorFit fit = fitReflector(survey.cloud, survey.boxes[i], settings, "P" + std::to_string(i + 1));
            if (fit.pointCount >= 30) continue;
            const double error = (fit.centre - survey.trueCentres[i]).norm();
            std::cout << "site " << seed << " P" << i + 1 << ": " << fit.pointCount << " points, " << error * 1000
                      << " mm off, sigma " << fit.uncertainty * 1000 << " mm\n";
            EXPECT_LE(error, std::max(0.02, 0.5 * fit.spacing));
            EXPECT_LE(error, 3.0 * fit.uncertainty);
            if (fit.uncertainty > settings.warnedUncertainty) {
                ASSERT_FALSE(fit.warnings.empty());
                EXPECT_NE(fit.warnings.back().find("sweep the board in detail"), std::string::npos) << fit.warnings.back();
            }
            return;
        }
    }
    FAIL() << "no board with fewer than 30 points in the test sites";
}

TEST(BoardFitTest, ASignAboveTheGroundBesideTheBoardIsLeftOutWithAWarning) {
    SiteSurvey survey = makeSiteSurvey(kFirstSeed);
    // A reflective sign on a post 0.35 m from P1, as bright as the board and bigger than it seen
    // from the scanner.
    const Eigen::Vector3d board = survey.platformFromWorld.inverse() * survey.trueCentres[0];
    const Eigen::Vector3d away = (board - survey.scanner.position).normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(board + Eigen::Vector3d(-away.y(), away.x(), 0.0) * (survey.yard.reflectorRadius + 0.15) +
                   Eigen::Vector3d(0, 0, 0.3));
    pose.rotate(Eigen::AngleAxisd(std::atan2(away.y(), away.x()), Eigen::Vector3d::UnitZ()));
    TruckScene bay = survey.bay;
    bay.mesh.addBox(pose, {0.01, 0.3, 0.3}, Material::Reflector);
    ScannerSettings fine = survey.scanner;
    fine.thetaStepDegrees = fine.phiStepDegrees = 0.1;
    const Cloud cloud = scanScene(bay, fine, survey.platformFromWorld, 7);
    ReflectorFitSettings settings;
    settings.nominalRadius = survey.yard.reflectorRadius;
    const ReflectorFit fit = fitReflector(cloud, survey.boxes[0], settings, "P1");
    EXPECT_LT((fit.centre - survey.trueCentres[0]).norm(), 0.01);
    ASSERT_FALSE(fit.warnings.empty());
    EXPECT_NE(fit.warnings.front().find("above the ground were left out"), std::string::npos) << fit.warnings.front();
}

// The board of the site nearest the scanner, the densest.
std::size_t nearestBoard(const SiteSurvey& survey) {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (survey.trueCentres[i].norm() < survey.trueCentres[nearest].norm()) nearest = i;
    return nearest;
}

TEST(BoardFitTest, AStripOfTapeBesideTheBoardDoesNotPullTheCentre) {
    SiteSurvey survey = makeSiteSurvey(kFirstSeed + 1);
    const std::size_t i = nearestBoard(survey);
    const Eigen::Vector3d board = survey.platformFromWorld.inverse() * survey.trueCentres[i];
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(board + Eigen::Vector3d(0.0, survey.yard.reflectorRadius + 0.09, -0.001));
    TruckScene bay = survey.bay;
    bay.mesh.addBox(pose, {0.45, 0.05, 0.006}, Material::Reflector);  // tape on the ground
    ScannerSettings fine = survey.scanner;
    fine.thetaStepDegrees = fine.phiStepDegrees = 0.1;
    const Cloud cloud = scanScene(bay, fine, survey.platformFromWorld, 8);
    ReflectorFitSettings settings;
    settings.nominalRadius = survey.yard.reflectorRadius;
    const ReflectorFit fit = fitReflector(cloud, survey.boxes[i], settings, "P" + std::to_string(i + 1));
    EXPECT_LT((fit.centre - survey.trueCentres[i]).norm(), std::max(0.01, 3.0 * fit.uncertainty));
    const bool named = std::any_of(fit.warnings.begin(), fit.warnings.end(), [](const std::string& warning) {
        return warning.find("beyond the board's edge were left out") != std::string::npos;
    });
    EXPECT_TRUE(named);
}

TEST(BoardFitTest, ABoxHoldingOnlyTheEdgeOfAFarBoardIsRefusedWithTheCount) {
    const SiteSurvey survey = makeSiteSurvey(kFirstSeed);
    std::size_t farthest = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (survey.trueCentres[i].norm() > survey.trueCentres[farthest].norm()) farthest = i;
    // The box drawn beside the board, holding its outer 3 cm only.
    SelectionRegion box = survey.boxes[farthest];
    box.low.x() = survey.trueCentres[farthest].x() + survey.yard.reflectorRadius - 0.03;
    box.high.x() = std::max(box.high.x(), box.low.x() + 0.5);
    const std::string name = "P" + std::to_string(farthest + 1);
    try {
        ReflectorFitSettings settings;
        settings.nominalRadius = survey.yard.reflectorRadius;
        fitReflector(survey.cloud, box, settings, name);
        FAIL() << "fitted a board from its edge";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("board " + name + ": only"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("at least 10 needed"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace wltcl::core
