#!/usr/bin/env bash
# First call on a GPU machine: what is there, and does our build work against its pip torch.
set -uo pipefail
source scripts/gpu/env.sh
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv
python3 -c "import torch;print('torch', torch.__version__, 'cxx11abi', torch._C._GLIBCXX_USE_CXX11_ABI, 'cuda', torch.cuda.is_available())"
g++ --version | head -1; cmake --version | head -1; which ninja pkg-config
for l in libOSMesa.so.8 libmujoco.so.2.2.2 libyaml-cpp.so.0.7 libhdf5_serial.so.103; do
  echo "== ldd $l"; ldd "$FS_DEPS/usr/lib/x86_64-linux-gnu/$l" | grep "not found"
done
fs_build_gpu all && echo "build ok"
(cd build-gpu && ctest 2>&1 | tail -5)
