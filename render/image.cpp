#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "core/atomic_file.h"
#include "core/error.h"

namespace render {

Image::Image(int width, int height, const Eigen::Vector4f& fill) : w(width), h(height) {
  if (width <= 0 || height <= 0)
    throw core::InputError("image: size " + std::to_string(width) + "x" + std::to_string(height) +
                                   " (expected positive width and height)");
  rgba.resize(static_cast<size_t>(w) * h * 4);
  const uint8_t px[4] = {ToByte(fill[0]), ToByte(fill[1]), ToByte(fill[2]), ToByte(fill[3])};
  for (size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], px, 4);
}

uint8_t ToByte(float c) {
  if (!(c > 0)) return 0;  // also NaN
  if (c >= 1) return 255;
  return static_cast<uint8_t>(std::lround(c * 255.0f));
}

namespace {

void CheckImage(const Image& image, const std::string& what) {
  if (image.w <= 0 || image.h <= 0 || image.rgba.size() != static_cast<size_t>(image.w) * image.h * 4)
    throw core::InputError(what + ": image " + std::to_string(image.w) + "x" + std::to_string(image.h) +
                                   " with " + std::to_string(image.rgba.size()) +
                                   " bytes (expected positive size and w*h*4 bytes)");
}

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void NoFlush(png_structp) {}

// kept free of C++ objects with destructors: libpng reports errors by longjmp
bool EncodeRows(std::vector<uint8_t>* out, png_bytepp rows, int w, int h) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, AppendBytes, NoFlush);
  // fixed settings, so the bytes depend only on the pixels
  png_set_compression_level(png, 6);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<uint8_t> EncodePng(const Image& image) {
  CheckImage(image, "png");
  std::vector<png_bytep> rows(image.h);
  for (int y = 0; y < image.h; ++y) rows[y] = const_cast<png_bytep>(image.At(0, y));
  std::vector<uint8_t> out;
  if (!EncodeRows(&out, rows.data(), image.w, image.h)) throw std::runtime_error("png: libpng failed to encode");
  return out;
}

void WritePng(const std::string& path, const Image& image) {
  if (path.empty()) throw core::InputError("png: empty output path (expected a file name)");
  const std::vector<uint8_t> bytes = EncodePng(image);
  // the table files' writer: temporary file in the target's folder, fsync, rename; and its gate, so
  // under mpirun only the output rank writes (core::SetFileWritesEnabled)
  core::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void BlendPixel(Image& image, int x, int y, const Eigen::Vector4f& rgba, float coverage) {
  if (x < 0 || y < 0 || x >= image.w || y >= image.h) return;
  const float a = std::clamp(rgba[3] * coverage, 0.0f, 1.0f);
  if (a <= 0) return;
  uint8_t* p = image.At(x, y);
  for (int c = 0; c < 3; ++c) p[c] = ToByte(rgba[c] * a + (p[c] / 255.0f) * (1 - a));
  p[3] = ToByte(a + (p[3] / 255.0f) * (1 - a));
}

void FillRect(Image& image, int x0, int y0, int x1, int y1, const Eigen::Vector4f& rgba) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.w), y1 = std::min(y1, image.h);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) BlendPixel(image, x, y, rgba);
}

void DrawRectOutline(Image& image, int x0, int y0, int x1, int y1, const Eigen::Vector4f& rgba) {
  FillRect(image, x0, y0, x1, y0 + 1, rgba);
  FillRect(image, x0, y1 - 1, x1, y1, rgba);
  FillRect(image, x0, y0 + 1, x0 + 1, y1 - 1, rgba);
  FillRect(image, x1 - 1, y0 + 1, x1, y1 - 1, rgba);
}

namespace {

// calls f(x, y, pixel centre) for every pixel whose centre is within the padded box
template <typename F>
void ForPixelsNear(const Image& image, double xmin, double ymin, double xmax, double ymax, F f) {
  const int x0 = std::max(0, static_cast<int>(std::floor(xmin)));
  const int y0 = std::max(0, static_cast<int>(std::floor(ymin)));
  const int x1 = std::min(image.w - 1, static_cast<int>(std::ceil(xmax)));
  const int y1 = std::min(image.h - 1, static_cast<int>(std::ceil(ymax)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) f(x, y, Eigen::Vector2d(x + 0.5, y + 0.5));
}

float Coverage(double half_width, double distance) {
  return static_cast<float>(std::clamp(half_width + 0.5 - distance, 0.0, 1.0));
}

}  // namespace

void DrawLine(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_px,
              const Eigen::Vector4f& rgba) {
  if (!a.allFinite() || !b.allFinite() || !(width_px > 0)) return;
  // lines thinner than a pixel are drawn one pixel wide and fainter
  const double hw = std::max(width_px, 1.0) / 2;
  const float thin = static_cast<float>(std::min(width_px, 1.0));
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double pad = hw + 1;
  ForPixelsNear(image, std::min(a.x(), b.x()) - pad, std::min(a.y(), b.y()) - pad, std::max(a.x(), b.x()) + pad,
                std::max(a.y(), b.y()) + pad, [&](int x, int y, const Eigen::Vector2d& c) {
                  const double t = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
                  const float cov = Coverage(hw, (a + t * ab - c).norm());
                  if (cov > 0) BlendPixel(image, x, y, rgba, cov * thin);
                });
}

void FillDisc(Image& image, const Eigen::Vector2d& centre, double radius_px, const Eigen::Vector4f& rgba) {
  if (!centre.allFinite() || !(radius_px > 0)) return;
  const double pad = radius_px + 1;
  ForPixelsNear(image, centre.x() - pad, centre.y() - pad, centre.x() + pad, centre.y() + pad,
                [&](int x, int y, const Eigen::Vector2d& c) {
                  const float cov = Coverage(radius_px, (c - centre).norm());
                  if (cov > 0) BlendPixel(image, x, y, rgba, cov);
                });
}

void DrawRing(Image& image, const Eigen::Vector2d& centre, double radius_px, double width_px,
              const Eigen::Vector4f& rgba) {
  if (!centre.allFinite() || !(radius_px > 0) || !(width_px > 0)) return;
  const double pad = radius_px + width_px + 1;
  ForPixelsNear(image, centre.x() - pad, centre.y() - pad, centre.x() + pad, centre.y() + pad,
                [&](int x, int y, const Eigen::Vector2d& c) {
                  const float cov = Coverage(width_px / 2, std::abs((c - centre).norm() - radius_px));
                  if (cov > 0) BlendPixel(image, x, y, rgba, cov);
                });
}

void Blit(Image& dst, const Image& src, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(dst.w, x + src.w);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(dst.h, y + src.h); ++row)
    std::memcpy(dst.At(x0, row), src.At(x0 - x, row - y), static_cast<size_t>(x1 - x0) * 4);
}

}  // namespace render
