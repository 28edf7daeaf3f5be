// Results written into the (simulated) PLC's block R over Modbus TCP, as the robot's PLC reads them.
#include <gtest/gtest.h>

#include <thread>

#include "sample_result.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/plc_result_publisher.h"
#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

using testing::sampleResult;

float floatAt(const ResultBlock& block, int address) {
    const auto i = static_cast<std::size_t>(address - kResultBlockAddress);
    return unpackFloat({block[i], block[i + 1]}, WordOrder::HighWordFirst);
}

class PlcResultPublisherTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(plc_.start());
        PlcClient::Settings settings;
        settings.port = plc_.port();
        client_ = std::make_unique<PlcClient>(settings);
        ASSERT_TRUE(client_->connect());
    }
    PlcEmulator plc_;
    std::unique_ptr<PlcClient> client_;
};

TEST_F(PlcResultPublisherTest, CornersArriveInOneBlockWithANewSequence) {
    PlcResultPublisher publisher(*client_);
    ASSERT_TRUE(publisher.begin()) << client_->lastError().message;
    EXPECT_EQ(plc_.resultBlock()[0], 1);
    EXPECT_EQ(plc_.resultBlock()[1], 0) << "invalid until a sweep of this session is located";

    ASSERT_TRUE(publisher.publish(sampleResult(), 42));
    const ResultBlock block = plc_.resultBlock();
    EXPECT_EQ(block[0], 2);
    EXPECT_EQ(block[1], static_cast<std::uint16_t>(ResultStatus::Ok));
    EXPECT_EQ(block[5], 42);
    EXPECT_FLOAT_EQ(floatAt(block, 106), 1000.0f);   // K1.x, mm
    EXPECT_FLOAT_EQ(floatAt(block, 108), -2500.0f);  // K1.y
    EXPECT_FLOAT_EQ(floatAt(block, 106 + 7 * 6 + 4), 2000.0f);  // K8.z
}

TEST_F(PlcResultPublisherTest, APcRestartInvalidatesTheOldCornersAndContinuesTheSequence) {
    {
        PlcResultPublisher before(*client_);
        ASSERT_TRUE(before.begin());
        ASSERT_TRUE(before.publish(sampleResult(), 7));
    }
    PlcResultPublisher after(*client_);
    ASSERT_TRUE(after.begin());
    const ResultBlock block = plc_.resultBlock();
    EXPECT_EQ(block[0], 3) << "a restart must still change RESULT_SEQ";
    EXPECT_EQ(block[1], 0);
    EXPECT_FLOAT_EQ(floatAt(block, 106), 0.0f) << "no old corners left behind";
}

TEST_F(PlcResultPublisherTest, AFailedWriteIsReportedAndKeepsTheSequence) {
    PlcResultPublisher publisher(*client_);
    ASSERT_TRUE(publisher.begin());
    plc_.dropConnection();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(publisher.publish(sampleResult(), 1));
    EXPECT_EQ(client_->lastError().kind, PlcErrorKind::Link);
    EXPECT_EQ(publisher.sequence(), 1);
}

}  // namespace
}  // namespace wltcl::hardware
