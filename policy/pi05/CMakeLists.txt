# foresight_pi05: the libtorch pi0.5 model (policy/pi05) and the future correction module
# (policy/correction), plus the torch-free config reader. Only with FORESIGHT_WITH_TORCH.
if(NOT FORESIGHT_WITH_TORCH)
  return()
endif()

# The engine (policy/engine) lives in this library because Pi05Policy runs through it. Its
# CUDA-graph/event code compiles only against a CUDA libtorch; the CPU build links the stubs.
set(_engine_backend ../engine/no_cuda.cc)
if(FORESIGHT_WITH_CUDA)
  if(NOT (TARGET torch_cuda OR EXISTS "${TORCH_INSTALL_PREFIX}/lib/libc10_cuda.so"))
    message(FATAL_ERROR "FORESIGHT_WITH_CUDA=ON needs a CUDA libtorch; found none under "
                        "'${TORCH_INSTALL_PREFIX}'")
  endif()
  set(_engine_backend ../engine/cuda_graph_stage.cc)
endif()

add_library(foresight_pi05
  attention.cc
  config.cc
  flow_matching.cc
  gemma.cc
  init.cc
  input_processing.cc
  joint_forward.cc
  param_count.cc
  pi05_model.cc
  pi05_policy.cc
  siglip.cc
  ../correction/correction.cc
  ../engine/cpu_threads.cc
  ../engine/cpu_timer.cc
  ../engine/engine.cc
  ../engine/engine_options.cc
  ../engine/naive_engine.cc
  ../engine/optimized_engine.cc
  ../engine/stages.cc
  ../engine/unrolled_expert.cc
  ${_engine_backend}
  ../parity/parity_dump.cc
)
target_link_libraries(foresight_pi05 PUBLIC foresight_policy_api foresight_core ${TORCH_LIBRARIES}
                      PRIVATE nlohmann_json::nlohmann_json)
foresight_target_defaults(foresight_pi05)
foresight_app_library(foresight_pi05)
target_compile_definitions(foresight_pi05 PUBLIC FORESIGHT_WITH_PI05=1)
