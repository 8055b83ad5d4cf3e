#pragma once
// The seed paper's Table III protocol in physics (§III): per point, the successful parameter sets
// (angles that score in every one of set_kicks kicks), then the learned greedy policy and the
// hand-coded kick in kick chains from the same random starts; optionally the best fixed angle's
// rate (angle_bound.h). The result is a struct; the report table and its Markdown are written
// from it.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/stats.h"
#include "learning/protocols/angle_bound.h"
#include "learning/protocols/chains.h"
#include "learning/protocols/kick_mdp.h"
#include "learning/protocols/table3_points.h"
#include "learning/q_table.h"

namespace protocols {

struct Table3Options {
  std::vector<TablePoint> points = Table3Points();
  int set_kicks = 10;          // test kicks per parameter set
  int test_kicks = 100;        // chains for the success rates
  int max_kicks = 10;          // kicks per chain
  int angle_bound_kicks = 0;   // > 0: also the best fixed angle's single-kick rate
  int bound_stride = 4;        // every 4th action: 2° apart
  std::uint64_t seed = 1;
  int jobs = 0;
  bool progress = false;       // a progress line per point on stderr
  // called with the first `chains_to_show` learned chains of every point (start, aim, the seed of
  // each kick: the same kicks the protocol ran), e.g. to record them as a monitor log
  int chains_to_show = 0;
  std::function<void(double x, double y, const AimFn& aim, int max_kicks,
                     const std::function<std::uint64_t(int kick)>& seed_of_kick)>
      show_chain;
};

struct Table3Entry {
  TablePoint point;
  int block = 0;
  double centre_x = 0, centre_y = 0;
  int successful_parameter_sets = 0;
  double learned_success_rate = 0;    // percent
  double handcoded_success_rate = 0;  // percent
  core::RateInterval learned_interval, handcoded_interval;  // 95 % Wilson, as fractions
  int learned_kicks_total = 0;
  int parameter_set_kicks_total = 0;
  bool has_bound = false;
  AngleBound bound;
};

struct Table3Report {
  Table3Options options;
  std::string goalie;  // the goalie it was evaluated against
  std::vector<Table3Entry> entries;
};

// `points` (a "X,Y[;X,Y...]" spec) as Table III points; empty: all 14. InputError unless each
// is a Table III point
std::vector<TablePoint> SelectTable3Points(const std::string& spec, const learning::FieldGrid& grid,
                                          const std::string& what);

// the greedy policy `table` from the mdp's stand against the context's goalie
Table3Report RunTable3(KickMdp& mdp, const learning::QTable& table, const learning::KickActions& actions,
                       const Table3Options& options);

// the report table's configuration: the kick context's (table_header.h ContextConfig), the
// policy evaluated and the protocol's counts
nlohmann::json Table3Config(nlohmann::json context_config, const std::string& policy_path,
                            const std::string& policy_fingerprint, const Table3Options& options);
// the report table's payload: {"goalie", "rates_unit", "points": [...]}
nlohmann::json Table3Payload(const Table3Report& report);
// the Markdown table beside the paper's numbers; `command_line` names how it was made
std::string Table3Markdown(const Table3Report& report, const std::string& command_line);

}  // namespace protocols
