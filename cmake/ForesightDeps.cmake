# Finds every third-party dependency (all from Debian 12 packages; see scripts/install_deps.sh).

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

find_package(mujoco 2.2 REQUIRED CONFIG)
# Debian's mujoco target names /usr/include/libqhull_r, which only libqhull-dev installs.
if(NOT EXISTS /usr/include/libqhull_r)
  get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER _mj_inc EXCLUDE REGEX "libqhull_r")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")
endif()

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)  # target: yaml-cpp (0.7 has no namespace)
find_package(HDF5 REQUIRED COMPONENTS C)
# Optional: reading gzip-packed episode logs (results/full/episodes.jsonl.gz) in report and
# compare. The GPU machine's tree may lack its headers; runs there only write plain logs.
find_package(ZLIB)

if(FORESIGHT_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(FORESIGHT_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
endif()
if(FORESIGHT_WITH_TORCH)
  find_package(Torch REQUIRED CONFIG)
endif()
