// Renderer: off-screen RGB images of a named camera.
//
// Image convention (all foresight images, see core/types.h): RGB, row-major HWC, top row first,
// upright and unmirrored: pixel (0, 0) is the top-left of what the camera sees, as a photo
// shows it. (mjr_readPixels returns OpenGL's bottom-row-first order; Renderer flips rows only.
// LIBERO/openpi feed policies img[::-1, ::-1] of the raw buffer, i.e. a 180-degree rotation of
// the raw buffer = the upright view mirrored left-right; foresight uses the upright view for both
// data generation and evaluation, so no mirroring anywhere.)
//
// Speed settings (build-notes.md section 4, row E): the offscreen framebuffer is sized to the
// image, no multisampling, no shadows, no reflections, no depth read-back. A Renderer owns a GL
// context: use it from one thread at a time (each worker thread makes its own Renderer).
#ifndef FORESIGHT_SIM_RENDERER_H_
#define FORESIGHT_SIM_RENDERER_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "sim/model.h"
#include "sim/render_backend.h"

namespace foresight::sim {

struct RenderOptions {
  int width = 224;                                     // image width, px
  int height = 224;                                    // image height, px
  RenderBackendKind backend = DefaultRenderBackend();  // FORESIGHT_GL, default osmesa
  // Draw into MuJoCo's offscreen FBO (true) or the backend's default framebuffer (false).
  bool offscreen_fbo = true;
  // MSAA samples of the offscreen FBO. 0 (default): aliased but ~2x cheaper on llvmpipe.
  int offscreen_samples = 0;
  int max_geoms = 4000;  // mjvScene capacity
};

class Renderer {
 public:
  // Creates the GL context and uploads the model's meshes and textures (~0.2 s with OSMesa).
  explicit Renderer(const Model& model, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders camera `camera_id` (a model camera id) for the state in `d` into `out`
  // (resized to width x height x 3 if needed). `d` must have current kinematics.
  void Render(const mjData* d, int camera_id, ImageU8* out);
  ImageU8 Render(const mjData* d, int camera_id);
  // By camera name; throws Error if the model has no such camera.
  ImageU8 Render(const mjData* d, const std::string& camera_name);

  int width() const { return options_.width; }
  int height() const { return options_.height; }
  const Model& model() const { return *model_; }

 private:
  const Model* model_;
  RenderOptions options_;
  std::unique_ptr<RenderBackend> backend_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption vopt_;
  mjrContext context_;
  std::vector<unsigned char> raw_;  // bottom-row-first read-back buffer
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_RENDERER_H_
