#pragma once
// Image: an 8-bit RGBA picture, row 0 at the top, and the PNG writer. Plus the few software drawing
// primitives (rectangles, antialiased lines and discs, image copies) the charts and text use.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace render {

struct Image {
  int w = 0, h = 0;           // pixels
  std::vector<uint8_t> rgba;  // w * h * 4 bytes, row-major from the top-left pixel

  Image() = default;
  Image(int width, int height, const Eigen::Vector4f& fill = Eigen::Vector4f(0, 0, 0, 1));
  uint8_t* At(int x, int y) { return &rgba[(static_cast<size_t>(y) * w + x) * 4]; }
  const uint8_t* At(int x, int y) const { return &rgba[(static_cast<size_t>(y) * w + x) * 4]; }
};

// colour in [0,1] to bytes (rounded, clamped)
uint8_t ToByte(float c);

// PNG bytes of the image: 8-bit RGBA, fixed settings (zlib level 6, all row filters, no time or text
// chunks), so equal images give equal bytes. Throws core::InputError if the image's size and
// buffer disagree.
std::vector<uint8_t> EncodePng(const Image& image);

// Writes the PNG with core::WriteFileAtomically (a temporary file in the same folder, fsynced and
// renamed over `path`), so a failure leaves no partial file, and like every file kicklab writes it
// does nothing while core::FileWritesEnabled() is false (the non-output ranks under mpirun).
// Throws core::InputError naming the path when it cannot be written.
void WritePng(const std::string& path, const Image& image);

// software drawing; all coordinates in pixels with (0,0) the top-left corner of the top-left pixel,
// so pixel (i, j) has its centre at (i + 0.5, j + 0.5). Everything clips to the image and blends with
// the colour's alpha.
void BlendPixel(Image& image, int x, int y, const Eigen::Vector4f& rgba, float coverage = 1.0f);
void FillRect(Image& image, int x0, int y0, int x1, int y1, const Eigen::Vector4f& rgba);  // [x0,x1)×[y0,y1)
void DrawRectOutline(Image& image, int x0, int y0, int x1, int y1, const Eigen::Vector4f& rgba);
void DrawLine(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_px,
              const Eigen::Vector4f& rgba);
void FillDisc(Image& image, const Eigen::Vector2d& centre, double radius_px, const Eigen::Vector4f& rgba);
void DrawRing(Image& image, const Eigen::Vector2d& centre, double radius_px, double width_px,
              const Eigen::Vector4f& rgba);
// copies src into dst with src's top-left pixel at (x, y), clipped
void Blit(Image& dst, const Image& src, int x, int y);

}  // namespace render
