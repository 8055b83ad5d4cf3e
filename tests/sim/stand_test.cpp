// The Nao type 4 beamed and standing still, against the real server's trace
// (tests/data/reference/simspark_nao4_stand.csv, from the shared rcssserver3d 0.7.3 measurements).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenarios.h"

namespace sim {
namespace {

const std::string kReference = std::string(KICKLAB_TEST_DATA) + "/reference/";
constexpr double kSimSparkStandZ = 0.38388;  // settled torso centre height, m
constexpr double kSimSparkLowZ = 0.37648;    // bottom of the landing, m

// torso_z_m per row; rows 0-1 are before the beam lands, row 2 is the first step after it
std::vector<double> ReadStandZ() {
  std::ifstream in(kReference + "simspark_nao4_stand.csv");
  EXPECT_TRUE(in) << "cannot open simspark_nao4_stand.csv";
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "cycle,torso_z_m,torso_up_z");
  std::vector<double> z;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cycle, zs;
    std::getline(row, cycle, ',');
    std::getline(row, zs, ',');
    z.push_back(std::stod(zs));
  }
  return z;
}

TEST(StandTest, StandsLikeSimSparkForTenSeconds) {
  auto world = MakeDefaultWorld(1);
  const StandResult r = RunStand(*world, 0, 10.0);
  ASSERT_EQ(r.status, StepStatus::kOk);
  EXPECT_EQ(r.cycles, 500);
  EXPECT_FALSE(r.fell);
  EXPECT_NEAR(r.torso_z_final_m, kSimSparkStandZ, 0.003);
  EXPECT_GT(world->TorsoUp(0).z(), 0.999);  // upright
  // no drift: the torso has not wandered in the plane either
  EXPECT_NEAR(world->TorsoPosition(0).x(), -1.0, 0.01);
  EXPECT_NEAR(world->TorsoPosition(0).y(), 0.0, 0.01);
  std::printf("[ measured ] stand: final torso z %.5f m (SimSpark %.5f), min %.5f, up_z %.6f\n",
              r.torso_z_final_m, kSimSparkStandZ, r.torso_z_min_m, world->TorsoUp(0).z());
}

// the feet carry the weight once landed (SimSpark's force sensors: 45.18 N). Read at 0.36 s: the
// settled robot auto-disables at about 0.4 s, after which it makes no contacts and senses 0 N.
TEST(StandTest, FeetCarryTheWeightOnceLanded) {
  auto world = MakeDefaultWorld(1);
  const StandResult r = RunStand(*world, 0, 0.36);
  ASSERT_EQ(r.status, StepStatus::kOk);
  const auto& model = world->Model();
  double fz = 0;
  for (const char* b : {"lfoot", "rfoot", "ltoe", "rtoe"}) {
    const int body = model.FindBody(b);
    ASSERT_GE(body, 0) << b;
    fz += world->FootForce(0, body).force_W.z();
  }
  std::printf("[ measured ] stand: foot force %.2f N at 0.36 s (SimSpark 45.18 N)\n", fz);
  EXPECT_NEAR(fz, 45.18, 1.0);
}

TEST(StandTest, LandingTraceHasSimSparksShape) {
  const std::vector<double> ref = ReadStandZ();
  ASSERT_GE(ref.size(), 22u);
  auto world = MakeDefaultWorld(1);
  const StandResult r = RunStand(*world, 0, 0.4);
  ASSERT_EQ(r.torso_z.size(), 20u);
  // our cycle k is the reference's row k + 2 (the first row after the beam)
  std::size_t low = 0;
  std::printf("[ measured ] stand trace (ours / SimSpark):");
  for (std::size_t k = 0; k < 20; ++k) {
    if (r.torso_z[k] < r.torso_z[low]) low = k;
    std::printf(" %.5f/%.5f", r.torso_z[k], ref[k + 2]);
    EXPECT_NEAR(r.torso_z[k], ref[k + 2], 0.005) << "cycle " << k;
  }
  std::printf("\n");
  // drops, bottoms out on the third cycle after the beam, then rises monotonically to rest
  EXPECT_NEAR(static_cast<double>(low), 2.0, 1.0);
  EXPECT_NEAR(r.torso_z[low], kSimSparkLowZ, 0.003);
  EXPECT_LT(r.torso_z[0], 0.4);
  for (std::size_t k = low + 1; k < 20; ++k) EXPECT_GE(r.torso_z[k], r.torso_z[k - 1] - 2e-4) << k;
  EXPECT_NEAR(r.torso_z[19], kSimSparkStandZ, 0.003);
}

}  // namespace
}  // namespace sim
