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

# fs_build_gpu [-B DIR] [-k] [-DVAR=VALUE]... TARGET...
# Configures DIR (default build-gpu: Ninja, Release, FS_GL_ARGS, then the -D given) and builds the
# TARGETs on every core, logs in $FS_BUILD_LOGS (default /tmp: cmake.log, build.log). -k: a target
# that fails to compile does not stop the others (ninja -k 0), for calls that measure whatever
# built. On failure it prints the log's errors and returns 1; the caller decides whether that
# ends its call. scripts/gpu/build.sh runs it as a command (for `timeout` and step.sh).
fs_build_gpu() {
  local dir=build-gpu keep=() defs=() logs="${FS_BUILD_LOGS:-/tmp}"
  while [ $# -gt 0 ]; do
    case "$1" in
      -B) dir="$2"; shift 2 ;;
      -k) keep=(-- -k 0); shift ;;
      -D*) defs+=("$1"); shift ;;
      *) break ;;
    esac
  done
  [ $# -gt 0 ] || { echo "fs_build_gpu: no target named"; return 2; }
  mkdir -p "$logs"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${FS_GL_ARGS[@]}" "${defs[@]}" \
    >"$logs/cmake.log" 2>&1 || { tail -30 "$logs/cmake.log"; return 1; }
  cmake --build "$dir" -j"$(nproc)" --target "$@" "${keep[@]}" >"$logs/build.log" 2>&1 ||
    { grep -E "error|FAILED" "$logs/build.log" | head -30; return 1; }
}

# fs_train_step_bench OUTDIR [TIMEOUT_S]: bench/micro/train_step_bench, built by fs_build_gpu, on
# FS_BENCH_FILTER (default: training steps at batch 256 and 64 by optimizer, then the optimizer
# alone) into OUTDIR/train_step_bench.{txt,json}; TIMEOUT_S 0 (the default) sets no limit.
fs_train_step_bench() {
  timeout "${2:-0}" build-gpu/bench/micro/train_step_bench \
    --benchmark_filter="${FS_BENCH_FILTER:-BM_TrainStep/(256|64)/|BM_OptimizerStep}" \
    --benchmark_out="$1/train_step_bench.json" --benchmark_out_format=json 2>&1 |
    tee "$1/train_step_bench.txt"
}
