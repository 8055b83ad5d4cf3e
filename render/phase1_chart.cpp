#include "render/phase1_chart.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/chart_text.h"

namespace render {

Phase1Chart RenderPhase1Chart(const std::vector<Phase1Evaluation>& evaluations, Phase1Bounds box,
                              const Phase1Best& best, int w, int h) {
  std::vector<Phase1Point> points;
  bool best_marked = false;
  int skipped = 0;
  for (const Phase1Evaluation& e : evaluations) {
    if (!std::isfinite(e.fitness)) {
      ++skipped;
      continue;
    }
    box.radius_min = std::min(box.radius_min, e.radius), box.radius_max = std::max(box.radius_max, e.radius);
    box.offset_min = std::min(box.offset_min, e.offset), box.offset_max = std::max(box.offset_max, e.offset);
    Phase1Point p{e.radius, e.offset, e.fitness, e.accepted, false};
    if (!best_marked && e.radius == best.radius && e.offset == best.offset) p.is_best = best_marked = true;
    points.push_back(p);
  }
  // short enough for 640 pixels at the charts' text scale
  const std::string title = "PHASE 1: BEST R " + FormatFixed(best.radius, 3) + " M  O " +
                            FormatFixed(best.offset, 3) + " M  FITNESS " + FormatFixed(best.fitness, 1);
  return {RenderPhase1Map(points, box, w, h, title), skipped};
}

}  // namespace render
