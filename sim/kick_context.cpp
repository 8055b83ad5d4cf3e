#include "sim/kick_context.h"

#include <cstdint>

#include "core/byte_codec.h"
#include "core/work_pool.h"
#include "sim/scenarios.h"

namespace sim {

KickContext::KickContext(const KickContextOptions& options) : options_(options) {
  const int robots = options.goalie == GoalieMode::kNone ? 1 : 2;
  world_ = MakeDefaultWorld(robots, options.physics, options.ball);
  setup_.skill = std::make_shared<const SkillPlayer>(ResolveSkill(options.skill, world_->Model()));
  setup_.goalie_mode = options.goalie;
  setup_.latency_cycles = options.latency_cycles;
  if (options.goalie != GoalieMode::kNone) setup_.goalie_skills = LoadGoalieSkills(world_->Model());
  initial_ = world_->Save();
  if (options.wind_up_cache) {
    setup_.wind_up = BuildWindUpCache(*world_, setup_);
    world_->Restore(initial_);
    if (options.goalie != GoalieMode::kNone && options.goalie_settle_cache) {
      setup_.goalie_settle = BuildGoalieSettleCache(*world_, setup_);
      world_->Restore(initial_);
    }
  }
}

KickOutcome KickContext::Run(const KickScenario& scenario) {
  world_->Restore(initial_);
  return RunKickEpisode(*world_, setup_, scenario);
}

std::string EncodeOutcome(const KickOutcome& o) {
  core::ByteWriter out;
  out.Put(static_cast<int>(o.terminal));
  for (int i = 0; i < 3; ++i) out.Put(o.ball_start[i]);
  for (int i = 0; i < 3; ++i) out.Put(o.ball_final[i]);
  out.Put(o.kick_range_m);
  out.Put(o.kick_offset_m);
  out.Put(static_cast<char>(o.touched));
  out.Put(static_cast<char>(o.fell));
  out.Put(static_cast<char>(o.goalie_touched));
  out.Put(static_cast<char>(o.goalie_dived));
  out.Put(o.time_to_contact_s);
  out.Put(o.max_ball_height_m);
  out.Put(o.cycles);
  out.Put(o.wind_up_resume_cycle);
  out.Put(static_cast<char>(o.goalie_settle_cached));
  out.Put(o.stand.p_W.x());
  out.Put(o.stand.p_W.y());
  out.Put(o.stand.heading_rad);
  out.Put(static_cast<char>(o.ball_moved));
  out.Put(o.ball_moved_s);
  for (int i = 0; i < 3; ++i) out.Put(o.launch_velocity_W[i]);
  return out.Release();
}

KickOutcome DecodeOutcome(const std::string& s) {
  KickOutcome o;
  core::ByteReader in(s, "kick outcome record");
  o.terminal = static_cast<KickTerminal>(in.Get<int>());
  for (int i = 0; i < 3; ++i) o.ball_start[i] = in.Get<double>();
  for (int i = 0; i < 3; ++i) o.ball_final[i] = in.Get<double>();
  o.kick_range_m = in.Get<double>();
  o.kick_offset_m = in.Get<double>();
  o.touched = in.Get<char>();
  o.fell = in.Get<char>();
  o.goalie_touched = in.Get<char>();
  o.goalie_dived = in.Get<char>();
  o.time_to_contact_s = in.Get<double>();
  o.max_ball_height_m = in.Get<double>();
  o.cycles = in.Get<std::int64_t>();
  o.wind_up_resume_cycle = in.Get<int>();
  o.goalie_settle_cached = in.Get<char>();
  o.stand.p_W.x() = in.Get<double>();
  o.stand.p_W.y() = in.Get<double>();
  o.stand.heading_rad = in.Get<double>();
  o.ball_moved = in.Get<char>();
  o.ball_moved_s = in.Get<double>();
  for (int i = 0; i < 3; ++i) o.launch_velocity_W[i] = in.Get<double>();
  return o;
}

std::vector<KickOutcome> RunKicks(KickContext& context, const std::vector<KickScenario>& scenarios,
                                  int jobs) {
  core::PoolOptions opts;
  opts.jobs = jobs;
  const auto bytes = core::RunUnits(
      static_cast<int>(scenarios.size()),
      [&](int unit) { return EncodeOutcome(context.Run(scenarios[unit])); }, opts);
  std::vector<KickOutcome> outcomes;
  outcomes.reserve(bytes.size());
  for (const auto& b : bytes) outcomes.push_back(DecodeOutcome(b));
  return outcomes;
}

}  // namespace sim
