// The pictures `kicklab render policy|phase1` draw from plain numbers: which blocks and evaluations
// they keep, what they count, and that they are the charts they wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/phase1_chart.h"
#include "render/policy_chart.h"

namespace render {
namespace {

TEST(PolicyChart, DrawsVisitedAndStartBlocksWithValueOverTheLargestReward) {
  std::vector<PolicyBlock> blocks = {{0, 1, 0, 1, true, false, 0.3, 60},
                                     {1, 2, 0, 1, false, true},
                                     {2, 3, 0, 1, false, false},
                                     {3, 4, 0, 1, true, true, -0.2, 500}};
  const PolicyChart chart = RenderPolicyChart(blocks, 120, "diving", "diving", sim::FieldSpec(), 320, 240);
  EXPECT_EQ(chart.drawn_blocks, 3);
  EXPECT_EQ(chart.learned_blocks, 2);
  // the same as the map of those blocks, values 0.5 and (clamped) 1
  std::vector<PolicyMapBlock> drawn = {{0, 1, 0, 1, 0.3, 0.5, true}, {1, 2, 0, 1, 0, 0, false},
                                       {3, 4, 0, 1, -0.2, 1.0, true}};
  const Image map = RenderPolicyMap(drawn, sim::FieldSpec(), "PHASE 2 POLICY, GOALIE DIVING: 2 LEARNED BLOCKS",
                                    "value (max Q / 120.0)", 320, 240);
  EXPECT_EQ(chart.image.rgba, map.rgba);
  // a title naming the goalie it was learned against
  EXPECT_NE(RenderPolicyChart(blocks, 120, "none", "diving", sim::FieldSpec(), 320, 240).image.rgba, map.rgba);
}

TEST(Phase1Chart, SkipsFailedEvaluationsWidensTheBoxAndRingsTheFirstBest) {
  const std::vector<Phase1Evaluation> evaluations = {{0.2, 0.08, 5, true},
                                                     {0.25, 0.09, NAN, false},
                                                     {0.35, 0.08, 9, true},  // outside the box
                                                     {0.35, 0.08, 9, false}};
  const Phase1Chart chart = RenderPhase1Chart(evaluations, Phase1Bounds{}, {0.35, 0.08, 9}, 320, 240);
  EXPECT_EQ(chart.skipped_non_finite, 1);
  const std::vector<Phase1Point> points = {{0.2, 0.08, 5, true, false}, {0.35, 0.08, 9, true, true},
                                           {0.35, 0.08, 9, false, false}};
  const Image map = RenderPhase1Map(points, Phase1Bounds{0.1, 0.35, 0.05, 0.11}, 320, 240,
                                    "PHASE 1: BEST R 0.350 M  O 0.080 M  FITNESS 9.0");
  EXPECT_EQ(chart.image.rgba, map.rgba);
}

}  // namespace
}  // namespace render
