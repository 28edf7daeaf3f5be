#include <gtest/gtest.h>

#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

// 123456.0f is 0x47F12000: the vector ../shared/docs/hardware-interface.md checks libmodbus with.
TEST(RegisterCodecTest, FloatHighWordFirstMatchesTheS7Layout) {
    const auto registers = packFloat(123456.0f, WordOrder::HighWordFirst);
    EXPECT_EQ(registers.first, 0x47F1);
    EXPECT_EQ(registers.second, 0x2000);
    EXPECT_FLOAT_EQ(unpackFloat(registers, WordOrder::HighWordFirst), 123456.0f);
}

TEST(RegisterCodecTest, FloatLowWordFirstSwapsTheWords) {
    const auto registers = packFloat(123456.0f, WordOrder::LowWordFirst);
    EXPECT_EQ(registers.first, 0x2000);
    EXPECT_EQ(registers.second, 0x47F1);
    EXPECT_FLOAT_EQ(unpackFloat(registers, WordOrder::LowWordFirst), 123456.0f);
}

TEST(RegisterCodecTest, NegativeTenthMillimetresRoundTripAsInt32) {
    const auto registers = packInt32(-12345678, WordOrder::HighWordFirst);
    EXPECT_EQ(registers.first, 0xFF43);
    EXPECT_EQ(unpackInt32(registers, WordOrder::HighWordFirst), -12345678);
}

}  // namespace
}  // namespace wltcl::hardware
