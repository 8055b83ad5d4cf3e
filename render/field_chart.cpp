#include "render/field_chart.h"

#include "render/chart_text.h"

namespace render {

Image RenderFieldChart(const std::vector<FieldMapBlock>& blocks, const std::vector<FieldMapChain>& chains,
                       const FieldChartSummary& s, const sim::FieldSpec& field, int w, int h) {
  const std::string title = "WHOLE FIELD, GOALIE " + Upper(s.goalie) + ", GRID " + s.grid + ": LEARNED " +
                            FormatFixed(s.learned_goal_pct, 1) + "% VS HAND-CODED " +
                            FormatFixed(s.handcoded_goal_pct, 1) + "% WITHIN " +
                            std::to_string(s.max_kicks) + " KICKS";
  return RenderFieldMap(blocks, chains, field, title, s.max_kicks, w, h);
}

}  // namespace render
