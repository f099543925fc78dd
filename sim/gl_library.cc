#include "sim/gl_library.h"

#include <dlfcn.h>

#include <mutex>

#include "core/error.h"

namespace foresight::sim {
namespace {

struct Loaded {
  std::mutex mu;
  bool any = false;
  RenderBackendKind kind = RenderBackendKind::kOsMesa;
  void* handle = nullptr;
};

Loaded& State() {
  static Loaded s;
  return s;
}

const char* LibraryFile(RenderBackendKind kind) {
  return kind == RenderBackendKind::kEgl ? "libEGL.so.1" : "libOSMesa.so.8";
}

}  // namespace

void LoadGlLibrary(RenderBackendKind kind) {
  Loaded& s = State();
  std::lock_guard<std::mutex> lock(s.mu);
  if (s.any) {
    FS_CHECK(s.kind == kind, "render backend '", RenderBackendName(kind),
             "' asked for, but this process already renders with '", RenderBackendName(s.kind),
             "' (one GL provider per process: MuJoCo binds its GL functions process-wide)");
    return;
  }
  void* h = dlopen(LibraryFile(kind), RTLD_NOW | RTLD_GLOBAL);
  if (h == nullptr) {
    const char* why = dlerror();
    throw Error(StrCat("render backend '", RenderBackendName(kind), "': cannot load ",
                       LibraryFile(kind), ": ", why ? why : "unknown error",
                       kind == RenderBackendKind::kEgl
                           ? " (install libegl1 and a vendor: libegl-mesa0, or NVIDIA's driver)"
                           : " (install libosmesa6)"));
  }
  s.any = true;
  s.kind = kind;
  s.handle = h;
}

void* GlSymbol(RenderBackendKind kind, const std::string& name) {
  Loaded& s = State();
  std::lock_guard<std::mutex> lock(s.mu);
  FS_CHECK(s.any && s.kind == kind, "GlSymbol(", name, "): ", LibraryFile(kind), " not loaded");
  void* p = dlsym(s.handle, name.c_str());
  FS_CHECK(p != nullptr, LibraryFile(kind), ": no symbol ", name);
  return p;
}

}  // namespace foresight::sim
