#include "render/policy_chart.h"

#include <algorithm>

#include "render/chart_text.h"
#include "render/charts.h"

namespace render {

PolicyChart RenderPolicyChart(const std::vector<PolicyBlock>& blocks, double q_max,
                              const std::string& goalie, const std::string& learned_vs,
                              const sim::FieldSpec& field, int w, int h) {
  std::vector<PolicyMapBlock> drawn;
  int learned = 0;
  for (const PolicyBlock& b : blocks) {
    if (!b.visited && !b.start) continue;
    PolicyMapBlock m;
    m.x_min = b.x_min, m.x_max = b.x_max, m.y_min = b.y_min, m.y_max = b.y_max;
    m.learned = b.visited;
    if (b.visited) {
      m.angle_rad = b.greedy_angle_rad;
      m.value01 = std::clamp(b.max_q / q_max, 0.0, 1.0);
      ++learned;
    }
    drawn.push_back(m);
  }
  std::string title = "PHASE 2 POLICY, GOALIE " + Upper(goalie);
  if (goalie != learned_vs) title += " (LEARNED VS " + learned_vs + ")";
  title += ": " + std::to_string(learned) + " LEARNED BLOCKS";
  const std::string label = "value (max Q / " + FormatFixed(q_max, 1) + ")";
  return {RenderPolicyMap(drawn, field, title, label, w, h), static_cast<int>(drawn.size()), learned};
}

}  // namespace render
