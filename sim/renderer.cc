#include "sim/renderer.h"

#include <cstring>
#include <mutex>

#include "core/error.h"
#include "sim/mujoco_errors.h"

namespace foresight::sim {
namespace {

// MuJoCo loads GL function pointers process-wide inside mjr_makeContext; serialise context
// creation and destruction across threads.
std::mutex& ContextMutex() {
  static std::mutex mu;
  return mu;
}

}  // namespace

Renderer::Renderer(const Model& model, RenderOptions options) : model_(&model), options_(options) {
  InstallMujocoHandlers();
  FS_CHECK(options_.width > 0 && options_.height > 0 && options_.width <= 4096 &&
               options_.height <= 4096,
           "Renderer: bad image size ", options_.width, "x", options_.height);
  std::lock_guard<std::mutex> lock(ContextMutex());
  backend_ = CreateRenderBackend(options_.backend, options_.width, options_.height);
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&vopt_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model.raw(), &scene_, options_.max_geoms);
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  // mjr_makeContext sizes the offscreen FBO from vis.global.offwidth/offheight and its MSAA from
  // vis.quality.offsamples. A shallow copy (the arrays stay shared, read-only) lets each
  // Renderer size its FBO to its own image, whatever the XML says.
  mjModel sized = *model.raw();
  sized.vis.global.offwidth = options_.width;
  sized.vis.global.offheight = options_.height;
  sized.vis.quality.offsamples = options_.offscreen_samples;
  sized.vis.quality.shadowsize = 0;
  mjr_makeContext(&sized, &context_, mjFONTSCALE_50);
  if (options_.offscreen_fbo) {
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    FS_CHECK(context_.currentBuffer == mjFB_OFFSCREEN, "Renderer: offscreen buffer unavailable");
    // A smaller FBO would silently clip the image (build-notes.md section 7, gotcha 6).
    FS_CHECK(context_.offWidth >= options_.width && context_.offHeight >= options_.height,
             "Renderer: offscreen buffer ", context_.offWidth, "x", context_.offHeight,
             " is smaller than the image ", options_.width, "x", options_.height);
  } else {
    mjr_setBuffer(mjFB_WINDOW, &context_);
  }
  raw_.resize(static_cast<size_t>(options_.width) * options_.height * 3);
}

Renderer::~Renderer() {
  std::lock_guard<std::mutex> lock(ContextMutex());
  backend_->MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  backend_->ReleaseCurrent();
}

void Renderer::Render(const mjData* d, int camera_id, ImageU8* out) {
  const mjModel* m = model_->raw();
  FS_CHECK(camera_id >= 0 && camera_id < m->ncam, model_->source_name(), ": camera id ", camera_id,
           " out of range (model has ", m->ncam, " cameras)");
  backend_->MakeCurrent();
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  // mjv_updateScene takes a non-const mjData but only reads it when no perturbation is given.
  mjv_updateScene(m, const_cast<mjData*>(d), &vopt_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(raw_.data(), nullptr, viewport, &context_);

  out->width = options_.width;
  out->height = options_.height;
  out->channels = 3;
  const size_t row_bytes = static_cast<size_t>(options_.width) * 3;
  out->pixels.resize(row_bytes * options_.height);
  for (int y = 0; y < options_.height; ++y) {
    std::memcpy(out->Row(y), raw_.data() + (options_.height - 1 - y) * row_bytes, row_bytes);
  }
}

ImageU8 Renderer::Render(const mjData* d, int camera_id) {
  ImageU8 out;
  Render(d, camera_id, &out);
  return out;
}

ImageU8 Renderer::Render(const mjData* d, const std::string& camera_name) {
  return Render(d, model_->RequireId(mjOBJ_CAMERA, camera_name));
}

}  // namespace foresight::sim
