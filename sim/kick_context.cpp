#include "sim/kick_context.h"

#include <cstring>
#include <stdexcept>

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

namespace {
template <typename T>
void Put(std::string* s, const T& v) {
  s->append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
T Get(const std::string& s, std::size_t* at) {
  if (*at + sizeof(T) > s.size()) throw std::runtime_error("kick outcome record is truncated");
  T v;
  std::memcpy(&v, s.data() + *at, sizeof v);
  *at += sizeof v;
  return v;
}
}  // namespace

std::string EncodeOutcome(const KickOutcome& o) {
  std::string s;
  Put(&s, static_cast<int>(o.terminal));
  for (int i = 0; i < 3; ++i) Put(&s, o.ball_start[i]);
  for (int i = 0; i < 3; ++i) Put(&s, o.ball_final[i]);
  Put(&s, o.kick_range_m);
  Put(&s, o.kick_offset_m);
  Put(&s, static_cast<char>(o.touched));
  Put(&s, static_cast<char>(o.fell));
  Put(&s, static_cast<char>(o.goalie_touched));
  Put(&s, static_cast<char>(o.goalie_dived));
  Put(&s, o.time_to_contact_s);
  Put(&s, o.max_ball_height_m);
  Put(&s, o.cycles);
  Put(&s, o.wind_up_resume_cycle);
  Put(&s, static_cast<char>(o.goalie_settle_cached));
  Put(&s, o.stand.p_W.x());
  Put(&s, o.stand.p_W.y());
  Put(&s, o.stand.heading_rad);
  Put(&s, static_cast<char>(o.ball_moved));
  Put(&s, o.ball_moved_s);
  for (int i = 0; i < 3; ++i) Put(&s, o.launch_velocity_W[i]);
  return s;
}

KickOutcome DecodeOutcome(const std::string& s) {
  KickOutcome o;
  std::size_t at = 0;
  o.terminal = static_cast<KickTerminal>(Get<int>(s, &at));
  for (int i = 0; i < 3; ++i) o.ball_start[i] = Get<double>(s, &at);
  for (int i = 0; i < 3; ++i) o.ball_final[i] = Get<double>(s, &at);
  o.kick_range_m = Get<double>(s, &at);
  o.kick_offset_m = Get<double>(s, &at);
  o.touched = Get<char>(s, &at);
  o.fell = Get<char>(s, &at);
  o.goalie_touched = Get<char>(s, &at);
  o.goalie_dived = Get<char>(s, &at);
  o.time_to_contact_s = Get<double>(s, &at);
  o.max_ball_height_m = Get<double>(s, &at);
  o.cycles = Get<std::int64_t>(s, &at);
  o.wind_up_resume_cycle = Get<int>(s, &at);
  o.goalie_settle_cached = Get<char>(s, &at);
  o.stand.p_W.x() = Get<double>(s, &at);
  o.stand.p_W.y() = Get<double>(s, &at);
  o.stand.heading_rad = Get<double>(s, &at);
  o.ball_moved = Get<char>(s, &at);
  o.ball_moved_s = Get<double>(s, &at);
  for (int i = 0; i < 3; ++i) o.launch_velocity_W[i] = Get<double>(s, &at);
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
