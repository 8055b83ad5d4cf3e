// The ball's roll against the real server's (tests/data/reference/, copied from the shared reference
// measurements of rcssserver3d 0.7.3).
#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenarios.h"

namespace sim {
namespace {

const std::string kReference = std::string(KICKLAB_TEST_DATA) + "/reference/";
constexpr double kDt = 0.02;

// x of every row of simspark_ball_roll_v*.csv (t_s, x_m, y_m, z_m), one row per 20 ms cycle
std::vector<double> ReadRollX(const std::string& file) {
  std::ifstream in(kReference + file);
  EXPECT_TRUE(in) << "cannot open " << kReference + file;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,x_m,y_m,z_m") << file;
  std::vector<double> x;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, xs;
    std::getline(row, t, ',');
    std::getline(row, xs, ',');
    x.push_back(std::stod(xs));
  }
  return x;
}

BallRollResult Roll(double v0) {
  auto world = MakeDefaultWorld(0);
  // rest at 1 mm/s: the ball then has < 1 mm left to go
  return RunBallRoll(*world, Eigen::Vector2d(0, 0), Eigen::Vector3d(v0, 0, 0), 20.0, 1e-3);
}

void CompareWithReference(double v0, const std::string& file) {
  const std::vector<double> ref = ReadRollX(file);
  ASSERT_GT(ref.size(), 100u);
  const BallRollResult r = Roll(v0);
  ASSERT_EQ(r.status, StepStatus::kOk);
  ASSERT_EQ(r.outcome, BallZone::kInPlay);
  const double ref_rest = ref.back();
  EXPECT_NEAR(r.distance_m, ref_rest, 0.02 * ref_rest) << "v0 " << v0;
  EXPECT_NEAR(r.final_W.y(), 0.0, 1e-9);
  std::printf("[ measured ] v0 %.0f: rest %.4f m (SimSpark %.4f, %+.2f %%) after %.2f s, rolling z %.5f\n",
              v0, r.distance_m, ref_rest, 100 * (r.distance_m / ref_rest - 1), r.time_to_rest_s,
              r.positions[r.positions.size() / 4].z());

  // the first two steps slide (SimSpark: 0.7374·v0·dt, then 0.6985·v0·dt)
  for (std::size_t k = 1; k <= 2; ++k) {
    const double ref_dx = ref[k] - ref[k - 1], dx = r.positions[k].x() - r.positions[k - 1].x();
    std::printf("[ measured ] v0 %.0f: step %zu moves %.4f·v0·dt (SimSpark %.4f)\n", v0, k,
                dx / (v0 * kDt), ref_dx / (v0 * kDt));
    EXPECT_NEAR(dx, ref_dx, 0.05 * ref_dx) << "v0 " << v0 << " step " << k;
  }
  // rolling, the ball sits 1.73 mm into the ground (SimSpark: z = 0.04027)
  EXPECT_NEAR(r.positions[r.positions.size() / 2].z(), 0.04027, 1e-4) << "v0 " << v0;

  // the monitor repeats stale poses once the ball moves < 5 mm per resend: compare speeds up to one
  // second before the first repeated row
  std::size_t stale = ref.size();
  for (std::size_t k = 1; k < ref.size(); ++k) {
    if (ref[k] == ref[k - 1]) { stale = k; break; }
  }
  const std::size_t end = stale - static_cast<std::size_t>(1.0 / kDt);
  ASSERT_GT(end, 20u);
  ASSERT_GT(r.positions.size(), end);
  double worst = 0;
  for (std::size_t k = 3; k < end; ++k) {  // rolling from the third step on
    const double ref_v = (ref[k] - ref[k - 1]) / kDt;
    const double v = (r.positions[k].x() - r.positions[k - 1].x()) / kDt;
    worst = std::max(worst, std::abs(v / ref_v - 1));
    ASSERT_NEAR(v, ref_v, 0.02 * ref_v) << "v0 " << v0 << " step " << k;
  }
  // positions over the whole reference trace, to 2 % of the rest distance
  for (std::size_t k = 0; k < ref.size() && k < r.positions.size(); ++k)
    ASSERT_NEAR(r.positions[k].x(), ref[k], 0.02 * ref_rest) << "v0 " << v0 << " step " << k;
  std::printf("[ measured ] v0 %.0f: worst speed deviation %.2f %% over steps 3..%zu\n", v0,
              100 * worst, end - 1);
}

TEST(BallRollTest, MatchesSimSparkAtOneMetrePerSecond) {
  CompareWithReference(1, "simspark_ball_roll_v1.csv");
}
TEST(BallRollTest, MatchesSimSparkAtThreeMetresPerSecond) {
  CompareWithReference(3, "simspark_ball_roll_v3.csv");
}
TEST(BallRollTest, MatchesSimSparkAtEightMetresPerSecond) {
  CompareWithReference(8, "simspark_ball_roll_v8.csv");
}

// the reference runs' rest-distance law, 0.677·v0, for speeds between the files'
TEST(BallRollTest, RestDistanceIsProportionalToLaunchSpeed) {
  for (double v0 : {0.5, 2.0, 5.0, 12.0}) {
    const BallRollResult r = Roll(v0);
    ASSERT_EQ(r.status, StepStatus::kOk);
    ASSERT_EQ(r.outcome, BallZone::kInPlay) << v0;
    EXPECT_NEAR(r.distance_m, 0.677 * v0, 0.02 * 0.677 * v0) << "v0 " << v0;
    std::printf("[ measured ] v0 %.1f: rest %.4f m = %.4f·v0\n", v0, r.distance_m,
                r.distance_m / v0);
  }
}

}  // namespace
}  // namespace sim
