#include "render/charts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/font.h"
#include "core/error.h"

namespace render {
namespace {

bool Near(const uint8_t* p, const Eigen::Vector4f& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k] - ToByte(c[k])) > tol) return false;
  return true;
}

int CountColour(const Image& im, const Eigen::Vector4f& c, int tol) {
  int n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) n += Near(im.At(x, y), c, tol);
  return n;
}

TEST(ChartsTest, ValueColourRunsDarkToBright) {
  const Eigen::Vector4f lo = ValueColour(0), mid = ValueColour(0.5), hi = ValueColour(1);
  EXPECT_LT(lo.head<3>().sum(), 0.1f);
  EXPECT_GT(hi.head<3>().sum(), 2.5f);
  EXPECT_GT(mid[0], mid[2]);
  EXPECT_EQ(ValueColour(2), hi);  // clamped
}

TEST(ChartsTest, PolicyMapDrawsArrowsInValueColour) {
  std::vector<PolicyMapBlock> blocks;
  blocks.push_back({8, 10, -1, 1, 0.0, 0.9, true});
  blocks.push_back({10, 12, -1, 1, 0.0, 0.0, false});
  const Image a = RenderPolicyMap(blocks, sim::FieldSpec{}, "policy test", "success", 320, 240);
  ASSERT_EQ(a.w, 320);
  ASSERT_EQ(a.h, 240);
  // the arrow colour appears (the colour bar holds a few rows of it too, so compare to a map without arrows)
  blocks[0].learned = false;
  const Image b = RenderPolicyMap(blocks, sim::FieldSpec{}, "policy test", "success", 320, 240);
  EXPECT_GT(CountColour(a, ValueColour(0.9), 4), CountColour(b, ValueColour(0.9), 4) + 20);
  // deterministic
  EXPECT_EQ(a.rgba, RenderPolicyMap({{8, 10, -1, 1, 0.0, 0.9, true}, {10, 12, -1, 1, 0.0, 0.0, false}},
                                    sim::FieldSpec{}, "policy test", "success", 320, 240)
                        .rgba);
}

struct Extent {
  int x_min = 1 << 30, x_max = -1, y_min = 1 << 30, y_max = -1;
  int n = 0;
  std::vector<int> per_row, per_column;  // ink counts
};

Extent ColourExtent(const Image& im, const Eigen::Vector4f& c, int x_limit) {
  Extent e;
  e.per_row.assign(im.h, 0);
  e.per_column.assign(im.w, 0);
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < x_limit; ++x)
      if (Near(im.At(x, y), c, 4)) {
        e.x_min = std::min(e.x_min, x), e.x_max = std::max(e.x_max, x);
        e.y_min = std::min(e.y_min, y), e.y_max = std::max(e.y_max, y);
        ++e.per_row[y], ++e.per_column[x], ++e.n;
      }
  return e;
}

TEST(ChartsTest, PolicyMapArrowPointsAlongAngle) {
  // one big block; the colour bar on the right is left out of the search
  const Eigen::Vector4f c = ValueColour(1.0);
  const Image up = RenderPolicyMap({{6, 12, -3, 3, M_PI / 2, 1.0, true}}, sim::FieldSpec{}, "", "q", 320, 240);
  const Extent u = ColourExtent(up, c, 240);
  ASSERT_GT(u.n, 20);
  EXPECT_GT(u.y_max - u.y_min, 2 * (u.x_max - u.x_min));
  // the head (the widest row) is at the top: +y is up in the image
  const int widest_row = static_cast<int>(std::max_element(u.per_row.begin(), u.per_row.end()) - u.per_row.begin());
  EXPECT_LT(widest_row, (u.y_min + u.y_max) / 2);
  const Image right = RenderPolicyMap({{6, 12, -3, 3, 0.0, 1.0, true}}, sim::FieldSpec{}, "", "q", 320, 240);
  const Extent r = ColourExtent(right, c, 240);
  ASSERT_GT(r.n, 20);
  EXPECT_GT(r.x_max - r.x_min, 2 * (r.y_max - r.y_min));
  const int widest_column =
      static_cast<int>(std::max_element(r.per_column.begin(), r.per_column.end()) - r.per_column.begin());
  EXPECT_GT(widest_column, (r.x_min + r.x_max) / 2);  // +x is to the right
}

TEST(ChartsTest, PolicyMapRejectsBadBlocks) {
  const sim::FieldSpec f;
  EXPECT_THROW(RenderPolicyMap({{1, 1, 0, 1, 0, 0.5, true}}, f, "", "", 320, 240), core::InputError);
  EXPECT_THROW(RenderPolicyMap({{0, 1, 0, 1, 0, 1.5, true}}, f, "", "", 320, 240), core::InputError);
  EXPECT_THROW(RenderPolicyMap({{0, 1, 0, 1, NAN, 0.5, true}}, f, "", "", 320, 240), core::InputError);
  EXPECT_THROW(RenderPolicyMap({}, f, "", "", 100, 50), core::InputError);
  EXPECT_NO_THROW(RenderPolicyMap({}, f, "empty", "", 160, 120));
}

std::vector<std::string> Words(const std::vector<std::string>& texts) {
  std::vector<std::string> words;
  for (const std::string& t : texts) {
    std::string w;
    for (char c : t + " ")
      if (c != ' ') {
        w += c;
      } else if (!w.empty()) {
        words.push_back(w);
        w.clear();
      }
  }
  return words;
}

TEST(ChartsTest, WrapTextKeepsItemsWholeAndBreaksOnlyWhatMust) {
  // 10 glyphs at scale 1 are 59 px
  EXPECT_EQ(WrapText({"AAAA", "BBBB"}, 59, 1), (std::vector<std::string>{"AAAA  BBBB"}));
  EXPECT_EQ(WrapText({"AAAA", "BBBBB"}, 59, 1), (std::vector<std::string>{"AAAA", "BBBBB"}));
  // an item wider than a line is broken at its spaces, on lines of its own
  EXPECT_EQ(WrapText({"X", "AAAA BBBB CCCC", "Y"}, 59, 1),
            (std::vector<std::string>{"X", "AAAA BBBB", "CCCC", "Y"}));
  // only a single word wider than a line is shortened
  const std::vector<std::string> cut = WrapText({"ABCDEFGHIJKLMNOP"}, 59, 1);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(cut[0], "ABCDEFGH..");
  EXPECT_TRUE(WrapText({"", "  "}, 59, 1).empty());
  EXPECT_EQ(WrapText({"AAAA"}, 59, 2), (std::vector<std::string>{"AAAA"}));
  EXPECT_EQ(WrapText({"AAAA", "BBBB"}, 59, 2), (std::vector<std::string>{"AAAA", "BBBB"}));
}

TEST(ChartsTest, PolicyMapLegendFitsWholeAtEverySize) {
  // the label kicklab render policy passes (q_max = lambda + phi * half the goal width)
  const std::string label = "value (max Q / 110.5)";
  const std::vector<std::string> want =
      Words({"ARROW: KICK ANGLE", "COLOUR: " + label, "GREY: UNLEARNED"});
  const int sizes[][2] = {{160, 120}, {200, 150}, {320, 240}, {400, 300}, {640, 480}, {640, 400},
                          {800, 600}, {1024, 768}, {1280, 960}, {160, 400}, {4096, 4096}};
  for (const auto& wh : sizes) {
    const int w = wh[0], h = wh[1];
    const ChartLegend legend = PolicyMapLegend(label, w, h);
    const int pad = 4 * (h >= 400 ? 2 : 1);
    EXPECT_EQ(Words(legend.lines), want) << w << "x" << h;  // nothing cut, nothing lost
    for (const std::string& line : legend.lines)
      EXPECT_LE(TextWidth(line, legend.scale), w - 2 * pad) << w << "x" << h << ": " << line;
    EXPECT_GE(legend.scale, 1);
    if (w >= 320) {
      EXPECT_LE(legend.lines.size(), 2u) << w << "x" << h;
    }
  }
  // at 640x480 the chart's own text size is kept
  EXPECT_EQ(PolicyMapLegend(label, 640, 480).scale, 2);
  EXPECT_EQ(PolicyMapLegend(label, 640, 480).lines.size(), 2u);
}

TEST(ChartsTest, PolicyMapDrawsEveryLegendLine) {
  // each legend line leaves ink (the legend's dim text colour) in its rows at the bottom
  const std::string label = "value (max Q / 110.5)";
  const Image im = RenderPolicyMap({{8, 10, -1, 1, 0.0, 0.9, true}}, sim::FieldSpec{}, "policy", label, 640, 480);
  const ChartLegend legend = PolicyMapLegend(label, 640, 480);
  const Eigen::Vector4f dim{0.75f, 0.76f, 0.80f, 1.0f};
  const int s = legend.scale, pad = 8, n = static_cast<int>(legend.lines.size());
  const int y_first = im.h - pad - ((n - 1) * kLineAdvance + kGlyphHeight) * s;
  for (int i = 0; i < n; ++i) {
    const int y0 = y_first + i * kLineAdvance * s;
    int ink = 0, x_max = -1;
    for (int y = y0; y < y0 + kGlyphHeight * s; ++y)
      for (int x = 0; x < im.w; ++x)
        if (Near(im.At(x, y), dim, 4)) ++ink, x_max = std::max(x_max, x);
    EXPECT_GT(ink, 20 * s * s) << "line " << i << ": " << legend.lines[i];
    EXPECT_LT(x_max, im.w - pad) << "line " << i;
  }
}

TEST(ChartsTest, Phase1MapShadesByFitnessAndMarksBest) {
  std::vector<Phase1Point> pts = {{0.12, 0.06, 0.0, true, false},
                                  {0.20, 0.08, 0.5, true, false},
                                  {0.28, 0.10, 1.0, true, true},
                                  {0.28, 0.06, 0.2, false, false}};
  const Image im = RenderPhase1Map(pts, Phase1Bounds{}, 320, 240);
  ASSERT_EQ(im.w, 320);
  // nearest-sample shading shows the lowest and highest fitness colours over large areas
  EXPECT_GT(CountColour(im, ValueColour(0.0), 2), 1000);
  EXPECT_GT(CountColour(im, ValueColour(1.0), 2), 1000);
  // the best ring colour is drawn; without a best point it is not
  const Eigen::Vector4f ring{0.2f, 1.0f, 0.4f, 1};
  EXPECT_GT(CountColour(im, ring, 10), 10);
  pts[2].is_best = false;
  EXPECT_EQ(CountColour(RenderPhase1Map(pts, Phase1Bounds{}, 320, 240), ring, 10), 0);
}

TEST(ChartsTest, Phase1MapRejectsBadInput) {
  EXPECT_THROW(RenderPhase1Map({{0.5, 0.08, 1, true, false}}, Phase1Bounds{}, 320, 240), core::InputError);
  EXPECT_THROW(RenderPhase1Map({{0.2, 0.08, NAN, true, false}}, Phase1Bounds{}, 320, 240), core::InputError);
  EXPECT_THROW(RenderPhase1Map({}, Phase1Bounds{0.3, 0.1, 0.05, 0.11}, 320, 240), core::InputError);
  EXPECT_NO_THROW(RenderPhase1Map({}, Phase1Bounds{}, 160, 120));
}

}  // namespace
}  // namespace render

namespace render {
namespace {

TEST(ChartsTest, FieldMapColoursBlocksByRateAndKicks) {
  // one 2 m block that always scores in 1 kick, one that never scores
  std::vector<FieldMapBlock> blocks = {{10, 12, 0, 2, 1.0, 1.0, 0.3, true},
                                       {10, 12, -2, 0, 0.0, std::nan(""), 0.0, false}};
  std::vector<FieldMapChain> chains = {{{{0, 0}, {6, 1}, {15, 0.2}}, true}};
  const Image image = RenderFieldMap(blocks, chains, sim::FieldSpec(), "TEST", 10, 640, 240);
  EXPECT_EQ(image.w, 640);
  EXPECT_EQ(image.h, 240);
  // 2 m at about 9 px/m: tens of pixels of each block colour (the bars hold a few rows too)
  EXPECT_GT(CountColour(image, ValueColour(1.0), 0), 100);   // the scoring block, both panels
  EXPECT_GT(CountColour(image, ValueColour(0.0), 0), 100);   // the failing block's rate
  EXPECT_GT(CountColour(image, {0.45f, 0.45f, 0.45f, 1}, 0), 100);  // no mean kicks: grey
  EXPECT_EQ(RenderFieldMap(blocks, chains, sim::FieldSpec(), "TEST", 10, 640, 240).rgba, image.rgba);
}

TEST(ChartsTest, FieldMapRejectsBadInput) {
  const FieldMapBlock good{10, 12, 0, 2, 0.5, 2.0, 0.0, true};
  auto bad = [&](FieldMapBlock b) { return RenderFieldMap({b}, {}, sim::FieldSpec(), "T", 10, 640, 240); };
  FieldMapBlock b = good;
  b.x_max = b.x_min;
  EXPECT_THROW(bad(b), core::InputError);
  b = good, b.goal_rate01 = 1.5;
  EXPECT_THROW(bad(b), core::InputError);
  b = good, b.mean_kicks = 11;
  EXPECT_THROW(bad(b), core::InputError);
  b = good, b.angle_rad = INFINITY;
  EXPECT_THROW(bad(b), core::InputError);
  EXPECT_THROW(RenderFieldMap({good}, {{{{NAN, 0}}, false}}, sim::FieldSpec(), "T", 10, 640, 240), core::InputError);
  EXPECT_THROW(RenderFieldMap({good}, {}, sim::FieldSpec(), "T", 0, 640, 240), core::InputError);
  EXPECT_THROW(RenderFieldMap({good}, {}, sim::FieldSpec(), "T", 10, 200, 240), core::InputError);
}

}  // namespace
}  // namespace render
