#pragma once
// `kicklab render phase1`'s picture: a phase-1 search's evaluations, in plain numbers (render knows
// no learner), drawn as RenderPhase1Map with the best stand in the title.
#include <vector>

#include "render/charts.h"
#include "render/image.h"

namespace render {

// one evaluation of the search, in order
struct Phase1Evaluation {
  double radius = 0, offset = 0;  // m
  double fitness = 0;             // not finite: the evaluation failed
  bool accepted = false;
};

// the search's best stand and its fitness
struct Phase1Best {
  double radius = 0, offset = 0, fitness = 0;
};

struct Phase1Chart {
  Image image;
  int skipped_non_finite = 0;  // failed evaluations: nothing to shade
};

// the evaluations with a finite fitness over `box` widened to reach every one of them, the first at
// the best stand ringed
Phase1Chart RenderPhase1Chart(const std::vector<Phase1Evaluation>& evaluations, Phase1Bounds box,
                              const Phase1Best& best, int w, int h);

}  // namespace render
