#include "sim/render_backend.h"

#include <cstdlib>

#include "core/error.h"

namespace foresight::sim {

std::string RenderBackendName(RenderBackendKind kind) {
  return kind == RenderBackendKind::kEgl ? "egl" : "osmesa";
}

RenderBackendKind ParseRenderBackend(const std::string& name, const std::string& where) {
  if (name == "osmesa") return RenderBackendKind::kOsMesa;
  if (name == "egl") return RenderBackendKind::kEgl;
  throw Error(StrCat(where, ": unknown render backend '", name, "' (expected osmesa or egl)"));
}

RenderBackendKind DefaultRenderBackend() {
  const char* v = std::getenv("FORESIGHT_GL");
  if (v == nullptr || *v == '\0') return RenderBackendKind::kOsMesa;
  return ParseRenderBackend(v, "environment variable FORESIGHT_GL");
}

std::unique_ptr<RenderBackend> CreateRenderBackend(RenderBackendKind kind, int width, int height) {
  FS_CHECK(width > 0 && height > 0, "render backend: bad size ", width, "x", height);
  switch (kind) {
    case RenderBackendKind::kOsMesa:
      return CreateOsMesaBackend(width, height);
    case RenderBackendKind::kEgl:
      return CreateEglBackend(width, height);
  }
  throw Error("render backend: unknown kind");
}

}  // namespace foresight::sim
