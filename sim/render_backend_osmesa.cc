// OSMesa (Mesa llvmpipe, software) implementation of RenderBackend.
#include <GL/osmesa.h>

#include <vector>

#include "core/error.h"
#include "sim/render_backend.h"

namespace foresight::sim {
namespace {

class OsMesaBackend final : public RenderBackend {
 public:
  OsMesaBackend(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
    // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer.
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    FS_CHECK(ctx_ != nullptr, "OSMesa: OSMesaCreateContextExt failed");
    MakeCurrent();
  }
  ~OsMesaBackend() override {
    ReleaseCurrent();
    OSMesaDestroyContext(ctx_);
  }
  void MakeCurrent() override {
    if (OSMesaGetCurrentContext() == ctx_) return;
    FS_CHECK(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_),
             "OSMesa: OSMesaMakeCurrent failed for a ", width_, "x", height_, " buffer");
  }
  void ReleaseCurrent() override {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  std::string Name() const override { return "osmesa"; }

 private:
  int width_, height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<RenderBackend> CreateRenderBackend(RenderBackendKind kind, int width, int height) {
  FS_CHECK(width > 0 && height > 0, "render backend: bad size ", width, "x", height);
  switch (kind) {
    case RenderBackendKind::kOsMesa:
      return std::make_unique<OsMesaBackend>(width, height);
  }
  throw Error("render backend: unknown kind");
}

}  // namespace foresight::sim
