// Where OpenGL comes from: the interface a Renderer needs from a GL context provider.
//
// A backend owns one GL context (and, if it needs one, its default framebuffer) usable by one
// thread at a time. MuJoCo's mjr_* calls then do the drawing and mjr_readPixels reads the
// pixels back, identically for every backend. Two backends:
//   osmesa  Mesa's OSMesa (llvmpipe on the CPU): the default, and what CI runs;
//   egl     EGL on an EGL device (EGL_EXT_platform_device) without a window system: an NVIDIA
//           GPU through its driver, or Mesa's llvmpipe where no GPU is (libegl-mesa0).
// One process renders with one of them (sim/gl_library.h says why); FORESIGHT_GL picks it.
#ifndef FORESIGHT_SIM_RENDER_BACKEND_H_
#define FORESIGHT_SIM_RENDER_BACKEND_H_

#include <memory>
#include <string>

namespace foresight::sim {

enum class RenderBackendKind { kOsMesa, kEgl };

std::string RenderBackendName(RenderBackendKind kind);  // "osmesa" or "egl"

// "osmesa" or "egl"; throws foresight::Error naming `where` and the value otherwise.
RenderBackendKind ParseRenderBackend(const std::string& name, const std::string& where);

// The environment variable FORESIGHT_GL (osmesa | egl), default osmesa. FORESIGHT_EGL_DEVICE
// (default 0) picks the EGL device when there are several.
RenderBackendKind DefaultRenderBackend();

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  // Makes the context current on the calling thread (cheap when it already is).
  virtual void MakeCurrent() = 0;
  // Releases the context from the calling thread, if current.
  virtual void ReleaseCurrent() = 0;
  virtual std::string Name() const = 0;
};

// Creates a context whose default framebuffer is at least width x height pixels, and makes it
// current on the calling thread. Throws Error when the backend is unavailable.
std::unique_ptr<RenderBackend> CreateRenderBackend(RenderBackendKind kind, int width, int height);

// Per-backend factories (render_backend_osmesa.cc, render_backend_egl.cc).
std::unique_ptr<RenderBackend> CreateOsMesaBackend(int width, int height);
std::unique_ptr<RenderBackend> CreateEglBackend(int width, int height);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_RENDER_BACKEND_H_
