#pragma once
// Offscreen rasteriser for Scene: Mesa's OSMesa (llvmpipe, software) through the OpenGL
// compatibility profile's fixed-function pipeline, no display needed. One GL context per process,
// created lazily on the first Render and shared by all Renderers (calls are serialised by a mutex).
//
// Threads: llvmpipe would start one rasteriser thread per core. Since kicklab runs one worker process
// per core, the first Render sets LP_NUM_THREADS=1 unless the user has already set it; export
// LP_NUM_THREADS=N before starting a lone render job to use N threads.
//
// Antialiasing: the scene is drawn at `supersample` times the output size and box-filtered down.
// Lighting: one directional light plus ambient on meshes; flat shapes, lines and markers are unlit.
#include <Eigen/Core>

#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace render {

struct RenderOptions {
  int supersample = 2;  // 1..4; the GL image is supersample² times larger
  Eigen::Vector3d light_dir_W = Eigen::Vector3d(0.35, -0.45, 1.0).normalized();  // toward the light
  float ambient = 0.42f;  // light intensities, [0,1]
  float diffuse = 0.62f;
};

class Renderer {
 public:
  explicit Renderer(const RenderOptions& options = RenderOptions());
  // an image of w×h pixels (1..4096 each). Throws core::InputError on a bad size, camera or
  // scene item (a mesh without data or with an index out of range, a non-finite pose, ...).
  Image Render(const Scene& scene, const Camera& camera, int w, int h) const;
  const RenderOptions& options() const { return options_; }

 private:
  RenderOptions options_;
};

// Render calls per wall-clock second over `frames` renders (after one warm-up render), excluding
// any PNG encoding or writing
double BenchRenderFps(const Scene& scene, const Camera& camera, int w, int h, int frames);

}  // namespace render
