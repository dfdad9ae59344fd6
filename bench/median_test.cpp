#include "bench/median.h"

#include <gtest/gtest.h>

namespace shadecheck::bench {
namespace {

TEST(Median, OddCountsTakeTheMiddleAndEvenCountsTheMeanOfTheTwoMiddleOnes) {
    EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
    EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_EQ(median({7.0}), 7.0);
    EXPECT_EQ(median({1.0, 1e9, 2.0}), 2.0) << "one preempted run does not move it";
}

TEST(Median, QuantilesInterpolateBetweenOrderStatistics) {
    const std::vector<double> v{40.0, 10.0, 30.0, 20.0, 50.0};
    EXPECT_EQ(quantile(v, 0.0), 10.0);
    EXPECT_EQ(quantile(v, 1.0), 50.0);
    EXPECT_EQ(quantile(v, 0.25), 20.0);
    EXPECT_EQ(quantile(v, 0.75), 40.0);
    EXPECT_DOUBLE_EQ(quantile({1.0, 2.0}, 0.25), 1.25);
    EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
    EXPECT_THROW(quantile(v, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace shadecheck::bench
