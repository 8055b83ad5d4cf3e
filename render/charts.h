#pragma once
// 2-D charts as images: the phase-2 policy map (a top view of the field drawn by the renderer, with
// text and a colour scale added in software), the whole-field evaluation map and the phase-1
// fitness map (both drawn in software).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/image.h"
#include "sim/specs.h"

namespace render {

// the chart colour scale for a value in [0,1]: dark purple (0) through red and orange to pale
// yellow (1), piecewise linear through five samples of matplotlib's "inferno" map
Eigen::Vector4f ValueColour(double value01);

struct PolicyMapBlock {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // the block's area on the field, m (min < max)
  double angle_rad = 0;  // greedy kick angle: 0 = toward +x, positive toward +y
  double value01 = 0;    // success probability or normalised Q, [0,1]
  bool learned = false;  // false: drawn greyed out, no arrow
};

// a top view of the blocks' area together with the +x goal (the whole field if there are no blocks)
// with one arrow per learned block coloured by value01, a colour scale bar, the title on top and a
// legend naming value_label at the bottom. Throws core::InputError on a block with min >= max,
// a non-finite angle, a value outside [0,1], or an image smaller than 160×120.
Image RenderPolicyMap(const std::vector<PolicyMapBlock>& blocks, const sim::FieldSpec& field,
                      const std::string& title, const std::string& value_label, int w, int h);

// `items` laid out in lines of at most max_width pixels at text scale `scale`: items joined by two
// spaces while they fit, an item wider than a line broken at its spaces, and only a single word wider
// than a line shortened with "..". No line is empty; no items give no lines.
std::vector<std::string> WrapText(const std::vector<std::string>& items, int max_width, int scale);

// the policy map's legend as RenderPolicyMap draws it at w×h: its lines (each fits the image width
// less the margins) and their text scale (the chart's, or smaller when that would need over 2 lines)
struct ChartLegend {
  std::vector<std::string> lines;
  int scale = 1;
};
ChartLegend PolicyMapLegend(const std::string& value_label, int w, int h);

struct FieldMapBlock {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, min < max
  double goal_rate01 = 0;  // the learned chain's goal rate, [0,1]
  double mean_kicks = 0;   // of the learned chains that scored, [1, max_kicks]; NaN: none scored
  double angle_rad = 0;    // the learned greedy angle
  bool learned = false;    // false: no arrow (the block was never visited in training)
  bool gap_kick = false;   // the learned action is the gap kick: its arrow in another colour
};
// a ball path: the start, then where each kick left the ball
struct FieldMapChain {
  std::vector<Eigen::Vector2d> points;
  bool scored = false;
};
// two top views of the whole field side by side, each with its colour bar: the goal rate per
// block with the learned kick angle as an arrow and `chains` drawn over it; the mean kicks to
// score per block (grey where no chain scored). Drawn in software. Throws core::InputError on a
// block with min >= max or a value out of range, a non-finite chain point, max_kicks < 1, or an
// image smaller than 320x160.
Image RenderFieldMap(const std::vector<FieldMapBlock>& blocks, const std::vector<FieldMapChain>& chains,
                     const sim::FieldSpec& field, const std::string& title, int max_kicks, int w, int h);

struct Phase1Point {
  double radius = 0, offset = 0;  // kick stand parameters, m
  double fitness = 0;
  bool accepted = false;  // accepted by the annealing (part of its path)
  bool is_best = false;
};

struct Phase1Bounds {
  double radius_min = 0.1, radius_max = 0.3;    // m
  double offset_min = 0.05, offset_max = 0.11;  // m
};

// nearest-sample shading of fitness over (radius, offset), the annealing path through the accepted
// points in order, rejected points as small dots, the best point ringed, axes with ticks and labels,
// and a fitness colour bar. Throws core::InputError on bounds with min >= max, a point outside
// the bounds or with a non-finite value, or an image smaller than 160×120.
Image RenderPhase1Map(const std::vector<Phase1Point>& points, const Phase1Bounds& bounds, int w, int h,
                      const std::string& title = "PHASE 1: FITNESS OVER KICK STAND POSITION");

}  // namespace render
