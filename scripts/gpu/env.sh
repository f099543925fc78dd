# Sourced on the GPU machine (device tool): unpacks the Debian 12 libraries carried in
# .gpu-debs/ (fetched here with `scripts/gpu/fetch_debs.sh`) into $FS_DEPS and points CMake,
# pkg-config and the loader at them and at the pip PyTorch there.
FS_DEPS="${FS_DEPS:-/tmp/fsdeps}"
if [ ! -f "$FS_DEPS/.unpacked" ]; then
  mkdir -p "$FS_DEPS"
  for f in .gpu-debs/*.deb; do dpkg -x "$f" "$FS_DEPS"; done
  touch "$FS_DEPS/.unpacked"
fi
export PATH="/opt/torch/.venv/bin:$FS_DEPS/usr/bin:$PATH"
export LD_LIBRARY_PATH="$FS_DEPS/usr/lib/x86_64-linux-gnu:${LD_LIBRARY_PATH:-}"
export PKG_CONFIG_PATH="$FS_DEPS/usr/lib/x86_64-linux-gnu/pkgconfig:$FS_DEPS/usr/share/pkgconfig"
export PKG_CONFIG_SYSROOT_DIR="$FS_DEPS"
FS_TORCH_PREFIX="$(python3 -c 'import torch;print(torch.utils.cmake_prefix_path)')"
export CMAKE_PREFIX_PATH="$FS_DEPS/usr:$FS_DEPS/usr/lib/x86_64-linux-gnu/cmake:$FS_DEPS/usr/share:$FS_TORCH_PREFIX"
export OMP_WAIT_POLICY=passive
# As scripts/env.sh: one llvmpipe render thread per OSMesa context, glibc keeps big blocks.
export LP_NUM_THREADS=1
export GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=536870912
# MuJoCo's CMake config asks for OpenGL although libmujoco loads GL itself; satisfy the check
# with the carried headers and OSMesa (nothing links libGL).
FS_GL_ARGS=(-DOPENGL_opengl_LIBRARY="$FS_DEPS/usr/lib/x86_64-linux-gnu/libOSMesa.so.8"
            -DOPENGL_glx_LIBRARY="$FS_DEPS/usr/lib/x86_64-linux-gnu/libOSMesa.so.8"
            -DOPENGL_INCLUDE_DIR="$FS_DEPS/usr/include")
# Without OSMesa carried (fetch_debs.sh with FS_GPU_GL=egl): render with the NVIDIA EGL driver
# through the carried glvnd libEGL.so.1, and satisfy MuJoCo's CMake check with libOpenGL.
if [ ! -e "$FS_DEPS/usr/lib/x86_64-linux-gnu/libOSMesa.so.8" ]; then
  export FORESIGHT_GL=egl
  FS_GL_ARGS=(-DOPENGL_opengl_LIBRARY="$FS_DEPS/usr/lib/x86_64-linux-gnu/libOpenGL.so.0"
              -DOPENGL_glx_LIBRARY="$FS_DEPS/usr/lib/x86_64-linux-gnu/libOpenGL.so.0"
              -DOPENGL_INCLUDE_DIR="$FS_DEPS/usr/include")
fi
