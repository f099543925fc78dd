#!/usr/bin/env bash
# Run here (Debian 12): downloads the Debian libraries the GPU machine lacks into .gpu-debs/
# (git-ignored; carried to the device with `carry: [".gpu-debs"]`).
set -euo pipefail
cd "$(dirname "$0")/../.." && mkdir -p .gpu-debs && cd .gpu-debs
apt-get download libyaml-cpp-dev libyaml-cpp0.7 libcli11-dev nlohmann-json3-dev libstb-dev libstb0 \
  libeigen3-dev libgtest-dev libsentencepiece-dev libsentencepiece0 libmujoco-dev libmujoco2.2.2 \
  libccd2 liblodepng0 libqhull-r8.0 libqhull-dev libtinyxml2-9 libosmesa6 libosmesa6-dev \
  libglapi-mesa libllvm15 libz3-4 libedit2 libhdf5-dev libhdf5-103-1 libsz2 libaec0 \
  libbenchmark-dev libbenchmark1debian pkgconf libpkgconf3 pkgconf-bin libgl-dev libgmock-dev \
  libegl1 libglvnd0 libopengl0
# FS_GPU_GL=egl (render with NVIDIA's EGL there, sim/render_backend_egl.cc): OSMesa's llvmpipe
# stack stays behind (libLLVM-15 + libz3: 30 of the 41 MB), which leaves room in the 64 MiB
# carry for checkpoints/. Only the headers of libosmesa6-dev are used then.
if [ "${FS_GPU_GL:-osmesa}" = egl ]; then
  rm -f libosmesa6_*.deb libllvm15_*.deb libz3-4_*.deb libglapi-mesa_*.deb libedit2_*.deb
fi
