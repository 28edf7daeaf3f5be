#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "wltcl/core/common/point_array.h"

namespace wltcl::core {
namespace {

TEST(PointArrayTest, LargeArraysStartOnAHugePageAndKeepWhatIsWritten) {
    PointArray<std::uint32_t> table(3'000'000);  // 12 MB, like a 90 k-point neighbour table
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(table.data()) % (std::size_t{2} << 20), 0u);
    std::iota(table.begin(), table.end(), 7u);
    EXPECT_EQ(table[2'999'999], 3'000'006u);
    table.resize(4'000'000);  // grows into a new block, the values move with it
    EXPECT_EQ(table[1'234'567], 1'234'574u);
}

TEST(PointArrayTest, SmallAndMediumArraysBehaveLikeVectors) {
    for (const std::size_t count : {std::size_t{10}, std::size_t{100'000}}) {
        PointArray<float> values(count, 2.5f);  // an explicit value is still written
        EXPECT_EQ(values.front(), 2.5f);
        EXPECT_EQ(values.back(), 2.5f);
        values.push_back(1.0f);
        EXPECT_EQ(values.size(), count + 1);
        PointArray<float> copy = values;
        EXPECT_EQ(copy, values);
    }
}

}  // namespace
}  // namespace wltcl::core
