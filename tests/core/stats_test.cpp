#include "core/stats.h"

#include <cmath>

#include <gtest/gtest.h>

namespace core {
namespace {

TEST(StatsTest, KnownSample) {
  const Summary s = Summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  // sum of squared deviations 32, n - 1 = 7
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(StatsTest, EmptyAndSingle) {
  const Summary e = Summarize({});
  EXPECT_EQ(e.n, 0);
  EXPECT_TRUE(std::isnan(e.mean));
  EXPECT_TRUE(std::isnan(e.sd));
  EXPECT_TRUE(std::isnan(e.min));
  EXPECT_TRUE(std::isnan(e.max));

  const Summary one = Summarize({3.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_EQ(one.min, 3.5);
  EXPECT_EQ(one.max, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));
}

TEST(StatsTest, Json) {
  const nlohmann::json j = Summarize({1.0, 3.0});
  EXPECT_EQ(j.size(), 4u);
  EXPECT_DOUBLE_EQ(j.at("mean").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j.at("sd").get<double>(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(j.at("min").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("max").get<double>(), 3.0);

  const nlohmann::json single = SummaryToJson(Summarize({1.0}));
  EXPECT_TRUE(single.at("sd").is_null());
  EXPECT_DOUBLE_EQ(single.at("mean").get<double>(), 1.0);
  const nlohmann::json empty = SummaryToJson(Summarize({}));
  EXPECT_TRUE(empty.at("mean").is_null());
  EXPECT_TRUE(empty.at("max").is_null());
}

TEST(StatsTest, WilsonIntervalOfASuccessRate) {
  const RateInterval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.high, 0.7634, 1e-4);
  const RateInterval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  const RateInterval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.7225, 1e-4);
  EXPECT_EQ(all.high, 1.0);
  const RateInterval unknown = WilsonInterval(0, 0);
  EXPECT_EQ(unknown.low, 0.0);
  EXPECT_EQ(unknown.high, 1.0);
  EXPECT_LT(WilsonInterval(50, 100).high - WilsonInterval(50, 100).low, half.high - half.low);
}

}  // namespace
}  // namespace core
