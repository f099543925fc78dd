// Registry and naming-contract tests: every category builds, compiles alone without MuJoCo
// warnings, and exposes the names, region half-sizes and joint ranges of libero-spec.md 1.5.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "sim/assets/asset_library.h"
#include "tests/assets/test_scene.h"

namespace foresight::sim {
namespace {

using testing::BodyId;
using testing::CompileXml;
using testing::IsUnder;
using testing::MinimalSceneXml;
using testing::ModelPtr;

// Spec section 1.5 region half-sizes (asset-local), and positions where the spec gives them.
struct RegionSpec {
  std::array<double, 3> half;
  bool check_pos;
  std::array<double, 3> pos;
};
const std::map<std::string, std::map<std::string, RegionSpec>>& SpecRegions() {
  static const std::map<std::string, std::map<std::string, RegionSpec>> spec = [] {
    std::map<std::string, RegionSpec> cabinet = {
        {"top_side", {{0.125, 0.094, 0.0015}, true, {0.004, 0.016, 0.222}}},
        {"top_region", {{0.030, 0.076, 0.102}, true, {0.003, 0.011, 0.186}}},
        {"middle_region", {{0.030, 0.076, 0.102}, true, {0.003, 0.011, 0.117}}},
        {"bottom_region", {{0.030, 0.076, 0.102}, true, {0.003, 0.011, 0.047}}}};
    return std::map<std::string, std::map<std::string, RegionSpec>>{
        {"wooden_cabinet", cabinet},
        {"white_cabinet", cabinet},
        {"flat_stove", {{"cook_region", {{0.075, 0.075, 0.0025}, false, {0.15, 0, 0}}}}},
        {"microwave",
         {{"heating_region", {{0.12, 0.0835, 0.08}, true, {0, 0.01, 0.096}}},
          {"top_side", {{0.12, 0.0835, 0.005}, false, {0, 0, 0.20}}}}},
        {"basket", {{"contain_region", {{0.061, 0.061, 0.069}, true, {0, 0, 0.072}}}}},
        {"wine_rack", {{"top_region", {{0.101, 0.022, 0.0025}, true, {0, -0.080, 0.217}}}}},
        {"desk_caddy",
         {{"right_contain_region", {{0.062, 0.062, 0.060}, false, {0, -0.143, 0}}},
          {"left_contain_region", {{0.062, 0.062, 0.060}, false, {0, 0.146, 0}}},
          {"back_contain_region", {{0.028, 0.062, 0.060}, true, {0.034, -0.001, 0.086}}},
          {"front_contain_region", {{0.028, 0.036, 0.062}, true, {-0.031, -0.001, 0.041}}}}},
    };
  }();
  return spec;
}

// Joints the contract names: (joint local name) -> (type, lo, hi, damping).
struct JointSpec {
  int type;
  double lo, hi, damping;
};
std::map<std::string, JointSpec> SpecJoints(const std::string& category) {
  if (category == "wooden_cabinet" || category == "white_cabinet") {
    return {{"top_region/joint", {mjJNT_SLIDE, -0.16, 0.01, 50}},
            {"middle_region/joint", {mjJNT_SLIDE, -0.16, 0.01, 50}},
            {"bottom_region/joint", {mjJNT_SLIDE, -0.16, 0.01, 50}}};
  }
  if (category == "microwave") return {{"door", {mjJNT_HINGE, -2.094, 0.0, 0.5}}};
  if (category == "flat_stove") return {{"knob", {mjJNT_HINGE, -0.005, 2.1, 1.0}}};
  return {};
}

ModelPtr CompileAlone(const std::string& category, const std::string& instance,
                      const AssetPose& pose = {}) {
  std::string error;
  ModelPtr m = CompileXml(MinimalSceneXml({BuildAsset(category, instance, pose)}), &error);
  EXPECT_TRUE(m) << category << ": " << error;
  EXPECT_EQ(error, "") << category << " compiled with a warning";
  return m;
}

TEST(AssetRegistry, ListsEveryCategoryOnce) {
  const std::vector<std::string> cats = AssetCategories();
  EXPECT_EQ(cats.size(), 28u);
  std::set<std::string> unique(cats.begin(), cats.end());
  EXPECT_EQ(unique.size(), cats.size());
  for (const char* c : {"akita_black_bowl",
                        "plate",
                        "glazed_rim_porcelain_ramekin",
                        "cookies",
                        "alphabet_soup",
                        "tomato_sauce",
                        "bbq_sauce",
                        "ketchup",
                        "salad_dressing",
                        "milk",
                        "orange_juice",
                        "butter",
                        "cream_cheese",
                        "chocolate_pudding",
                        "wine_bottle",
                        "moka_pot",
                        "porcelain_mug",
                        "red_coffee_mug",
                        "white_yellow_mug",
                        "black_book",
                        "chefmate_8_frypan",
                        "basket",
                        "wooden_cabinet",
                        "white_cabinet",
                        "flat_stove",
                        "microwave",
                        "wine_rack",
                        "desk_caddy"}) {
    EXPECT_TRUE(HasCategory(c)) << c;
  }
  EXPECT_FALSE(HasCategory("teapot"));
}

TEST(AssetRegistry, UnknownCategoryErrorListsKnownOnes) {
  try {
    GetAssetInfo("teapot");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("teapot"), std::string::npos) << what;
    EXPECT_NE(what.find("akita_black_bowl"), std::string::npos) << what;
    EXPECT_NE(what.find("desk_caddy"), std::string::npos) << what;
  }
  EXPECT_THROW(BuildAsset("teapot", "teapot_1", {}), Error);
}

TEST(AssetRegistry, RejectsBadInstanceNamesAndPoses) {
  EXPECT_THROW(BuildAsset("plate", "", {}), Error);
  EXPECT_THROW(BuildAsset("plate", "pl\"ate", {}), Error);
  EXPECT_THROW(BuildAsset("plate", "plate 1", {}), Error);
  EXPECT_THROW(BuildAsset("plate", "plate_1", {{0, std::nan(""), 0}, 0}), Error);
}

TEST(AssetRegistry, InfoMatchesSpecRegions) {
  for (const std::string& c : AssetCategories()) {
    const AssetInfo& info = GetAssetInfo(c);
    EXPECT_EQ(info.category, c);
    EXPECT_GT(info.horizontal_radius_m, 0.01) << c;
    EXPECT_GT(info.height_m, 0.01) << c;
    const auto it = SpecRegions().find(c);
    const size_t expected = it == SpecRegions().end() ? 0 : it->second.size();
    EXPECT_EQ(info.regions.size(), expected) << c;
    for (const std::string& r : info.regions) {
      ASSERT_NE(it, SpecRegions().end()) << c;
      EXPECT_EQ(it->second.count(r), 1u) << c << " region " << r;
    }
  }
}

class EachCategory : public ::testing::TestWithParam<std::string> {};

TEST_P(EachCategory, CompilesAloneAndKeepsNamingContract) {
  const std::string c = GetParam();
  const AssetInfo& info = GetAssetInfo(c);
  const std::string inst = c + "_1";
  const AssetPose pose{{0.1, -0.2, 0.0}, 0.7};
  ModelPtr m = CompileAlone(c, inst, pose);
  ASSERT_TRUE(m);

  // Root body: top-level, at the pose.
  const int root = BodyId(m.get(), inst);
  ASSERT_GT(root, 0) << inst;
  EXPECT_EQ(m->body_parentid[root], 0);
  EXPECT_NEAR(m->body_pos[3 * root + 0], 0.1, 1e-9);
  EXPECT_NEAR(m->body_pos[3 * root + 1], -0.2, 1e-9);
  EXPECT_NEAR(m->body_quat[4 * root + 0], std::cos(0.35), 1e-6);
  EXPECT_NEAR(m->body_quat[4 * root + 3], std::sin(0.35), 1e-6);

  // Freejoint iff movable, named <instance>/joint.
  const int free_id = mj_name2id(m.get(), mjOBJ_JOINT, (inst + "/joint").c_str());
  int free_count = 0;
  for (int j = 0; j < m->njnt; ++j) free_count += m->jnt_type[j] == mjJNT_FREE;
  if (info.fixture) {
    EXPECT_EQ(free_id, -1);
    EXPECT_EQ(free_count, 0);
  } else {
    ASSERT_GE(free_id, 0);
    EXPECT_EQ(m->jnt_type[free_id], mjJNT_FREE);
    EXPECT_EQ(m->jnt_bodyid[free_id], root);
    EXPECT_EQ(free_count, 1);
    EXPECT_GE(m->body_subtreemass[root], 0.05) << c;
    EXPECT_LE(m->body_subtreemass[root], 0.4) << c;
  }

  // Every name is instance-prefixed; every colliding geom is under the root.
  for (int b = 1; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m.get(), mjOBJ_BODY, b);
    EXPECT_TRUE(name == inst || name.rfind(inst + "/", 0) == 0) << name;
    EXPECT_TRUE(IsUnder(m.get(), b, root)) << name;
  }
  int colliding = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;  // ground
    if (m->geom_contype[g] || m->geom_conaffinity[g]) {
      ++colliding;
      EXPECT_TRUE(IsUnder(m.get(), m->geom_bodyid[g], root));
    }
  }
  EXPECT_GT(colliding, 0);

  // Regions: exactly the registry's, box sites with the spec half-sizes.
  int nsites = 0;
  for (int s = 0; s < m->nsite; ++s) {
    const std::string name = mj_id2name(m.get(), mjOBJ_SITE, s);
    ASSERT_EQ(name.rfind(inst + "/", 0), 0u) << name;
    ++nsites;
  }
  EXPECT_EQ(nsites, static_cast<int>(info.regions.size()));
  for (const std::string& r : info.regions) {
    const int s = mj_name2id(m.get(), mjOBJ_SITE, (inst + "/" + r).c_str());
    ASSERT_GE(s, 0) << inst << "/" << r;
    EXPECT_EQ(m->site_type[s], mjGEOM_BOX);
    const RegionSpec& spec = SpecRegions().at(c).at(r);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m->site_size[3 * s + k], spec.half[k], 1e-9) << c << "/" << r << " axis " << k;
    }
    if (spec.check_pos) {
      // Site position in the root frame (the drawer bodies sit at the root origin when closed).
      mjData* d = mj_makeData(m.get());
      mj_forward(m.get(), d);
      double local[3], rel[3], rot[9];
      for (int k = 0; k < 3; ++k) rel[k] = d->site_xpos[3 * s + k] - d->xpos[3 * root + k];
      mju_copy(rot, d->xmat + 9 * root, 9);
      mju_mulMatTVec(local, rot, rel, 3, 3);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(local[k], spec.pos[k], 1e-6) << c << "/" << r << " axis " << k;
      }
      mj_deleteData(d);
    }
  }
  // Drawer regions move with their drawer bodies.
  for (const char* r : {"top_region", "middle_region", "bottom_region"}) {
    const int s = mj_name2id(m.get(), mjOBJ_SITE, (inst + "/" + r).c_str());
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, (inst + "/" + r + "/joint").c_str());
    if (s >= 0 && !SpecJoints(c).empty()) {
      ASSERT_GE(j, 0);
      EXPECT_EQ(m->site_bodyid[s], m->jnt_bodyid[j]) << r;
    }
  }

  // Articulation joints.
  int articulated = 0;
  for (int j = 0; j < m->njnt; ++j) articulated += m->jnt_type[j] != mjJNT_FREE;
  const auto joints = SpecJoints(c);
  EXPECT_EQ(articulated, static_cast<int>(joints.size()));
  for (const auto& [local, spec] : joints) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, (inst + "/" + local).c_str());
    ASSERT_GE(j, 0) << inst << "/" << local;
    EXPECT_EQ(m->jnt_type[j], spec.type);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j], spec.lo, 1e-9);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], spec.hi, 1e-9);
    EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[j]], spec.damping, 1e-9);
    const double* axis = m->jnt_axis + 3 * j;
    if (spec.type == mjJNT_HINGE) {
      EXPECT_NEAR(axis[2], 1.0, 1e-9);
    } else {
      EXPECT_NEAR(axis[1], 1.0, 1e-9);
    }
  }

  // The stove's burner glow: visual only, hidden at start.
  if (c == "flat_stove") {
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, (inst + "/burner_glow").c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    EXPECT_EQ(m->geom_rgba[4 * g + 3], 0.0f);
  }
}

// Footprint radius about the origin and top height of every visible or colliding geom, from
// the compiled model (box corners, cylinder rims, mesh vertices).
void MeasureExtent(const mjModel* m, const mjData* d, double* radius, double* top, double* bottom) {
  *radius = 0;
  *top = -1e9;
  *bottom = 1e9;
  auto add = [&](const double* local, int g) {
    double world[3];
    mju_mulMatVec(world, d->geom_xmat + 9 * g, local, 3, 3);
    for (int k = 0; k < 3; ++k) world[k] += d->geom_xpos[3 * g + k];
    *radius = std::max(*radius, std::hypot(world[0], world[1]));
    *top = std::max(*top, world[2]);
    *bottom = std::min(*bottom, world[2]);
  };
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;
    const double* s = m->geom_size + 3 * g;
    if (m->geom_type[g] == mjGEOM_BOX) {
      for (int c = 0; c < 8; ++c) {
        const double p[3] = {(c & 1 ? 1 : -1) * s[0], (c & 2 ? 1 : -1) * s[1],
                             (c & 4 ? 1 : -1) * s[2]};
        add(p, g);
      }
    } else if (m->geom_type[g] == mjGEOM_CYLINDER) {
      for (int a = 0; a < 32; ++a) {
        for (double z : {-s[1], s[1]}) {
          const double p[3] = {s[0] * std::cos(a * M_PI / 16), s[0] * std::sin(a * M_PI / 16), z};
          add(p, g);
        }
      }
    } else if (m->geom_type[g] == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[g];
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        const float* f = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
        const double p[3] = {f[0], f[1], f[2]};
        add(p, g);
      }
    }
  }
}

TEST_P(EachCategory, RegistryExtentsMatchGeometry) {
  const std::string c = GetParam();
  const AssetInfo& info = GetAssetInfo(c);
  ModelPtr m = CompileAlone(c, "x");
  ASSERT_TRUE(m);
  mjData* d = mj_makeData(m.get());
  mj_forward(m.get(), d);
  double radius, top, bottom;
  MeasureExtent(m.get(), d, &radius, &top, &bottom);
  mj_deleteData(d);
  EXPECT_NEAR(bottom, -info.bottom_offset_m, 0.001) << c << ": origin is not at the bottom";
  EXPECT_NEAR(top, info.height_m, 0.004) << c;
  // Walls of revolution are rings of boxes (MjcfWriter::CollisionRing), whose corners stand
  // out of the circle through their outer faces by r (1 / cos(pi / n) - 1): 2.6% for the
  // plate's 14-box outer lip (faces at 6.9 cm, corners at 7.13 cm). Allow a 14-box ring's
  // overshoot at the outer edge, beside the 2 mm (coarser rings here sit further inside).
  constexpr int kOuterRingBoxes = 14;
  EXPECT_LE(radius, info.horizontal_radius_m / std::cos(M_PI / kOuterRingBoxes) + 0.002) << c;
  EXPECT_GE(radius, info.horizontal_radius_m - 0.012) << c;
}

INSTANTIATE_TEST_SUITE_P(All, EachCategory, ::testing::ValuesIn(AssetCategories()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(AssetFragments, TwoInstancesOfEveryCategoryCoexist) {
  std::vector<XmlFragment> frags;
  int i = 0;
  for (const std::string& c : AssetCategories()) {
    const double x = 0.6 * (i % 6), y = 0.6 * (i / 6);
    frags.push_back(BuildAsset(c, c + "_1", {{x, y, 0}, 0}));
    frags.push_back(BuildAsset(c, c + "_2", {{x, y + 3.0, 0}, 1.0}));
    ++i;
  }
  std::string error;
  ModelPtr m = CompileXml(MinimalSceneXml(frags), &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(error, "");
}

TEST(AssetFragments, DeterministicText) {
  for (const std::string& c : AssetCategories()) {
    const XmlFragment a = BuildAsset(c, "x", {{0.1, 0.2, 0.3}, 0.4});
    const XmlFragment b = BuildAsset(c, "x", {{0.1, 0.2, 0.3}, 0.4});
    EXPECT_EQ(a.worldbody, b.worldbody);
    EXPECT_EQ(a.assets, b.assets);
    EXPECT_EQ(a.contacts, b.contacts);
  }
}

}  // namespace
}  // namespace foresight::sim
