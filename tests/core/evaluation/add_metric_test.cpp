#include <gtest/gtest.h>

#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/evaluation/evaluation_report.h"

namespace wltcl::core {
namespace {

KeyPointSet truthBox() {
    return {Eigen::Vector3d(6, 2.3, 1.2), Eigen::Vector3d(6, 0, 1.2), Eigen::Vector3d(0, 0, 1.2),
            Eigen::Vector3d(0, 2.3, 1.2), Eigen::Vector3d(6, 2.3, 2.0), Eigen::Vector3d(6, 0, 2.0),
            Eigen::Vector3d(0, 0, 2.0),   Eigen::Vector3d(0, 2.3, 2.0)};
}

TEST(AddMetricTest, PerfectPredictionScoresZeroWhateverItsOrder) {
    KeyPointSet predicted = truthBox();
    std::swap(predicted[0], predicted[6]);  // the locator guessed the other end as front
    std::swap(predicted[1], predicted[7]);
    const AddScore score = scoreKeyPoints(predicted, truthBox(), Eigen::Vector3d::UnitX(), 6, 2.3, 0.8);
    EXPECT_TRUE(score.labelsValid);
    EXPECT_NEAR(score.add, 0.0, 1e-12);
    EXPECT_NEAR(score.size, (6 + 2.3 + 0.8) / 3.0, 1e-12);
    EXPECT_TRUE(score.correctAt(0.05));
}

TEST(AddMetricTest, AShiftedBoxScoresItsShift) {
    KeyPointSet predicted = truthBox();
    for (auto& p : predicted) p += Eigen::Vector3d(0.1, 0, 0);
    const AddScore score = scoreKeyPoints(predicted, truthBox(), Eigen::Vector3d::UnitX(), 6, 2.3, 0.8);
    EXPECT_NEAR(score.add, 0.1, 1e-9);
    const double size = (6 + 2.3 + 0.8) / 3.0;
    EXPECT_NEAR(score.relativeError, 100 * 0.1 / size, 1e-9);
    EXPECT_TRUE(score.correctAt(0.05));   // 0.1 < 0.152
    EXPECT_FALSE(score.correctAt(0.03));  // 0.1 > 0.091
}

TEST(AddMetricTest, CollapsedPredictionHasInvalidLabelsAndIsNeverCorrect) {
    KeyPointSet predicted;
    predicted.fill(Eigen::Vector3d(3, 1, 1.6));
    const AddScore score = scoreKeyPoints(predicted, truthBox(), Eigen::Vector3d::UnitX(), 6, 2.3, 0.8);
    EXPECT_FALSE(score.labelsValid);
    EXPECT_FALSE(score.correctAt(10.0));
}

TEST(EvaluationReportTest, FractionsAreTruncatedAndFailuresCountAsIncorrect) {
    std::vector<TruckEvaluation> trucks(3);
    for (int i = 0; i < 3; ++i) {
        trucks[i].sizeClass = "small";
        trucks[i].located = i < 2;
        trucks[i].score.labelsValid = true;
        trucks[i].score.size = 2.0;
        trucks[i].score.add = i == 0 ? 0.05 : 0.12;
        trucks[i].score.bestAdd = trucks[i].score.add;
        trucks[i].score.relativeError = 100 * trucks[i].score.add / 2.0;
    }
    const auto summary = summarise(trucks);
    const ClassSummary& small = summary.at("small");
    EXPECT_EQ(small.failures, 1u);
    EXPECT_DOUBLE_EQ(small.correct5, 0.33);   // 1 of 3 = 0.333... truncated
    EXPECT_DOUBLE_EQ(small.correct7, 0.66);   // 2 of 3 = 0.666... truncated, not rounded
    EXPECT_DOUBLE_EQ(small.meanError, 4.25);  // of the located ones only
    EXPECT_EQ(summary.at("all").trucks, 3u);
    EXPECT_NE(formatReport(summary).find("| small | 3 | 0.33 | 0.66 | 0.66 | 1 |"), std::string::npos);
}

}  // namespace
}  // namespace wltcl::core
