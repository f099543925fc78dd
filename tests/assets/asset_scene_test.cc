// The assets inside sim/'s composed scenes (arena + robot, implicit integrator): LIBERO-like
// layouts of several suites settle in place under a holding robot, and the agentview images are
// written for a person to look at ($FORESIGHT_ASSET_SCENES dir, default <tmp>).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/image_io.h"
#include "sim/assets/asset_library.h"
#include "sim/env.h"
#include "sim/model.h"
#include "sim/scene_xml.h"

namespace foresight::sim {
namespace {

struct Item {
  std::string category;
  std::string instance;
  double x, y, yaw;  // table-frame region centre (before the workspace offset), rad
};
struct Layout {
  std::string name;
  Arena arena;
  std::vector<Item> items;
  std::vector<std::pair<std::string, double>> joints;  // initial articulation states
};

std::vector<Layout> Layouts() {
  return {
      {"spatial_0",
       Arena::kTabletop,
       {{"plate", "plate_1", 0.06, 0.20, 0},
        {"cookies", "cookies_1", 0.07, 0.03, 0},
        {"glazed_rim_porcelain_ramekin", "glazed_rim_porcelain_ramekin_1", -0.20, 0.20, 0},
        {"wooden_cabinet", "wooden_cabinet_1", 0.03, -0.27, 2.69},
        {"flat_stove", "flat_stove_1", -0.41, -0.14, 0},
        {"akita_black_bowl", "akita_black_bowl_1", -0.05, 0.20, 0},
        {"akita_black_bowl", "akita_black_bowl_2", -0.18, 0.32, 0}},
       {{"wooden_cabinet_1/top_region/joint", -0.15}}},
      {"goal",
       Arena::kTabletop,
       {{"plate", "plate_1", 0.05, -0.02, 0},
        {"akita_black_bowl", "akita_black_bowl_1", -0.09, 0.0, 0},
        {"wine_bottle", "wine_bottle_1", -0.20, -0.05, 0},
        {"cream_cheese", "cream_cheese_1", -0.05, 0.13, 0},
        {"wooden_cabinet", "wooden_cabinet_1", 0.03, -0.24, M_PI},
        {"flat_stove", "flat_stove_1", -0.41, 0.21, 0},
        {"wine_rack", "wine_rack_1", -0.26, -0.26, M_PI}},
       {}},
      {"object_0",
       Arena::kFloor,
       {{"basket", "basket_1", 0.0, 0.26, 0},
        {"alphabet_soup", "alphabet_soup_1", -0.12, -0.24, 0},
        {"salad_dressing", "salad_dressing_1", 0.05, -0.10, 0},
        {"cream_cheese", "cream_cheese_1", -0.15, 0.06, 0},
        {"milk", "milk_1", 0.10, -0.20, 0},
        {"tomato_sauce", "tomato_sauce_1", 0.15, 0.03, 0},
        {"butter", "butter_1", -0.20, -0.08, 0}},
       {}},
      {"long_2_kitchen3",
       Arena::kKitchen,
       {{"flat_stove", "flat_stove_1", -0.20, 0.20, 0},
        {"chefmate_8_frypan", "chefmate_8_frypan_1", -0.05, -0.25, 0},
        {"moka_pot", "moka_pot_1", 0.05, 0.0, 0}},
       {{"flat_stove_1/knob", 1.0}}},
      {"long_3_kitchen4",
       Arena::kKitchen,
       {{"white_cabinet", "white_cabinet_1", 0.0, 0.30, 0},
        {"wine_rack", "wine_rack_1", -0.10, -0.30, M_PI},
        {"akita_black_bowl", "akita_black_bowl_1", 0.03, -0.05, 0},
        {"wine_bottle", "wine_bottle_1", -0.15, 0.05, 0}},
       {{"white_cabinet_1/bottom_region/joint", -0.15}}},
      {"long_4_living5",
       Arena::kLivingRoom,
       {{"plate", "plate_1", 0.0, -0.30, 0},
        {"plate", "plate_2", 0.0, 0.30, 0},
        {"porcelain_mug", "porcelain_mug_1", -0.10, -0.15, 0},
        {"white_yellow_mug", "white_yellow_mug_1", -0.05, 0.10, 0},
        {"red_coffee_mug", "red_coffee_mug_1", -0.20, 0.0, 0}},
       {}},
      {"long_5_study1",
       Arena::kStudy,
       {{"desk_caddy", "desk_caddy_1", -0.20, -0.14, M_PI},
        {"black_book", "black_book_1", 0.0, 0.15, -1.0},
        {"white_yellow_mug", "white_yellow_mug_1", 0.10, 0.0, 0}},
       {}},
      {"long_9_kitchen6",
       Arena::kKitchen,
       {{"microwave", "microwave_1", 0.0, 0.35, 0},
        {"white_yellow_mug", "white_yellow_mug_1", 0.0, 0.0, 0},
        {"porcelain_mug", "porcelain_mug_1", -0.10, -0.25, 0}},
       {{"microwave_1/door", -1.7}}},
  };
}

class SceneLayout : public ::testing::TestWithParam<Layout> {};

TEST_P(SceneLayout, SettlesUnderComposedSceneAndRenders) {
  const Layout& layout = GetParam();
  const ArenaInfo arena = GetArenaInfo(layout.arena);
  std::vector<XmlFragment> frags;
  for (const Item& it : layout.items) {
    const AssetPose pose{{it.x + arena.workspace_offset[0], it.y + arena.workspace_offset[1],
                          arena.support_top_z + (GetAssetInfo(it.category).fixture ? 0 : 0.002)},
                         it.yaw};
    frags.push_back(BuildAsset(it.category, it.instance, pose));
  }
  auto model = Model::FromXmlString(ComposeSceneXml({layout.arena, 224, 224}, frags), layout.name);
  Env env(model);
  env.Reset(env.DefaultState());
  mjData* d = env.mutable_data();
  const mjModel* m = model->raw();
  for (const auto& [joint, q] : layout.joints) {
    d->qpos[m->jnt_qposadr[model->RequireId(mjOBJ_JOINT, joint)]] = q;
  }
  mj_forward(m, d);
  std::vector<std::array<double, 3>> start;
  for (const Item& it : layout.items) {
    const double* p = d->xpos + 3 * model->RequireId(mjOBJ_BODY, it.instance);
    start.push_back({p[0], p[1], p[2]});
  }
  Action hold{};
  hold[6] = -1;                   // gripper open
  for (int i = 0; i < 20; ++i) {  // 1 s
    const StepResult r = env.Step(hold);
    ASSERT_TRUE(r.ok) << r.failure_reason;
  }
  for (size_t i = 0; i < layout.items.size(); ++i) {
    const int b = model->RequireId(mjOBJ_BODY, layout.items[i].instance);
    const double* p = d->xpos + 3 * b;
    EXPECT_LT(std::hypot(p[0] - start[i][0], p[1] - start[i][1]), 0.005)
        << layout.items[i].instance << " drifted";
    EXPECT_LT(std::abs(p[2] - start[i][2]), 0.004) << layout.items[i].instance;
    EXPECT_GT(d->xmat[9 * b + 8], 0.999) << layout.items[i].instance << " tipped";
  }
  for (const auto& [joint, q] : layout.joints) {
    EXPECT_NEAR(d->qpos[m->jnt_qposadr[model->RequireId(mjOBJ_JOINT, joint)]], q, 0.01) << joint;
  }
  const ImageU8 img = env.renderer().Render(d, kAgentviewCamera);
  const char* dir = std::getenv("FORESIGHT_ASSET_SCENES");
  WritePng(std::string(dir ? dir : ::testing::TempDir().c_str()) + "/scene_" + layout.name + ".png",
           img);
}

INSTANTIATE_TEST_SUITE_P(Suites, SceneLayout, ::testing::ValuesIn(Layouts()),
                         [](const ::testing::TestParamInfo<Layout>& p) { return p.param.name; });

}  // namespace
}  // namespace foresight::sim
