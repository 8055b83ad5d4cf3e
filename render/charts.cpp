#include "render/charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/camera.h"
#include "render/chart_text.h"
#include "render/font.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "core/error.h"

namespace render {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector4f;
using core::InputError;

const Vector4f kChartBackground{0.11f, 0.12f, 0.14f, 1.0f};
const Vector4f kText{0.95f, 0.95f, 0.95f, 1.0f};
const Vector4f kDimText{0.75f, 0.76f, 0.80f, 1.0f};

void CheckChartSize(const std::string& what, int w, int h) {
  if (w < 160 || h < 120 || w > 4096 || h > 4096)
    throw InputError(what + ": image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " (expected 160x120 .. 4096x4096)");
}

int TextScale(int h) { return h >= 400 ? 2 : 1; }

std::string FormatShort(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// vertical colour bar [x0,x1)×[y0,y1), value 1 at the top, with labels to its right
void DrawColourBar(Image& image, int x0, int y0, int x1, int y1, const std::string& top_label,
                   const std::string& mid_label, const std::string& bottom_label, int s) {
  for (int y = y0; y < y1; ++y) {
    const double v = y1 - y0 > 1 ? 1.0 - static_cast<double>(y - y0) / (y1 - y0 - 1) : 0.0;
    FillRect(image, x0, y, x1, y + 1, ValueColour(v));
  }
  DrawRectOutline(image, x0 - 1, y0 - 1, x1 + 1, y1 + 1, kDimText);
  const int tx = x1 + 3 * s, th = kGlyphHeight * s;
  DrawText(image, tx, y0, top_label, kText, s);
  DrawText(image, tx, (y0 + y1 - th) / 2, mid_label, kText, s);
  DrawText(image, tx, y1 - th, bottom_label, kText, s);
}

// text shortened with ".." to fit max_width pixels
std::string Fit(const std::string& text, int max_width, int s) {
  if (TextWidth(text, s) <= max_width) return text;
  std::string t = text;
  while (!t.empty() && TextWidth(t + "..", s) > max_width) t.pop_back();
  return t + "..";
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text) {
    if (c != ' ') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

// at most max_lines lines (>= 1): what does not fit goes, shortened, into the last one
std::vector<std::string> CapLines(std::vector<std::string> lines, size_t max_lines, int max_width, int s) {
  if (lines.size() <= max_lines) return lines;
  std::string rest = lines[max_lines - 1];
  for (size_t i = max_lines; i < lines.size(); ++i) rest += " " + lines[i];
  lines.resize(max_lines);
  lines.back() = Fit(rest, max_width, s);
  return lines;
}

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (size_t i = 0; i < lines.size(); ++i) text += (i ? "\n" : "") + lines[i];
  return text;
}

constexpr size_t kMaxTitleLines = 2, kMaxLegendLines = 4;

}  // namespace

std::vector<std::string> WrapText(const std::vector<std::string>& items, int max_width, int scale) {
  auto fits = [&](const std::string& t) { return TextWidth(t, scale) <= max_width; };
  std::vector<std::string> lines;
  std::string line;
  auto flush = [&] {
    if (!line.empty()) lines.push_back(line);
    line.clear();
  };
  // appends piece to the current line after sep if it still fits, else starts a new line with it
  auto place = [&](const std::string& piece, const std::string& sep) {
    if (line.empty()) {
      line = piece;
    } else if (fits(line + sep + piece)) {
      line += sep + piece;
    } else {
      flush();
      line = piece;
    }
  };
  for (const std::string& item : items) {
    if (SplitWords(item).empty()) continue;
    if (fits(item)) {
      place(item, "  ");
      continue;
    }
    // wider than a line: on lines of its own, broken at its spaces
    flush();
    for (const std::string& word : SplitWords(item)) place(fits(word) ? word : Fit(word, max_width, scale), " ");
    flush();
  }
  flush();
  return lines;
}

ChartLegend PolicyMapLegend(const std::string& value_label, int w, int h) {
  const std::vector<std::string> items = {"ARROW: KICK ANGLE", "COLOUR: " + value_label, "GREY: UNLEARNED"};
  const int max_width = w - 2 * 4 * TextScale(h);  // the chart's margins
  ChartLegend legend;
  for (int s = TextScale(h); s >= 1; --s) {
    legend.scale = s;
    legend.lines = WrapText(items, max_width, s);
    if (legend.lines.size() <= 2) break;
  }
  legend.lines = CapLines(legend.lines, kMaxLegendLines, max_width, legend.scale);
  return legend;
}

Vector4f ValueColour(double v) {
  // inferno at 0, 0.25, 0.5, 0.75, 1 (matplotlib's published colour table, rounded)
  static const float kStops[5][3] = {{0.001f, 0.000f, 0.014f},
                                     {0.341f, 0.062f, 0.429f},
                                     {0.735f, 0.216f, 0.330f},
                                     {0.978f, 0.557f, 0.035f},
                                     {0.988f, 0.998f, 0.645f}};
  if (!std::isfinite(v)) v = 0;
  v = std::clamp(v, 0.0, 1.0);
  const int i = std::min(3, static_cast<int>(v * 4));
  const float t = static_cast<float>(v * 4 - i);
  Vector4f c(0, 0, 0, 1);
  for (int k = 0; k < 3; ++k) c[k] = kStops[i][k] + t * (kStops[i + 1][k] - kStops[i][k]);
  return c;
}

Image RenderPolicyMap(const std::vector<PolicyMapBlock>& blocks, const sim::FieldSpec& field,
                      const std::string& title, const std::string& value_label, int w, int h) {
  CheckChartSize("policy map", w, h);
  for (size_t i = 0; i < blocks.size(); ++i) {
    const PolicyMapBlock& b = blocks[i];
    const std::string what = "policy map block " + std::to_string(i);
    if (!(b.x_min < b.x_max) || !(b.y_min < b.y_max) || !std::isfinite(b.x_max - b.x_min) ||
        !std::isfinite(b.y_max - b.y_min))
      throw InputError(what + ": bounds x [" + std::to_string(b.x_min) + ", " + std::to_string(b.x_max) + "], y [" +
                       std::to_string(b.y_min) + ", " + std::to_string(b.y_max) + "] (expected finite, min < max)");
    if (b.learned && !std::isfinite(b.angle_rad)) throw InputError(what + ": angle_rad is not finite");
    if (b.learned && !(b.value01 >= 0 && b.value01 <= 1))
      throw InputError(what + ": value01 = " + std::to_string(b.value01) + " (expected within [0,1])");
  }

  // layout: title on top, legend at the bottom (each wrapped to the width), colour bar on the right,
  // the map in between
  const int s = TextScale(h), pad = 4 * s, line_h = kGlyphHeight * s;
  const std::string title_text =
      JoinLines(CapLines(WrapText({title}, w - 2 * pad, s), kMaxTitleLines, w - 2 * pad, s));
  const ChartLegend legend = PolicyMapLegend(value_label, w, h);
  const std::string legend_text = JoinLines(legend.lines);
  const int legend_h = TextHeight(legend_text, legend.scale);
  const int top = std::max(line_h, TextHeight(title_text, s)) + 2 * pad, bottom = legend_h + 2 * pad;
  const int bar_w = 10 * s, right = bar_w + 3 * s + TextWidth("1.00", s) + 3 * pad;
  const int map_x = pad, map_y = top, map_w = w - map_x - right, map_h = h - top - bottom;

  // the blocks' area and the +x goal, or the whole field
  const double L = field.HalfLength(), W = field.HalfWidth();
  ZoomBox box{-L - 1, L + 1, -W - 1, W + 1};
  if (!blocks.empty()) {
    box = {L - 0.5, L + field.goal_depth_m + 0.5, -field.goal_width_m / 2 - 0.5, field.goal_width_m / 2 + 0.5};
    for (const PolicyMapBlock& b : blocks) {
      box.x_min = std::min(box.x_min, b.x_min - 0.5), box.x_max = std::max(box.x_max, b.x_max + 0.5);
      box.y_min = std::min(box.y_min, b.y_min - 0.5), box.y_max = std::max(box.y_max, b.y_max + 0.5);
    }
  }
  const Camera cam = MakeCamera("top", Vector3d::Zero(), 0, box, L);
  const double px = PixelSizeAt(cam, map_w, map_h, Vector3d::Zero());  // metres per output pixel

  Scene scene;
  scene.background = kChartBackground;
  AddField(scene, field);
  for (const PolicyMapBlock& b : blocks) {
    if (!b.learned) AddRect(scene, b.x_min, b.x_max, b.y_min, b.y_max, 0, {0.45f, 0.45f, 0.45f, 0.65f});
    // a one-pixel outline per block
    const Vector4f edge{0, 0, 0, 0.35f};
    AddRect(scene, b.x_min, b.x_max, b.y_min, b.y_min + px, 0, edge);
    AddRect(scene, b.x_min, b.x_max, b.y_max - px, b.y_max, 0, edge);
    AddRect(scene, b.x_min, b.x_min + px, b.y_min + px, b.y_max - px, 0, edge);
    AddRect(scene, b.x_max - px, b.x_max, b.y_min + px, b.y_max - px, 0, edge);
  }
  for (const PolicyMapBlock& b : blocks) {
    if (!b.learned) continue;
    // centred on the block; a dark rim behind keeps dark and pale arrows readable on grass
    const double len = 0.8 * std::min(b.x_max - b.x_min, b.y_max - b.y_min);
    const double width = std::max(0.14 * len, 2 * px);
    const Vector3d d(std::cos(b.angle_rad), std::sin(b.angle_rad), 0);
    const Vector3d c((b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2, 0);
    AddArrow(scene, c - d * (len / 2 + px), b.angle_rad, len + 2 * px, width + 2 * px, {0, 0, 0, 0.7f});
    AddArrow(scene, c - d * (len / 2), b.angle_rad, len, width, ValueColour(b.value01));
  }
  const Image map = Renderer().Render(scene, cam, map_w, map_h);

  Image image(w, h, kChartBackground);
  Blit(image, map, map_x, map_y);
  DrawText(image, pad, pad, title_text, kText, s);
  DrawText(image, pad, h - pad - legend_h, legend_text, kDimText, legend.scale);
  const int bar_x = map_x + map_w + 2 * pad;
  DrawColourBar(image, bar_x, map_y + line_h, bar_x + bar_w, map_y + map_h - line_h, "1.0", "0.5", "0.0", s);
  return image;
}

Image RenderFieldMap(const std::vector<FieldMapBlock>& blocks, const std::vector<FieldMapChain>& chains,
                     const sim::FieldSpec& field, const std::string& title, int max_kicks, int w, int h) {
  if (w < 320 || h < 160 || w > 4096 || h > 4096)
    throw InputError("field map: image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " (expected 320x160 .. 4096x4096)");
  if (max_kicks < 1) throw InputError("field map: max kicks " + std::to_string(max_kicks) + " (expected >= 1)");
  for (size_t i = 0; i < blocks.size(); ++i) {
    const FieldMapBlock& b = blocks[i];
    const std::string what = "field map block " + std::to_string(i);
    if (!(b.x_min < b.x_max) || !(b.y_min < b.y_max) || !std::isfinite(b.x_max - b.x_min) ||
        !std::isfinite(b.y_max - b.y_min))
      throw InputError(what + ": bounds (expected finite, min < max)");
    if (!(b.goal_rate01 >= 0 && b.goal_rate01 <= 1))
      throw InputError(what + ": goal rate " + std::to_string(b.goal_rate01) + " (expected within [0,1])");
    if (!std::isnan(b.mean_kicks) && !(b.mean_kicks >= 1 && b.mean_kicks <= max_kicks))
      throw InputError(what + ": mean kicks " + std::to_string(b.mean_kicks) + " (expected within [1, " +
                       std::to_string(max_kicks) + "] or none)");
    if (b.learned && !std::isfinite(b.angle_rad)) throw InputError(what + ": angle_rad is not finite");
  }
  for (size_t i = 0; i < chains.size(); ++i)
    for (const Vector2d& p : chains[i].points)
      if (!p.allFinite()) throw InputError("field map chain " + std::to_string(i) + ": a point is not finite");

  const int s = TextScale(h), pad = 4 * s, line_h = kGlyphHeight * s, bar_w = 10 * s;
  const std::string title_text =
      JoinLines(CapLines(WrapText({title}, w - 2 * pad, s), kMaxTitleLines, w - 2 * pad, s));
  const int top = TextHeight(title_text, s) + 3 * pad + line_h;  // title, then the panel names
  const int panel_w = (w - pad) / 2, right = bar_w + 3 * s + TextWidth(std::to_string(max_kicks) + ".0", s) + 2 * pad;
  const int map_w = panel_w - right - pad, map_h = h - top - pad;
  const double L = field.HalfLength(), W = field.HalfWidth();
  const double bx0 = -L - 1.0, bx1 = L + field.goal_depth_m + 0.4, by0 = -W - 0.5, by1 = W + 0.5;
  const double scale = std::min(map_w / (bx1 - bx0), map_h / (by1 - by0));  // pixels per metre
  const Vector4f grass{0.12f, 0.30f, 0.15f, 1}, line{0.92f, 0.92f, 0.92f, 0.9f}, grey{0.45f, 0.45f, 0.45f, 1};

  Image image(w, h, kChartBackground);
  DrawText(image, pad, pad, title_text, kText, s);
  for (int panel = 0; panel < 2; ++panel) {
    const int ox = pad + panel * panel_w, oy = top;
    const auto P = [&](double x, double y) {
      return Vector2d(ox + (x - bx0) * scale, oy + (by1 - y) * scale);
    };
    DrawText(image, ox, top - line_h - pad,
             Fit(panel == 0 ? "GOAL RATE, LEARNED ANGLE, CHAINS" : "MEAN KICKS TO SCORE", map_w + right, s),
             kDimText, s);
    const Vector2d f0 = P(-L, W), f1 = P(L, -W);
    FillRect(image, static_cast<int>(f0.x()), static_cast<int>(f0.y()), static_cast<int>(f1.x()),
             static_cast<int>(f1.y()), grass);
    for (const FieldMapBlock& b : blocks) {
      const Vector2d a = P(b.x_min, b.y_max), c = P(b.x_max, b.y_min);
      Vector4f colour = ValueColour(b.goal_rate01);
      if (panel == 1)
        colour = std::isnan(b.mean_kicks) ? grey
                 : ValueColour(max_kicks == 1 ? 1.0 : 1.0 - (b.mean_kicks - 1) / (max_kicks - 1));
      FillRect(image, static_cast<int>(std::lround(a.x())), static_cast<int>(std::lround(a.y())),
               static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y())), colour);
    }
    // the field's lines and the +x goal
    DrawRectOutline(image, static_cast<int>(f0.x()), static_cast<int>(f0.y()), static_cast<int>(f1.x()),
                    static_cast<int>(f1.y()), line);
    DrawLine(image, P(0, W), P(0, -W), 1.0, line);
    const double gw = field.goal_width_m / 2;
    DrawLine(image, P(L, gw), P(L + field.goal_depth_m, gw), 1.5, {1, 0.9f, 0.2f, 1});
    DrawLine(image, P(L + field.goal_depth_m, gw), P(L + field.goal_depth_m, -gw), 1.5, {1, 0.9f, 0.2f, 1});
    DrawLine(image, P(L, -gw), P(L + field.goal_depth_m, -gw), 1.5, {1, 0.9f, 0.2f, 1});
    if (panel == 0) {
      for (const FieldMapBlock& b : blocks) {
        if (!b.learned) continue;
        const double len = 0.8 * std::min(b.x_max - b.x_min, b.y_max - b.y_min);
        const Vector2d d(std::cos(b.angle_rad), std::sin(b.angle_rad)), n(-d.y(), d.x());
        const Vector2d c((b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2);
        const Vector2d tail = c - d * (len / 2), tip = c + d * (len / 2);
        const Vector4f ink = b.gap_kick ? Vector4f{0.95f, 0.25f, 0.85f, 0.95f}  // magenta
                                        : Vector4f{0.05f, 0.55f, 0.95f, 0.95f};
        DrawLine(image, P(tail.x(), tail.y()), P(tip.x(), tip.y()), 1.2, ink);
        for (double side : {-1.0, 1.0}) {
          const Vector2d head = tip - d * (0.35 * len) + n * (side * 0.25 * len);
          DrawLine(image, P(tip.x(), tip.y()), P(head.x(), head.y()), 1.2, ink);
        }
      }
      for (const FieldMapChain& c : chains) {
        for (size_t k = 1; k < c.points.size(); ++k)
          DrawLine(image, P(c.points[k - 1].x(), c.points[k - 1].y()), P(c.points[k].x(), c.points[k].y()),
                   2.0 * s, {1, 1, 1, 0.95f});
        for (size_t k = 0; k < c.points.size(); ++k) {
          const Vector2d p = P(c.points[k].x(), c.points[k].y());
          const bool last = k + 1 == c.points.size();
          if (!last) FillDisc(image, p, 2.0 * s, {1, 1, 1, 1});
          else if (c.scored) FillDisc(image, p, 3.0 * s, {0.2f, 0.95f, 0.3f, 1});
          else DrawRing(image, p, 3.0 * s, 1.5 * s, {1, 0.25f, 0.2f, 1});
        }
      }
    }
    const int bar_x = ox + static_cast<int>((bx1 - bx0) * scale) + pad, bar_y0 = oy + line_h, bar_y1 = oy + static_cast<int>((by1 - by0) * scale) - line_h;
    if (panel == 0) DrawColourBar(image, bar_x, bar_y0, bar_x + bar_w, bar_y1, "100%", "50%", "0%", s);
    else DrawColourBar(image, bar_x, bar_y0, bar_x + bar_w, bar_y1, "1", FormatFixed((1.0 + max_kicks) / 2, 1),
                       std::to_string(max_kicks), s);
  }
  return image;
}

Image RenderPhase1Map(const std::vector<Phase1Point>& points, const Phase1Bounds& bounds, int w, int h,
                      const std::string& title) {
  CheckChartSize("phase-1 map", w, h);
  const Phase1Bounds& b = bounds;
  if (!(b.radius_min < b.radius_max) || !(b.offset_min < b.offset_max) || !std::isfinite(b.radius_max - b.radius_min) ||
      !std::isfinite(b.offset_max - b.offset_min))
    throw InputError("phase-1 map bounds: radius [" + std::to_string(b.radius_min) + ", " +
                     std::to_string(b.radius_max) + "], offset [" + std::to_string(b.offset_min) + ", " +
                     std::to_string(b.offset_max) + "] (expected finite, min < max)");
  const double r_span = b.radius_max - b.radius_min, o_span = b.offset_max - b.offset_min;
  double f_lo = std::numeric_limits<double>::infinity(), f_hi = -f_lo;
  for (size_t i = 0; i < points.size(); ++i) {
    const Phase1Point& p = points[i];
    const std::string what = "phase-1 map point " + std::to_string(i);
    if (!std::isfinite(p.radius) || !std::isfinite(p.offset) || !std::isfinite(p.fitness))
      throw InputError(what + ": radius, offset or fitness is not finite");
    const double tol = 1e-9;
    if (p.radius < b.radius_min - tol * r_span || p.radius > b.radius_max + tol * r_span ||
        p.offset < b.offset_min - tol * o_span || p.offset > b.offset_max + tol * o_span)
      throw InputError(what + ": (radius " + std::to_string(p.radius) + ", offset " + std::to_string(p.offset) +
                       ") is outside the bounds (expected within the search box)");
    f_lo = std::min(f_lo, p.fitness), f_hi = std::max(f_hi, p.fitness);
  }

  const int s = TextScale(h), pad = 4 * s, line_h = kGlyphHeight * s, tick = 3 * s;
  const int left = pad + TextWidth("0.000", s) + tick + pad;
  const int top = 2 * line_h + 3 * pad;  // title, then the y-axis name
  const int bottom = 2 * line_h + 3 * pad + tick;
  const int bar_w = 10 * s;
  const std::string hi_label = points.empty() ? "-" : FormatShort(f_hi), lo_label = points.empty() ? "-" : FormatShort(f_lo);
  const int right = 3 * pad + bar_w + 3 * s + std::max(TextWidth(hi_label, s), TextWidth(lo_label, s));
  const int x0 = left, y0 = top, x1 = w - right, y1 = h - bottom;  // plot area [x0,x1)×[y0,y1)
  if (x1 - x0 < 16 || y1 - y0 < 16) throw InputError("phase-1 map: image too small for the plot area");

  auto to_px = [&](double r, double o) {
    return Vector2d(x0 + (r - b.radius_min) / r_span * (x1 - x0), y1 - (o - b.offset_min) / o_span * (y1 - y0));
  };
  auto norm_f = [&](double f) { return f_hi > f_lo ? (f - f_lo) / (f_hi - f_lo) : 0.5; };

  Image image(w, h, kChartBackground);
  // nearest evaluated point (in box-normalised coordinates) colours each 2×2 cell
  if (points.empty()) {
    FillRect(image, x0, y0, x1, y1, {0.25f, 0.26f, 0.28f, 1});
  } else {
    constexpr int kCell = 2;
    for (int cy = y0; cy < y1; cy += kCell)
      for (int cx = x0; cx < x1; cx += kCell) {
        const double r = b.radius_min + (cx + kCell / 2.0 - x0) / (x1 - x0) * r_span;
        const double o = b.offset_min + (y1 - cy - kCell / 2.0) / (y1 - y0) * o_span;
        size_t best = 0;
        double best_d = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < points.size(); ++i) {
          const double dr = (points[i].radius - r) / r_span, d_o = (points[i].offset - o) / o_span;
          const double d = dr * dr + d_o * d_o;
          if (d < best_d) best_d = d, best = i;
        }
        Vector4f c = ValueColour(norm_f(points[best].fitness));
        FillRect(image, cx, cy, std::min(cx + kCell, x1), std::min(cy + kCell, y1), c);
      }
  }
  DrawRectOutline(image, x0 - 1, y0 - 1, x1 + 1, y1 + 1, kDimText);

  // rejected samples, then the path through the accepted ones, then the best
  for (const Phase1Point& p : points)
    if (!p.accepted) FillDisc(image, to_px(p.radius, p.offset), 1.5 * s, {0.55f, 0.58f, 0.62f, 0.9f});
  std::vector<Vector2d> path;
  for (const Phase1Point& p : points)
    if (p.accepted) path.push_back(to_px(p.radius, p.offset));
  for (size_t i = 0; i + 1 < path.size(); ++i) DrawLine(image, path[i], path[i + 1], 3.0 * s, {0, 0, 0, 0.8f});
  for (size_t i = 0; i + 1 < path.size(); ++i) DrawLine(image, path[i], path[i + 1], 1.2 * s, {1, 1, 1, 1});
  for (const Vector2d& q : path) FillDisc(image, q, 2.0 * s, {1, 1, 1, 1});
  for (const Phase1Point& p : points)
    if (p.is_best) {
      const Vector2d q = to_px(p.radius, p.offset);
      DrawRing(image, q, 6.0 * s, 3.5 * s, {0, 0, 0, 0.9f});
      DrawRing(image, q, 6.0 * s, 1.8 * s, {0.2f, 1.0f, 0.4f, 1});
    }

  // axes: five ticks each, with one more decimal than the tick step needs
  constexpr int kTicks = 4;
  const int r_dec = std::max(0, static_cast<int>(std::ceil(-std::log10(r_span / kTicks) - 1e-9)) + 1);
  const int o_dec = std::max(0, static_cast<int>(std::ceil(-std::log10(o_span / kTicks) - 1e-9)) + 1);
  for (int k = 0; k <= kTicks; ++k) {
    const double r = b.radius_min + r_span * k / kTicks, o = b.offset_min + o_span * k / kTicks;
    const Vector2d pr = to_px(r, b.offset_min), po = to_px(b.radius_min, o);
    const int tx = static_cast<int>(std::lround(pr.x())), ty = static_cast<int>(std::lround(po.y()));
    FillRect(image, tx, y1 + 1, tx + s, y1 + 1 + tick, kDimText);
    const std::string rl = FormatFixed(r, r_dec), ol = FormatFixed(o, o_dec);
    DrawText(image, std::clamp(tx - TextWidth(rl, s) / 2, 0, w - TextWidth(rl, s)), y1 + 1 + tick + pad, rl, kText, s);
    FillRect(image, x0 - 1 - tick, ty, x0 - 1, ty + s, kDimText);
    DrawText(image, x0 - 1 - tick - pad / 2 - TextWidth(ol, s), std::clamp(ty - line_h / 2, 0, h - line_h), ol, kText,
             s);
  }
  const std::string x_name = "RADIUS (M)", y_name = "OFFSET (M)";
  DrawText(image, (x0 + x1 - TextWidth(x_name, s)) / 2, h - pad - line_h, x_name, kDimText, s);
  DrawText(image, pad, pad + line_h + pad, y_name, kDimText, s);
  DrawText(image, pad, pad, Fit(title, w - 2 * pad, s), kText, s);
  const std::string legend = "FITNESS";
  const int bar_x = x1 + 2 * pad;
  DrawText(image, std::min(bar_x, w - TextWidth(legend, s) - 1), y0 - line_h - pad, legend, kDimText, s);
  DrawColourBar(image, bar_x, y0, bar_x + bar_w, y1, hi_label, "", lo_label, s);
  return image;
}

}  // namespace render
