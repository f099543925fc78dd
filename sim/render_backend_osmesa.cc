// OSMesa (Mesa llvmpipe, software) implementation of RenderBackend. libOSMesa is loaded at
// run time (sim/gl_library.h), so its functions come through GlFunction.
#include <GL/osmesa.h>

#include <vector>

#include "core/error.h"
#include "sim/gl_library.h"
#include "sim/render_backend.h"

namespace foresight::sim {
namespace {

constexpr RenderBackendKind kKind = RenderBackendKind::kOsMesa;

struct OsMesaApi {
  decltype(&OSMesaCreateContextExt) create;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaGetCurrentContext) get_current;
  decltype(&OSMesaDestroyContext) destroy;
};

const OsMesaApi& Api() {
  static const OsMesaApi api = [] {
    LoadGlLibrary(kKind);
    return OsMesaApi{
        GlFunction<decltype(&OSMesaCreateContextExt)>(kKind, "OSMesaCreateContextExt"),
        GlFunction<decltype(&OSMesaMakeCurrent)>(kKind, "OSMesaMakeCurrent"),
        GlFunction<decltype(&OSMesaGetCurrentContext)>(kKind, "OSMesaGetCurrentContext"),
        GlFunction<decltype(&OSMesaDestroyContext)>(kKind, "OSMesaDestroyContext")};
  }();
  return api;
}

class OsMesaBackend final : public RenderBackend {
 public:
  OsMesaBackend(int width, int height)
      : api_(Api()),
        width_(width),
        height_(height),
        buffer_(static_cast<size_t>(width) * height * 4) {
    // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer.
    ctx_ = api_.create(OSMESA_RGBA, 24, 8, 0, nullptr);
    FS_CHECK(ctx_ != nullptr, "OSMesa: OSMesaCreateContextExt failed");
    MakeCurrent();
  }
  ~OsMesaBackend() override {
    ReleaseCurrent();
    api_.destroy(ctx_);
  }
  void MakeCurrent() override {
    if (api_.get_current() == ctx_) return;
    FS_CHECK(api_.make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_),
             "OSMesa: OSMesaMakeCurrent failed for a ", width_, "x", height_, " buffer");
  }
  void ReleaseCurrent() override {
    if (api_.get_current() == ctx_) api_.make_current(nullptr, nullptr, 0, 0, 0);
  }
  std::string Name() const override { return "osmesa"; }

 private:
  const OsMesaApi& api_;
  int width_, height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<RenderBackend> CreateOsMesaBackend(int width, int height) {
  return std::make_unique<OsMesaBackend>(width, height);
}

}  // namespace foresight::sim
