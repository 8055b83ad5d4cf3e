#include "render/kick_picture.h"

#include <cmath>
#include <vector>

#include "render/chart_text.h"
#include "render/font.h"
#include "render/kick_scenes.h"

namespace render {
namespace {

using Eigen::Vector4f;

// a text line on a dark translucent band, so it reads on grass and sky alike
int DrawBandText(Image& image, int x, int y, const std::string& text, int s) {
  const int pad = 2 * s;
  FillRect(image, x - pad, y - pad, x + TextWidth(text, s) + pad, y + kGlyphHeight * s + pad,
           {0, 0, 0, 0.55f});
  return DrawText(image, x, y, text, {1, 1, 1, 1}, s);
}

// the caption on top and the overlay legend at the bottom
void DrawKickText(Image& image, const std::string& caption, bool goalie) {
  const int s = image.h >= 400 ? 2 : 1, pad = 4 * s, line_h = kGlyphHeight * s;
  DrawBandText(image, pad + 2 * s, pad + 2 * s, caption, s);
  struct Item {
    Vector4f rgba;
    std::string text;
  };
  std::vector<Item> items = {{kTrajectoryColour, "BALL (DOT / 0.2 S)"},
                             {kFootPathColour, "FOOT"},
                             {kStandColour, "STAND P, AIM"}};
  if (goalie) items.push_back({kGoalieTint, "GOALIE"});
  int width = 0;
  for (const Item& it : items) width += line_h + s + TextWidth(it.text, s) + 3 * pad;
  const int y = image.h - pad - line_h - 2 * s;
  int x = pad + 2 * s;
  if (width > image.w) return;  // too small an image for a legend
  FillRect(image, x - 2 * s, y - 2 * s, x + width - 2 * pad, y + line_h + 2 * s, {0, 0, 0, 0.55f});
  for (const Item& it : items) {
    FillRect(image, x, y, x + line_h, y + line_h, it.rgba);
    x += line_h + s;
    x += DrawText(image, x, y, it.text, {1, 1, 1, 1}, s) + 3 * pad;
  }
}

// a close-up of the striker in the top-right corner, since in a view of the whole kick the robot
// is only a few dozen pixels tall ("behind" already shows it large)
void DrawStrikerInset(Image& image, const Renderer& renderer, const Scene& scene, const Camera& main,
                      const sim::KickOutcome& out, int cycle, const sim::FieldSpec& field,
                      const std::string& label) {
  if (main.name == "behind" || image.w < 320 || image.h < 240) return;
  const int iw = image.w * 3 / 10, ih = image.h * 3 / 10, pad = image.h >= 400 ? 8 : 4;
  const Camera cam = StrikerCamera(main, out, cycle, field, iw, ih);
  Image inset = renderer.Render(scene, cam, iw, ih);
  FillRect(inset, 0, 0, TextWidth(label) + 4, kGlyphHeight + 4, {0, 0, 0, 0.55f});
  DrawText(inset, 2, 2, label, {1, 1, 1, 1});
  const int x = image.w - iw - pad, y = pad;
  FillRect(image, x - 2, y - 2, x + iw + 2, y + ih + 2, {1, 1, 1, 1});
  Blit(image, inset, x, y);
}

}  // namespace

KickPictures::KickPictures(const sim::KickOutcome& kick, const robot_models::RobotModel& model,
                           const sim::FieldSpec& field, double kick_angle_rad, double cycle_s,
                           const std::string& camera, int w, int h)
    : kick_(kick),
      model_(model),
      field_(field),
      angle_(kick_angle_rad),
      cycle_s_(cycle_s),
      w_(w),
      h_(h),
      camera_(KickCamera(camera, kick, kick_angle_rad, field, w, h)) {}

Image KickPictures::Still(const std::string& end_name) const {
  Scene scene = KickScene(kick_, model_, field_, -1);
  AddKickOverlays(scene, kick_, angle_, -1);
  Image still = renderer_.Render(scene, camera_, w_, h_);
  DrawStrikerInset(still, renderer_, scene, camera_, kick_, -1, field_, "STRIKER AT CONTACT");
  DrawKickText(still, "RANGE " + FormatFixed(kick_.kick_range_m, 2) + " M  OFFSET " +
                          FormatFixed(kick_.kick_offset_m, 2) + " M  " + end_name +
                          (kick_.fell ? "  FELL" : ""),
               !kick_.goalie_poses.empty());
  return still;
}

Image KickPictures::Frame(int i, int n) const {
  const int cycles = static_cast<int>(kick_.ball_path.size());
  const int c = n == 1 ? cycles - 1
                       : static_cast<int>(std::lround(static_cast<double>(i) * (cycles - 1) / (n - 1)));
  Scene scene = KickScene(kick_, model_, field_, c);
  AddKickOverlays(scene, kick_, angle_, c);
  Image frame = renderer_.Render(scene, camera_, w_, h_);
  DrawStrikerInset(frame, renderer_, scene, camera_, kick_, c, field_, "STRIKER");
  DrawKickText(frame, "T " + FormatFixed((c + 1) * cycle_s_, 2) + " S  FRAME " + std::to_string(i + 1) +
                          "/" + std::to_string(n),
               !kick_.goalie_poses.empty());
  return frame;
}

}  // namespace render
