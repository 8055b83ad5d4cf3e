#include "learning/protocols/table_header.h"

#include "sim/physics_fingerprint.h"

namespace protocols {

learning::TableHeader MakeHeader(learning::TableKind kind, std::uint64_t seed,
                                 const nlohmann::json& config, const sim::KickContext& context,
                                 const std::string& command_line) {
  learning::TableHeader h;
  h.kind = kind;
  h.command_line = command_line;
  h.seed = seed;
  h.config = config;
  h.physics_fingerprint = sim::PhysicsFingerprint(context);
  return h;
}

nlohmann::json ContextConfig(const sim::KickContextOptions& o) {
  return {{"skill", o.skill},
          {"goalie", sim::GoalieModeName(o.goalie)},
          {"latency_cycles", o.latency_cycles},
          {"wind_up_cache", o.wind_up_cache}};
}

sim::KickContextOptions ContextFromConfig(const learning::StrictObject& config) {
  learning::StrictObject c = config;
  sim::KickContextOptions o;
  o.skill = c.String("skill");
  o.goalie = sim::ParseGoalieMode(c.String("goalie"), c.File() + ": field " + c.FieldPath("goalie"));
  o.latency_cycles = static_cast<int>(c.Integer("latency_cycles", 0, 10));
  o.wind_up_cache = c.Has("wind_up_cache") && c.Bool("wind_up_cache");
  return o;
}

}  // namespace protocols
