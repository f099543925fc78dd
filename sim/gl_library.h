// The process's OpenGL provider library, loaded on demand.
//
// MuJoCo 2.2's GL loader (mjr_makeContext) takes the first of eglGetProcAddress,
// OSMesaGetProcAddress, glXGetProcAddressARB it finds in the process's global scope
// (build-notes.md section 3). So a process may hold exactly one provider: nothing links
// libOSMesa or libEGL, and the first render backend created dlopens its own library with
// RTLD_GLOBAL before MuJoCo looks. Asking for the other kind later in the same process is an
// error, not a silent mix. A process that never renders loads neither (the GPU machine then
// needs neither carried).
#ifndef FORESIGHT_SIM_GL_LIBRARY_H_
#define FORESIGHT_SIM_GL_LIBRARY_H_

#include <string>

#include "sim/render_backend.h"

namespace foresight::sim {

// Loads the library of `kind` (libOSMesa.so.8 or libEGL.so.1) once per process; throws
// foresight::Error naming the library when it cannot be loaded, or when the process already
// loaded the other kind.
void LoadGlLibrary(RenderBackendKind kind);

// Address of `name` in the loaded library of `kind` (LoadGlLibrary first); throws if missing.
void* GlSymbol(RenderBackendKind kind, const std::string& name);

// Typed GlSymbol: `auto f = GlFunction<decltype(&OSMesaMakeCurrent)>(kind, "OSMesaMakeCurrent")`.
template <typename F>
F GlFunction(RenderBackendKind kind, const std::string& name) {
  return reinterpret_cast<F>(GlSymbol(kind, name));
}

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_GL_LIBRARY_H_
