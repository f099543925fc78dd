add_library(foresight_asset_test_scene STATIC test_scene.cc)
target_link_libraries(foresight_asset_test_scene PUBLIC foresight_assets mujoco::mujoco)
foresight_target_defaults(foresight_asset_test_scene)

foresight_add_test(assets_contract_test
  SOURCES asset_contract_test.cc lathe_test.cc
  LIBS foresight_asset_test_scene)
foresight_add_test(assets_physics_test
  SOURCES asset_physics_test.cc
  LIBS foresight_asset_test_scene
  LABELS slow)
foresight_add_test(assets_render_test
  SOURCES asset_render_test.cc
  LIBS PkgConfig::OSMESA foresight_asset_test_scene
  LABELS slow)
foresight_add_test(assets_scene_test
  SOURCES asset_scene_test.cc
  LIBS foresight_assets foresight_sim
  LABELS slow)
foresight_add_test(assets_grasp_test
  SOURCES asset_grasp_test.cc
  LIBS foresight_asset_test_scene
  LABELS slow)
