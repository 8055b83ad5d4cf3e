#include "render/renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace render {

namespace {

using Eigen::Vector3d;
using core::InputError;

// the process's one OSMesa context; never destroyed, since Mesa tears itself down at exit
struct GlContext {
  std::mutex mutex;
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;
  int width = 0, height = 0;
};

GlContext& Context() {
  static GlContext* context = [] {
    // one rasteriser thread unless the user chose otherwise (workers already fill every core)
    setenv("LP_NUM_THREADS", "1", 0);
    auto* c = new GlContext;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    c->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    // older Mesa without a 3.3 compatibility profile: any RGBA context with depth will do
    if (!c->ctx) c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!c->ctx) throw std::runtime_error("render: OSMesa could not create a GL context");
    return c;
  }();
  return *context;
}

struct Batch {
  std::vector<float> xyz, rgba;
  bool translucent = false;
  void Add(const Vector3d& p, const Eigen::Vector4f& c) {
    xyz.insert(xyz.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    rgba.insert(rgba.end(), {c[0], c[1], c[2], c[3]});
    translucent = translucent || c[3] < 1;
  }
  void Draw() const {
    if (xyz.empty()) return;
    if (translucent) glEnable(GL_BLEND);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    glColorPointer(4, GL_FLOAT, 0, rgba.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyz.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_BLEND);
  }
};

void ValidateScene(const Scene& scene) {
  auto finite_colour = [](const Eigen::Vector4f& c) { return c.allFinite(); };
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshInstance& m = scene.meshes[i];
    const std::string what = "render scene: mesh instance " + std::to_string(i);
    if (!m.mesh) throw InputError(what + ": no mesh");
    const robot_models::TriangleMesh& t = *m.mesh;
    if (t.normals.size() != t.positions.size())
      throw InputError(what + ": " + std::to_string(t.normals.size()) + " normals for " +
                       std::to_string(t.positions.size()) + " positions (expected one per vertex)");
    if (t.indices.size() % 3 != 0) throw InputError(what + ": index count is not a multiple of 3");
    if (!t.indices.empty() && *std::max_element(t.indices.begin(), t.indices.end()) >= t.positions.size())
      throw InputError(what + ": vertex index out of range");
    if (!m.X_WM.matrix().allFinite() || !m.scale.allFinite() || !finite_colour(m.rgba))
      throw InputError(what + ": pose, scale or colour is not finite");
  }
  for (size_t i = 0; i < scene.polylines.size(); ++i) {
    const Polyline& l = scene.polylines[i];
    if (!(l.width_px > 0) || !std::isfinite(l.width_px) || !finite_colour(l.rgba))
      throw InputError("render scene: polyline " + std::to_string(i) + ": width_px (expected > 0) or colour");
    for (const Vector3d& p : l.points_W)
      if (!p.allFinite()) throw InputError("render scene: polyline " + std::to_string(i) + ": point not finite");
  }
  for (size_t i = 0; i < scene.markers.size(); ++i) {
    const PointMarker& m = scene.markers[i];
    if (!m.p_W.allFinite() || !(m.size_px > 0) || !std::isfinite(m.size_px) || !finite_colour(m.rgba))
      throw InputError("render scene: marker " + std::to_string(i) + ": position, size_px (> 0) or colour");
  }
  for (size_t i = 0; i < scene.flats.size(); ++i) {
    const FlatPolygon& f = scene.flats[i];
    if (f.points_W.size() < 3 || !finite_colour(f.rgba))
      throw InputError("render scene: flat polygon " + std::to_string(i) + ": expected >= 3 points and a colour");
    for (const Vector3d& p : f.points_W)
      if (!p.allFinite()) throw InputError("render scene: flat polygon " + std::to_string(i) + ": point not finite");
  }
}

// camera-facing geometry needs the camera's frame and the world size of a pixel
struct ScreenFrame {
  const Camera& camera;
  int w, h;
  Vector3d right, up, forward;
  Vector3d ViewDir(const Vector3d& p) const {
    return camera.orthographic ? forward : (p - camera.eye).normalized();
  }
  double HalfWidth(const Vector3d& p, double width_px) const {
    return 0.5 * width_px * PixelSizeAt(camera, w, h, p);
  }
};

// a polyline as a strip of quads facing the camera, mitred at the joints
void AddRibbon(const Polyline& line, const ScreenFrame& sf, Batch& out) {
  std::vector<Vector3d> pts;
  for (const Vector3d& p : line.points_W)
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  if (pts.size() < 2) return;
  auto side = [&](const Vector3d& a, const Vector3d& b, const Vector3d& at) {
    const Vector3d s = (b - a).cross(sf.ViewDir(at));
    // a segment pointing at the eye has no side: use the screen's right
    return s.norm() > 1e-12 ? Vector3d(s.normalized()) : sf.right;
  };
  std::vector<Vector3d> offset(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vector3d n_prev = i > 0 ? side(pts[i - 1], pts[i], pts[i]) : side(pts[i], pts[i + 1], pts[i]);
    const Vector3d n_next = i + 1 < pts.size() ? side(pts[i], pts[i + 1], pts[i]) : n_prev;
    Vector3d n = n_prev + n_next;
    n = n.norm() > 1e-6 ? Vector3d(n.normalized()) : n_next;
    const double miter = 1 / std::max(n.dot(n_next), 0.5);  // at most twice as wide at sharp turns
    offset[i] = n * (sf.HalfWidth(pts[i], line.width_px) * miter);
  }
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vector3d a0 = pts[i] - offset[i], a1 = pts[i] + offset[i];
    const Vector3d b0 = pts[i + 1] - offset[i + 1], b1 = pts[i + 1] + offset[i + 1];
    for (const Vector3d* p : {&a0, &b0, &b1, &a0, &b1, &a1}) out.Add(*p, line.rgba);
  }
}

// a round dot facing the camera, pulled toward the eye by its radius so it sits in front of its line
void AddDot(const PointMarker& m, const ScreenFrame& sf, Batch& out) {
  constexpr int kSegments = 20;
  const double r = sf.HalfWidth(m.p_W, m.size_px);
  const Vector3d c = m.p_W - sf.ViewDir(m.p_W) * r;
  for (int k = 0; k < kSegments; ++k) {
    const double a0 = 2 * M_PI * k / kSegments, a1 = 2 * M_PI * (k + 1) / kSegments;
    out.Add(c, m.rgba);
    out.Add(c + r * (std::cos(a0) * sf.right + std::sin(a0) * sf.up), m.rgba);
    out.Add(c + r * (std::cos(a1) * sf.right + std::sin(a1) * sf.up), m.rgba);
  }
}

void DrawMesh(const MeshInstance& m, const Eigen::Matrix4d& view) {
  const robot_models::TriangleMesh& t = *m.mesh;
  if (t.indices.empty()) return;
  Eigen::Affine3d model = Eigen::Affine3d(m.X_WM.matrix());
  model.scale(m.scale);
  const Eigen::Matrix4d mv = view * model.matrix();
  glLoadMatrixd(mv.data());
  glColor4fv(m.rgba.data());
  glVertexPointer(3, GL_FLOAT, 0, t.positions.data());
  glNormalPointer(GL_FLOAT, 0, t.normals.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(t.indices.size()), GL_UNSIGNED_INT, t.indices.data());
}

// the common 2×2 box filter, two channels at a time in 16-bit lanes of a 32-bit word
// (four 8-bit samples sum to at most 1020, so lanes never overflow); rounds half up
void DownsampleBy2(const uint8_t* buffer, int bw, int bh, Image& out) {
  constexpr uint32_t kMask = 0x00FF00FF, kHalf = 0x00020002;
  auto load = [](const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  };
  for (int y = 0; y < out.h; ++y) {
    const uint8_t* row0 = buffer + static_cast<size_t>(bh - 1 - 2 * y) * bw * 4;
    const uint8_t* row1 = buffer + static_cast<size_t>(bh - 2 - 2 * y) * bw * 4;
    uint8_t* dst = out.At(0, y);
    for (int x = 0; x < out.w; ++x) {
      const uint32_t a = load(row0 + 8 * x), b = load(row0 + 8 * x + 4);
      const uint32_t c = load(row1 + 8 * x), d = load(row1 + 8 * x + 4);
      const uint32_t even = (a & kMask) + (b & kMask) + (c & kMask) + (d & kMask);
      const uint32_t odd = ((a >> 8) & kMask) + ((b >> 8) & kMask) + ((c >> 8) & kMask) + ((d >> 8) & kMask);
      const uint32_t px = (((even + kHalf) >> 2) & kMask) | ((((odd + kHalf) >> 2) & kMask) << 8);
      std::memcpy(dst + 4 * x, &px, 4);
    }
  }
}

}  // namespace

Renderer::Renderer(const RenderOptions& options) : options_(options) {
  if (options.supersample < 1 || options.supersample > 4)
    throw InputError("render options: supersample = " + std::to_string(options.supersample) + " (expected 1..4)");
  if (!options.light_dir_W.allFinite() || options.light_dir_W.norm() < 1e-9)
    throw InputError("render options: light_dir_W (expected a finite non-zero direction)");
}

Image Renderer::Render(const Scene& scene, const Camera& camera, int w, int h) const {
  constexpr int kMaxSize = 4096;
  if (w < 1 || h < 1 || w > kMaxSize || h > kMaxSize)
    throw InputError("render: image size " + std::to_string(w) + "x" + std::to_string(h) + " (expected 1..4096)");
  CheckCamera(camera);
  ValidateScene(scene);
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "mesh arrays must be tightly packed");

  // camera-facing geometry is built on the CPU in world coordinates
  const Eigen::Matrix4d view = ViewMatrix(camera);
  const ScreenFrame sf{camera, w, h, view.block<1, 3>(0, 0).transpose(), view.block<1, 3>(1, 0).transpose(),
                       -view.block<1, 3>(2, 0).transpose()};
  Batch flats, lines;
  for (const FlatPolygon& f : scene.flats)
    for (size_t k = 1; k + 1 < f.points_W.size(); ++k)
      for (size_t i : {size_t{0}, k, k + 1}) flats.Add(f.points_W[i], f.rgba);
  for (const Polyline& l : scene.polylines) AddRibbon(l, sf, lines);
  for (const PointMarker& m : scene.markers) AddDot(m, sf, lines);

  const int ss = options_.supersample, bw = w * ss, bh = h * ss;
  GlContext& gl = Context();
  std::lock_guard<std::mutex> lock(gl.mutex);
  // re-binding the buffer costs a framebuffer rebuild, so only on a size change or a new thread
  if (gl.width != bw || gl.height != bh || OSMesaGetCurrentContext() != gl.ctx) {
    gl.buffer.assign(static_cast<size_t>(bw) * bh * 4, 0);
    if (!OSMesaMakeCurrent(gl.ctx, gl.buffer.data(), GL_UNSIGNED_BYTE, bw, bh)) {
      gl.width = gl.height = 0;
      throw std::runtime_error("render: OSMesaMakeCurrent failed for " + std::to_string(bw) + "x" +
                               std::to_string(bh));
    }
    gl.width = bw, gl.height = bh;
  }

  glViewport(0, 0, bw, bh);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d proj = ProjectionMatrix(camera, w, h);
  glLoadMatrixd(proj.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  // a directional light set under the view matrix stays fixed in the world
  const Eigen::Vector3f l = options_.light_dir_W.normalized().cast<float>();
  const float light_pos[4] = {l.x(), l.y(), l.z(), 0};
  const float amb[4] = {options_.ambient, options_.ambient, options_.ambient, 1};
  const float dif[4] = {options_.diffuse, options_.diffuse, options_.diffuse, 1};
  const float none[4] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // mesh winding is not trusted
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);  // meshes may be scaled
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);

  // 1. ground markings, painter-style: they all lie on z ≈ 0, so depth would only make them fight
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  flats.Draw();

  // 2. opaque meshes
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_LIGHTING);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const MeshInstance& m : scene.meshes)
    if (m.rgba[3] >= 1) DrawMesh(m, view);
  glDisableClientState(GL_NORMAL_ARRAY);

  // 3. lines and markers (in world coordinates)
  glDisable(GL_LIGHTING);
  glLoadMatrixd(view.data());
  lines.Draw();

  // 4. translucent meshes, over everything opaque, without hiding each other
  glEnable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const MeshInstance& m : scene.meshes)
    if (m.rgba[3] < 1) DrawMesh(m, view);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glFinish();

  // box filter down; the GL buffer's row 0 is the bottom
  Image out;
  out.w = w, out.h = h;
  out.rgba.resize(static_cast<size_t>(w) * h * 4);
  if (ss == 2) {
    DownsampleBy2(gl.buffer.data(), bw, bh, out);
  } else {
    const unsigned n = static_cast<unsigned>(ss * ss);
    std::vector<unsigned> sums(static_cast<size_t>(w) * 4);
    for (int y = 0; y < h; ++y) {
      std::fill(sums.begin(), sums.end(), 0u);
      for (int dy = 0; dy < ss; ++dy) {
        const uint8_t* src = &gl.buffer[static_cast<size_t>(bh - 1 - (y * ss + dy)) * bw * 4];
        for (int x = 0; x < w; ++x)
          for (int dx = 0; dx < ss; ++dx)
            for (int c = 0; c < 4; ++c) sums[x * 4 + c] += src[(x * ss + dx) * 4 + c];
      }
      uint8_t* dst = out.At(0, y);
      for (size_t i = 0; i < sums.size(); ++i) dst[i] = static_cast<uint8_t>((sums[i] + n / 2) / n);
    }
  }
  return out;
}

double BenchRenderFps(const Scene& scene, const Camera& camera, int w, int h, int frames) {
  if (frames < 1) throw InputError("render bench: frames = " + std::to_string(frames) + " (expected >= 1)");
  const Renderer renderer;
  renderer.Render(scene, camera, w, h);  // context creation and shader compilation
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) renderer.Render(scene, camera, w, h);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return frames / elapsed.count();
}

}  // namespace render
