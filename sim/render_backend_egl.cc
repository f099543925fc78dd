// EGL implementation of RenderBackend: an OpenGL context on an EGL device with a pbuffer
// surface, no window system. libEGL (glvnd) is loaded at run time (sim/gl_library.h); the few
// EGL types and enums used are declared here, so building needs no EGL headers.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "sim/gl_library.h"
#include "sim/render_backend.h"

namespace foresight::sim {
namespace {

// EGL 1.5 and EGL_EXT_platform_device (Khronos registry values).
using EGLDisplay = void*;
using EGLConfig = void*;
using EGLContext = void*;
using EGLSurface = void*;
using EGLDeviceEXT = void*;
using EGLint = std::int32_t;
using EGLBoolean = unsigned int;
using EGLenum = unsigned int;
constexpr EGLint kNone = 0x3038, kSurfaceType = 0x3033, kPbufferBit = 0x0001,
                 kRenderableType = 0x3040, kOpenGlBit = 0x0008, kRedSize = 0x3024,
                 kGreenSize = 0x3023, kBlueSize = 0x3022, kAlphaSize = 0x3021, kDepthSize = 0x3025,
                 kStencilSize = 0x3026, kWidth = 0x3057, kHeight = 0x3056;
constexpr EGLenum kOpenGlApi = 0x30A2, kPlatformDeviceExt = 0x313F, kVendor = 0x3053;

constexpr RenderBackendKind kKind = RenderBackendKind::kEgl;

struct EglApi {
  void* (*get_proc)(const char*);
  EGLint (*get_error)();
  EGLBoolean (*initialize)(EGLDisplay, EGLint*, EGLint*);
  EGLBoolean (*choose_config)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*);
  EGLBoolean (*bind_api)(EGLenum);
  EGLContext (*create_context)(EGLDisplay, EGLConfig, EGLContext, const EGLint*);
  EGLSurface (*create_pbuffer)(EGLDisplay, EGLConfig, const EGLint*);
  EGLBoolean (*make_current)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
  EGLContext (*get_current_context)();
  EGLBoolean (*destroy_context)(EGLDisplay, EGLContext);
  EGLBoolean (*destroy_surface)(EGLDisplay, EGLSurface);
  const char* (*query_string)(EGLDisplay, EGLint);
  EGLDisplay display = nullptr;  // of the chosen device, initialised once per process
  EGLConfig config = nullptr;
  std::string vendor;
};

template <typename F>
void Get(F* f, const char* name) {
  *f = GlFunction<F>(kKind, name);
}

std::string ErrorHex(const EglApi& api) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%04x", static_cast<unsigned>(api.get_error()));
  return b;
}

// Never terminated: eglTerminate at exit races other threads' contexts, and the process ends.
const EglApi& Api() {
  static const EglApi api = [] {
    LoadGlLibrary(kKind);
    EglApi a;
    Get(&a.get_proc, "eglGetProcAddress");
    Get(&a.get_error, "eglGetError");
    Get(&a.initialize, "eglInitialize");
    Get(&a.choose_config, "eglChooseConfig");
    Get(&a.bind_api, "eglBindAPI");
    Get(&a.create_context, "eglCreateContext");
    Get(&a.create_pbuffer, "eglCreatePbufferSurface");
    Get(&a.make_current, "eglMakeCurrent");
    Get(&a.get_current_context, "eglGetCurrentContext");
    Get(&a.destroy_context, "eglDestroyContext");
    Get(&a.destroy_surface, "eglDestroySurface");
    Get(&a.query_string, "eglQueryString");
    using QueryDevices = EGLBoolean (*)(EGLint, EGLDeviceEXT*, EGLint*);
    using PlatformDisplay = EGLDisplay (*)(EGLenum, void*, const EGLint*);
    auto query = reinterpret_cast<QueryDevices>(a.get_proc("eglQueryDevicesEXT"));
    auto platform = reinterpret_cast<PlatformDisplay>(a.get_proc("eglGetPlatformDisplayEXT"));
    FS_CHECK(query && platform,
             "EGL: no EGL_EXT_device_enumeration / EGL_EXT_platform_device in libEGL");
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    FS_CHECK(query(16, devices, &n) && n > 0, "EGL: eglQueryDevicesEXT found no device (",
             ErrorHex(a), ")");
    const char* env = std::getenv("FORESIGHT_EGL_DEVICE");
    const int index = env && *env ? std::atoi(env) : 0;
    FS_CHECK(index >= 0 && index < n, "environment variable FORESIGHT_EGL_DEVICE: device ",
             env ? env : "", " out of range (", n, " EGL device(s))");
    a.display = platform(kPlatformDeviceExt, devices[index], nullptr);
    EGLint major = 0, minor = 0;
    FS_CHECK(a.display && a.initialize(a.display, &major, &minor), "EGL: eglInitialize failed on ",
             "device ", index, " (", ErrorHex(a), ")");
    const EGLint attrs[] = {kSurfaceType, kPbufferBit, kRenderableType, kOpenGlBit, kRedSize,   8,
                            kGreenSize,   8,           kBlueSize,       8,          kAlphaSize, 8,
                            kDepthSize,   24,          kStencilSize,    8,          kNone};
    EGLint found = 0;
    FS_CHECK(a.choose_config(a.display, attrs, &a.config, 1, &found) && found == 1,
             "EGL: no RGBA8 / depth 24 / stencil 8 OpenGL pbuffer config (", ErrorHex(a), ")");
    FS_CHECK(a.bind_api(kOpenGlApi), "EGL: eglBindAPI(EGL_OPENGL_API) failed");
    const char* vendor = a.query_string(a.display, kVendor);
    a.vendor = vendor ? vendor : "?";
    return a;
  }();
  return api;
}

class EglBackend final : public RenderBackend {
 public:
  EglBackend(int width, int height) : api_(Api()) {
    // eglBindAPI is per thread: a context made on another thread than the first needs it too.
    FS_CHECK(api_.bind_api(kOpenGlApi), "EGL: eglBindAPI(EGL_OPENGL_API) failed");
    ctx_ = api_.create_context(api_.display, api_.config, nullptr, nullptr);
    FS_CHECK(ctx_ != nullptr, "EGL: eglCreateContext failed (", ErrorHex(api_), ")");
    const EGLint surface_attrs[] = {kWidth, width, kHeight, height, kNone};
    surface_ = api_.create_pbuffer(api_.display, api_.config, surface_attrs);
    FS_CHECK(surface_ != nullptr, "EGL: eglCreatePbufferSurface ", width, "x", height, " failed (",
             ErrorHex(api_), ")");
    MakeCurrent();
  }
  ~EglBackend() override {
    ReleaseCurrent();
    api_.destroy_surface(api_.display, surface_);
    api_.destroy_context(api_.display, ctx_);
  }
  void MakeCurrent() override {
    if (api_.get_current_context() == ctx_) return;
    api_.bind_api(kOpenGlApi);
    FS_CHECK(api_.make_current(api_.display, surface_, surface_, ctx_),
             "EGL: eglMakeCurrent failed (", ErrorHex(api_), ")");
  }
  void ReleaseCurrent() override {
    if (api_.get_current_context() == ctx_) {
      api_.make_current(api_.display, nullptr, nullptr, nullptr);
    }
  }
  std::string Name() const override { return "egl (" + api_.vendor + ")"; }

 private:
  const EglApi& api_;
  EGLContext ctx_ = nullptr;
  EGLSurface surface_ = nullptr;
};

}  // namespace

std::unique_ptr<RenderBackend> CreateEglBackend(int width, int height) {
  return std::make_unique<EglBackend>(width, height);
}

}  // namespace foresight::sim
