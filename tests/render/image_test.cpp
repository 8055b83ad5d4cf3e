#include "render/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/atomic_file.h"
#include "render/font.h"
#include "core/error.h"

namespace render {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("kicklab_render_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image Gradient(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = im.At(x, y);
      p[0] = static_cast<uint8_t>(x * 7), p[1] = static_cast<uint8_t>(y * 13), p[2] = static_cast<uint8_t>(x ^ y);
      p[3] = static_cast<uint8_t>(255 - x);
    }
  return im;
}

std::vector<uint8_t> ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PngTest, RoundTripThroughLibpng) {
  const fs::path dir = TempDir("roundtrip");
  const Image im = Gradient(37, 21);
  const std::string path = (dir / "g.png").string();
  WritePng(path, im);

  png_image read;
  std::memset(&read, 0, sizeof read);
  read.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&read, path.c_str())) << read.message;
  read.format = PNG_FORMAT_RGBA;
  ASSERT_EQ(read.width, 37u);
  ASSERT_EQ(read.height, 21u);
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr)) << read.message;
  EXPECT_EQ(pixels, im.rgba);
  fs::remove_all(dir);
}

TEST(PngTest, BytesAreDeterministic) {
  const fs::path dir = TempDir("determinism");
  const Image im = Gradient(64, 48);
  EXPECT_EQ(EncodePng(im), EncodePng(im));
  WritePng((dir / "a.png").string(), im);
  WritePng((dir / "b.png").string(), im);
  EXPECT_EQ(ReadFile(dir / "a.png"), ReadFile(dir / "b.png"));
  EXPECT_EQ(ReadFile(dir / "a.png"), EncodePng(im));
  // a one-pixel change changes the bytes
  Image other = im;
  other.At(3, 3)[0] ^= 1;
  EXPECT_NE(EncodePng(other), EncodePng(im));
  fs::remove_all(dir);
}

TEST(PngTest, MissingFolderIsInputErrorNamingPath) {
  const fs::path dir = TempDir("missing");
  const std::string path = (dir / "no_such_folder" / "out.png").string();
  try {
    WritePng(path, Gradient(4, 4));
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  fs::remove_all(dir);
}

TEST(PngTest, FailedRenameLeavesNoFile) {
  // the target is a folder: the temporary file is written, the rename fails, nothing may remain
  const fs::path dir = TempDir("rename");
  const fs::path target = dir / "is_a_folder.png";
  fs::create_directories(target / "inside");
  EXPECT_THROW(WritePng(target.string(), Gradient(4, 4)), core::InputError);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path(), target) << "left behind: " << e.path();
  }
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(PngTest, WritesNothingWhileFileWritesAreDisabled) {
  // under mpirun only the output rank writes: the same gate as the table files
  const fs::path dir = TempDir("gate");
  const std::string path = (dir / "rank1.png").string();
  core::SetFileWritesEnabled(false);
  WritePng(path, Gradient(4, 4));
  core::SetFileWritesEnabled(true);
  EXPECT_TRUE(fs::is_empty(dir)) << "a disabled write left a file in " << dir;
  WritePng(path, Gradient(4, 4));
  EXPECT_EQ(ReadFile(path), EncodePng(Gradient(4, 4)));
  fs::remove_all(dir);
}

TEST(PngTest, BadImageIsInputError) {
  Image bad;
  bad.w = 3, bad.h = 3;
  bad.rgba.resize(5);
  EXPECT_THROW(EncodePng(bad), core::InputError);
  EXPECT_THROW(Image(0, 5), core::InputError);
  EXPECT_THROW(WritePng("", Gradient(2, 2)), core::InputError);
}

int CountInk(const Image& im) {
  int n = 0;
  for (size_t i = 0; i < im.rgba.size(); i += 4) n += im.rgba[i] > 0;
  return n;
}

TEST(FontTest, DrawsNonEmptyText) {
  Image im(80, 20, {0, 0, 0, 1});
  const int width = DrawText(im, 1, 1, "Q 0.75%", {1, 1, 1, 1});
  EXPECT_EQ(width, TextWidth("Q 0.75%"));
  EXPECT_EQ(width, 7 * kGlyphAdvance - 1);
  EXPECT_GT(CountInk(im), 30);
  // nothing outside the text box
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x)
      if (x < 1 || x >= 1 + width || y < 1 || y >= 1 + kGlyphHeight) {
        EXPECT_EQ(im.At(x, y)[0], 0) << x << "," << y;
      }
}

TEST(FontTest, GlyphsDifferAndScale) {
  Image one(10, 10, {0, 0, 0, 1}), seven(10, 10, {0, 0, 0, 1});
  DrawText(one, 0, 0, "1", {1, 1, 1, 1});
  DrawText(seven, 0, 0, "7", {1, 1, 1, 1});
  EXPECT_NE(one.rgba, seven.rgba);
  Image big(40, 40, {0, 0, 0, 1});
  DrawText(big, 0, 0, "1", {1, 1, 1, 1}, 3);
  EXPECT_EQ(CountInk(big), 9 * CountInk(one));
  // lower case draws as upper case; an unknown character still draws something
  Image lower(10, 10, {0, 0, 0, 1}), upper(10, 10, {0, 0, 0, 1}), unknown(10, 10, {0, 0, 0, 1});
  DrawText(lower, 0, 0, "k", {1, 1, 1, 1});
  DrawText(upper, 0, 0, "K", {1, 1, 1, 1});
  DrawText(unknown, 0, 0, "~", {1, 1, 1, 1});
  EXPECT_EQ(lower.rgba, upper.rgba);
  EXPECT_GT(CountInk(unknown), 0);
  EXPECT_EQ(TextHeight("A\nB", 2), (kLineAdvance + kGlyphHeight) * 2);
}

TEST(RasterTest, LineCoversItsPixelsAndIsAntialiased) {
  Image im(40, 40, {0, 0, 0, 1});
  DrawLine(im, {2, 5}, {37, 30}, 2.0, {1, 1, 1, 1});
  // the midpoint pixel is fully covered, a pixel far off the line is untouched
  EXPECT_EQ(im.At(19, 17)[0], 255);
  EXPECT_EQ(im.At(5, 30)[0], 0);
  bool partial = false;
  for (size_t i = 0; i < im.rgba.size(); i += 4) partial = partial || (im.rgba[i] > 0 && im.rgba[i] < 255);
  EXPECT_TRUE(partial);
}

}  // namespace
}  // namespace render
