// `kicklab bench render`'s frame rate: the recorded phase-2 episode drawn through the side camera.
#include <gtest/gtest.h>

#include "render/kick_scenes.h"
#include "sim/bench.h"

namespace {

TEST(BenchRender, KickSceneRendersAtAPositiveRate) {
  const sim::BenchEpisode e = sim::RecordBenchEpisode();
  const sim::World& w = e.context->GetWorld();
  EXPECT_GT(render::BenchKickSceneFps(e.outcome, w.Model(), w.Field(), 64, 48, 2), 0);
  sim::KickOutcome unrecorded;
  EXPECT_ANY_THROW(render::BenchKickSceneFps(unrecorded, w.Model(), w.Field(), 64, 48, 2));
}

}  // namespace
