// Where OpenGL comes from: the interface a Renderer needs from a GL context provider.
//
// A backend owns one GL context (and, if it needs one, its default framebuffer) usable by one
// thread at a time. MuJoCo's mjr_* calls then do the drawing and mjr_readPixels reads the
// pixels back, identically for every backend. Only OSMesa (CPU, llvmpipe) is implemented; an EGL
// backend for GPU machines would be one more class and one more RenderBackendKind, with no
// change to Renderer or its callers. (Never link libEGL into an OSMesa process:
// build-notes.md section 3.)
#ifndef FORESIGHT_SIM_RENDER_BACKEND_H_
#define FORESIGHT_SIM_RENDER_BACKEND_H_

#include <memory>
#include <string>

namespace foresight::sim {

enum class RenderBackendKind { kOsMesa };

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

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_RENDER_BACKEND_H_
