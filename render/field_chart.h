#pragma once
// `kicklab render field`'s picture: RenderFieldMap titled with the evaluation's summary.
#include <string>
#include <vector>

#include "render/charts.h"
#include "render/image.h"
#include "sim/specs.h"

namespace render {

// what the title says of the whole-field evaluation
struct FieldChartSummary {
  std::string goalie;
  std::string grid;  // "COLSxROWS"
  double learned_goal_pct = 0, handcoded_goal_pct = 0;
  int max_kicks = 1;
};

Image RenderFieldChart(const std::vector<FieldMapBlock>& blocks, const std::vector<FieldMapChain>& chains,
                       const FieldChartSummary& summary, const sim::FieldSpec& field, int w, int h);

}  // namespace render
