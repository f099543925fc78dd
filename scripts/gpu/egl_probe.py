#!/usr/bin/env python3
"""Can the GPU machine render with EGL on its NVIDIA driver (no OSMesa, no X)?

Prints what it finds at each step and exits 0 only when an OpenGL context on an EGL device
became current with a hardware renderer. If it does, sim/render can gain an EGL backend and
the carried .gpu-debs can drop OSMesa's llvmpipe stack (libLLVM-15 and libz3: 30 of 41 MB),
which frees room in the 64 MiB carried tree for the shipped checkpoints (warm starts).
"""
import ctypes
import ctypes.util
import glob
import os
import sys

EGL_PLATFORM_DEVICE_EXT = 0x313F
EGL_NONE = 0x3038
EGL_VENDOR, EGL_VERSION, EGL_EXTENSIONS = 0x3053, 0x3054, 0x3055
EGL_SURFACE_TYPE, EGL_PBUFFER_BIT = 0x3033, 0x0001
EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT = 0x3040, 0x0008
EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_DEPTH_SIZE = 0x3024, 0x3023, 0x3022, 0x3025
EGL_OPENGL_API = 0x30A2
GL_VENDOR, GL_RENDERER, GL_VERSION = 0x1F00, 0x1F01, 0x1F02

print("NVIDIA_DRIVER_CAPABILITIES =", os.environ.get("NVIDIA_DRIVER_CAPABILITIES"))
for pat in ["/usr/lib/x86_64-linux-gnu/libEGL*", "/usr/lib/x86_64-linux-gnu/libGLX_nvidia*",
            "/usr/lib/x86_64-linux-gnu/libnvidia-egl*", "/usr/lib/x86_64-linux-gnu/libOpenGL*",
            "/usr/lib/x86_64-linux-gnu/libGL.so*", "/usr/lib/x86_64-linux-gnu/libnvidia-gl*",
            "/usr/share/glvnd/egl_vendor.d/*", "/etc/glvnd/egl_vendor.d/*", "/usr/lib64/libEGL*"]:
    print(pat, "->", sorted(glob.glob(pat)))


def load(names):
    for n in names:
        try:
            return ctypes.CDLL(n), n
        except OSError as e:
            print("  cannot load", n, ":", e)
    return None, None


egl, name = load(["libEGL.so.1", "libEGL_nvidia.so.0"])
if egl is None:
    print("EGL: no library")
    sys.exit(2)
print("EGL library:", name)
egl.eglGetProcAddress.restype = ctypes.c_void_p
egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
egl.eglQueryString.restype = ctypes.c_char_p
egl.eglQueryString.argtypes = [ctypes.c_void_p, ctypes.c_int]
print("client extensions:", egl.eglQueryString(None, EGL_EXTENSIONS))

QueryDevices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                ctypes.POINTER(ctypes.c_int))
GetPlatformDisplay = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p,
                                      ctypes.c_void_p)
qd = egl.eglGetProcAddress(b"eglQueryDevicesEXT")
gpd = egl.eglGetProcAddress(b"eglGetPlatformDisplayEXT")
if not qd or not gpd:
    print("EGL: no device platform (eglQueryDevicesEXT / eglGetPlatformDisplayEXT missing)")
    sys.exit(3)
devs = (ctypes.c_void_p * 8)()
n = ctypes.c_int(0)
ok = QueryDevices(qd)(8, devs, ctypes.byref(n))
print("eglQueryDevicesEXT ok", ok, "devices", n.value)
if not ok or n.value == 0:
    sys.exit(4)
for i in range(n.value):
    dpy = GetPlatformDisplay(gpd)(EGL_PLATFORM_DEVICE_EXT, devs[i], None)
    major, minor = ctypes.c_int(), ctypes.c_int()
    egl.eglInitialize.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int),
                                  ctypes.POINTER(ctypes.c_int)]
    if not dpy or not egl.eglInitialize(dpy, ctypes.byref(major), ctypes.byref(minor)):
        print(f"device {i}: eglInitialize failed")
        continue
    print(f"device {i}: EGL {major.value}.{minor.value}", egl.eglQueryString(dpy, EGL_VENDOR),
          egl.eglQueryString(dpy, EGL_VERSION))
    attrs = (ctypes.c_int * 13)(EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE,
                                8, EGL_DEPTH_SIZE, 24, EGL_NONE)
    cfg = ctypes.c_void_p()
    ncfg = ctypes.c_int()
    egl.eglChooseConfig.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p),
                                    ctypes.c_int, ctypes.POINTER(ctypes.c_int)]
    if not egl.eglChooseConfig(dpy, attrs, ctypes.byref(cfg), 1, ctypes.byref(ncfg)) or not ncfg.value:
        print(f"device {i}: no OpenGL pbuffer config")
        continue
    egl.eglBindAPI(EGL_OPENGL_API)
    egl.eglCreateContext.restype = ctypes.c_void_p
    egl.eglCreateContext.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    ctx = egl.eglCreateContext(dpy, cfg, None, None)
    egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
    if not ctx or not egl.eglMakeCurrent(dpy, None, None, ctx):
        print(f"device {i}: context not current (surfaceless)")
        continue
    gl, gname = load(["libOpenGL.so.0", "libGL.so.1"])
    if gl is None:
        print("no libOpenGL / libGL to query the renderer")
        sys.exit(5)
    gl.glGetString.restype = ctypes.c_char_p
    print(f"device {i}: current via {gname}:", gl.glGetString(GL_VENDOR), gl.glGetString(GL_RENDERER),
          gl.glGetString(GL_VERSION))
    sys.exit(0)
sys.exit(6)
