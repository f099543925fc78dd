// Physics sanity of every asset: movable objects settle upright without jitter or drift,
// stacks and placements into fixture regions are stable and pass the spec's region tests
// (libero-spec.md 1.5), and articulations move under forces.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/assets/asset_library.h"
#include "tests/assets/test_scene.h"

namespace foresight::sim {
namespace {

using testing::BodyId;
using testing::CompileXml;
using testing::DataPtr;
using testing::MinimalSceneXml;
using testing::ModelPtr;
using testing::WarningCount;

struct World {
  ModelPtr m;
  DataPtr d;
};

World Make(const std::vector<XmlFragment>& frags, const std::string& integrator = "Euler") {
  World w;
  std::string error;
  w.m = CompileXml(MinimalSceneXml(frags, integrator), &error);
  EXPECT_TRUE(w.m) << error;
  EXPECT_EQ(error, "");
  if (w.m) {
    w.d.reset(mj_makeData(w.m.get()));
    mj_forward(w.m.get(), w.d.get());
  }
  return w;
}

void Step(World& w, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / w.m->opt.timestep));
  for (int i = 0; i < n; ++i) mj_step(w.m.get(), w.d.get());
}

const double* Pos(const World& w, const std::string& body) {
  const int b = BodyId(w.m.get(), body);
  EXPECT_GE(b, 0) << body;
  return w.d->xpos + 3 * b;
}

double UpZ(const World& w, const std::string& body) {
  return w.d->xmat[9 * BodyId(w.m.get(), body) + 8];  // world z of the body z axis
}

bool InContact(const World& w, const std::string& a, const std::string& b) {
  const int ra = BodyId(w.m.get(), a), rb = BodyId(w.m.get(), b);
  for (int i = 0; i < w.d->ncon; ++i) {
    const int b1 = w.m->body_rootid[w.m->geom_bodyid[w.d->contact[i].geom1]];
    const int b2 = w.m->body_rootid[w.m->geom_bodyid[w.d->contact[i].geom2]];
    if ((b1 == ra && b2 == rb) || (b1 == rb && b2 == ra)) return true;
  }
  return false;
}

// Spec 1.5 region tests on a site. `transpose` selects R^T (the geometrically correct frame
// change) instead of LIBERO's R.
bool OnSite(const World& w, const double* p, const std::string& site, bool transpose) {
  const int s = mj_name2id(w.m.get(), mjOBJ_SITE, site.c_str());
  EXPECT_GE(s, 0) << site;
  const double* c = w.d->site_xpos + 3 * s;
  const double* r = w.d->site_xmat + 9 * s;
  const double* h = w.m->site_size + 3 * s;
  const double rel[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  double d[3];
  for (int i = 0; i < 3; ++i) {
    d[i] = 0;
    for (int k = 0; k < 3; ++k) d[i] += (transpose ? r[3 * k + i] : r[3 * i + k]) * rel[k];
  }
  return h[2] - 0.005 < d[2] && d[2] < h[2] + 0.10 && std::abs(d[0]) < h[0] &&
         std::abs(d[1]) < h[1];
}

bool InSite(const World& w, const double* p, const std::string& site) {
  const int s = mj_name2id(w.m.get(), mjOBJ_SITE, site.c_str());
  EXPECT_GE(s, 0) << site;
  const double* c = w.d->site_xpos + 3 * s;
  const double* r = w.d->site_xmat + 9 * s;
  const double* h = w.m->site_size + 3 * s;
  for (int i = 0; i < 3; ++i) {
    const double ext =
        std::abs(r[3 * i]) * h[0] + std::abs(r[3 * i + 1]) * h[1] + std::abs(r[3 * i + 2]) * h[2];
    const double lo = c[i] - ext - (i == 2 ? 0.01 : 0.0), hi = c[i] + ext;
    if (!(lo < p[i] && p[i] < hi)) return false;
  }
  return true;
}

double Qpos(const World& w, const std::string& joint) {
  const int j = mj_name2id(w.m.get(), mjOBJ_JOINT, joint.c_str());
  EXPECT_GE(j, 0) << joint;
  return w.d->qpos[w.m->jnt_qposadr[j]];
}

void SetQpos(World& w, const std::string& joint, double q) {
  const int j = mj_name2id(w.m.get(), mjOBJ_JOINT, joint.c_str());
  ASSERT_GE(j, 0) << joint;
  w.d->qpos[w.m->jnt_qposadr[j]] = q;
  mj_forward(w.m.get(), w.d.get());
}

void SetJointForce(World& w, const std::string& joint, double f) {
  const int j = mj_name2id(w.m.get(), mjOBJ_JOINT, joint.c_str());
  ASSERT_GE(j, 0) << joint;
  w.d->qfrc_applied[w.m->jnt_dofadr[j]] = f;
}

std::vector<std::string> Movable() {
  std::vector<std::string> out;
  for (const std::string& c : AssetCategories()) {
    if (!GetAssetInfo(c).fixture) out.push_back(c);
  }
  return out;
}

class Settling : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(Settling, DropFrom2cmSettlesUprightWithoutDrift) {
  const auto& [c, integrator] = GetParam();
  World w = Make({BuildAsset(c, "obj", {{0, 0, 0.02}, 0.3})}, integrator);
  ASSERT_TRUE(w.m);
  Step(w, 0.75);
  const std::array<double, 3> at_075{Pos(w, "obj")[0], Pos(w, "obj")[1], Pos(w, "obj")[2]};
  Step(w, 0.25);
  const double* p = Pos(w, "obj");
  EXPECT_LT(std::hypot(p[0], p[1]), 0.005) << c << " drifted";
  EXPECT_LT(std::abs(p[2]), 0.003) << c << " rests at z " << p[2];
  EXPECT_GT(UpZ(w, "obj"), 0.999) << c << " tipped";
  const double moved = std::hypot(p[0] - at_075[0], p[1] - at_075[1], p[2] - at_075[2]);
  EXPECT_LT(moved, 0.0005) << c << " still moving in the last 0.25 s";
  double speed2 = 0;
  for (int i = 0; i < 6; ++i) speed2 += w.d->qvel[i] * w.d->qvel[i];
  EXPECT_LT(std::sqrt(speed2), 0.01) << c << " jitters";
  EXPECT_EQ(WarningCount(w.d.get()), 0) << c;
}

INSTANTIATE_TEST_SUITE_P(
    Movable, Settling,
    ::testing::Combine(::testing::ValuesIn(Movable()), ::testing::Values("Euler", "implicit")),
    [](const ::testing::TestParamInfo<std::tuple<std::string, std::string>>& p) {
      return std::get<0>(p.param) + "_" + std::get<1>(p.param);
    });

// An item dropped onto a support (object or fixture region) stays there.
struct Placement {
  std::string support_category;
  AssetPose support_pose;
  std::string item_category;
  std::array<double, 3> item_pos;  // drop position, world
  std::string region;              // support region to test, or "" for object-On
  bool in_test;                    // In (point in box) rather than On
  std::string open_joint;          // articulation to set first ("" for none)
  double open_q;
};

class Placing : public ::testing::TestWithParam<Placement> {};

TEST_P(Placing, ItemSettlesAndPassesRegionTest) {
  const Placement& pl = GetParam();
  World w = Make({BuildAsset(pl.support_category, "support", pl.support_pose),
                  BuildAsset(pl.item_category, "item", {pl.item_pos, 0.2})});
  ASSERT_TRUE(w.m);
  if (!pl.open_joint.empty()) SetQpos(w, "support/" + pl.open_joint, pl.open_q);
  Step(w, 2.0);
  const std::array<double, 3> before{Pos(w, "item")[0], Pos(w, "item")[1], Pos(w, "item")[2]};
  Step(w, 0.5);
  const double* p = Pos(w, "item");
  EXPECT_LT(std::hypot(p[0] - before[0], p[1] - before[1], p[2] - before[2]), 0.001)
      << "item still moving";
  EXPECT_TRUE(InContact(w, "item", "support")) << "item not touching its support";
  if (pl.region.empty()) {
    const double* s = Pos(w, "support");
    EXPECT_LE(s[2], p[2]);
    EXPECT_LT(std::hypot(p[0] - s[0], p[1] - s[1]), 0.03) << "On(item, support) fails";
  } else if (pl.in_test) {
    EXPECT_TRUE(InSite(w, p, "support/" + pl.region)) << "In fails at z " << p[2];
  } else {
    EXPECT_TRUE(OnSite(w, p, "support/" + pl.region, false)) << "On (LIBERO R) fails";
    EXPECT_TRUE(OnSite(w, p, "support/" + pl.region, true)) << "On (R^T) fails";
  }
  EXPECT_EQ(WarningCount(w.d.get()), 0);
}

const Placement kPlacements[] = {
    {"plate", {{0, 0, 0}, 0}, "akita_black_bowl", {0.005, 0, 0.03}, "", false, "", 0},
    {"glazed_rim_porcelain_ramekin",
     {{0, 0, 0}, 0},
     "akita_black_bowl",
     {0, 0, 0.045},
     "",
     false,
     "",
     0},
    {"cookies", {{0, 0, 0}, 0}, "akita_black_bowl", {0, 0, 0.04}, "", false, "", 0},
    {"akita_black_bowl", {{0, 0, 0}, 0}, "cream_cheese", {0, 0, 0.06}, "", false, "", 0},
    {"plate", {{0, 0, 0}, 0}, "porcelain_mug", {0, 0, 0.03}, "", false, "", 0},
    {"plate", {{0, 0, 0}, 0}, "white_yellow_mug", {0, 0, 0.03}, "", false, "", 0},
    {"wooden_cabinet",
     {{0, 0, 0}, 2.7},
     "akita_black_bowl",
     {0, 0.01, 0.24},
     "top_side",
     false,
     "",
     0},
    {"wooden_cabinet",
     {{0, 0, 0}, 3.14159},
     "wine_bottle",
     {0, 0.01, 0.24},
     "top_side",
     false,
     "",
     0},
    {"flat_stove",
     {{0, 0, 0}, 0},
     "akita_black_bowl",
     {0.15, 0, 0.04},
     "cook_region",
     false,
     "",
     0},
    {"flat_stove", {{0, 0, 0}, 0}, "moka_pot", {0.15, 0, 0.04}, "cook_region", false, "", 0},
    {"wine_rack", {{0, 0, 0}, 0}, "wine_bottle", {0, -0.08, 0.225}, "top_region", false, "", 0},
    {"wine_rack",
     {{0, 0, 0}, 3.14159},
     "wine_bottle",
     {0.009, 0.072, 0.235},
     "top_region",
     false,
     "",
     0},
    {"microwave",
     {{0, 0, 0}, 0},
     "white_yellow_mug",
     {0, 0.01, 0.025},
     "heating_region",
     true,
     "door",
     -1.8},
    {"microwave", {{0, 0, 0}, 0}, "porcelain_mug", {0, 0.01, 0.21}, "top_side", false, "", 0},
    {"desk_caddy",
     {{0, 0, 0}, 0},
     "black_book",
     {0.034, 0, 0.035},
     "back_contain_region",
     true,
     "",
     0},
    {"basket", {{0, 0, 0}, 0}, "alphabet_soup", {0, 0, 0.03}, "contain_region", true, "", 0},
    {"basket", {{0, 0, 0}, 0}, "milk", {0, 0, 0.03}, "contain_region", true, "", 0},
    {"basket", {{0, 0, 0}, 0}, "cream_cheese", {0, 0, 0.03}, "contain_region", true, "", 0},
};

INSTANTIATE_TEST_SUITE_P(Supports, Placing, ::testing::ValuesIn(kPlacements),
                         [](const ::testing::TestParamInfo<Placement>& p) {
                           return p.param.item_category + "_on_" + p.param.support_category +
                                  (p.param.region.empty() ? "" : "_" + p.param.region) + "_" +
                                  std::to_string(p.index);
                         });

// LIBERO-10 task 8 needs both moka pots on the one burner at once.
TEST(Stove, TwoMokaPotsFitOnTheCookRegion) {
  World w = Make({BuildAsset("flat_stove", "stove", {{0, 0, 0}, 0}),
                  BuildAsset("moka_pot", "pot_1", {{0.15, -0.043, 0.025}, 0}),
                  BuildAsset("moka_pot", "pot_2", {{0.15, 0.043, 0.025}, 0})},
                 "implicit");
  ASSERT_TRUE(w.m);
  Step(w, 2.0);
  for (const char* pot : {"pot_1", "pot_2"}) {
    EXPECT_TRUE(OnSite(w, Pos(w, pot), "stove/cook_region", false)) << pot;
    EXPECT_TRUE(InContact(w, pot, "stove")) << pot;
    EXPECT_GT(UpZ(w, pot), 0.999) << pot;
  }
  EXPECT_EQ(WarningCount(w.d.get()), 0);
}

// Bowl dropped into each open drawer (cabinet yaw 0: drawers open toward world -y).
class DrawerContents : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(DrawerContents, BowlInOpenDrawerPassesIn) {
  const auto& [cabinet, region] = GetParam();
  const double zc = region == "top_region" ? 0.186 : region == "middle_region" ? 0.117 : 0.047;
  const double q = -0.15;
  World w = Make({BuildAsset(cabinet, "support", {{0, 0, 0}, 0}),
                  BuildAsset("akita_black_bowl", "item", {{0.003, 0.011 + q, zc - 0.025}, 0})});
  ASSERT_TRUE(w.m);
  SetQpos(w, "support/" + region + "/joint", q);
  Step(w, 1.5);
  EXPECT_TRUE(InSite(w, Pos(w, "item"), "support/" + region));
  EXPECT_TRUE(InContact(w, "item", "support"));
  // Pushing the drawer closed carries the bowl inside; Close test q > 0.
  SetJointForce(w, "support/" + region + "/joint", 12.0);
  Step(w, 2.0);
  SetJointForce(w, "support/" + region + "/joint", 0.0);
  EXPECT_GT(Qpos(w, "support/" + region + "/joint"), 0.0);
  EXPECT_TRUE(InSite(w, Pos(w, "item"), "support/" + region)) << "bowl left the drawer";
}

INSTANTIATE_TEST_SUITE_P(
    Cabinets, DrawerContents,
    ::testing::Combine(::testing::Values("wooden_cabinet", "white_cabinet"),
                       ::testing::Values("top_region", "middle_region", "bottom_region")),
    [](const ::testing::TestParamInfo<std::tuple<std::string, std::string>>& p) {
      return std::get<0>(p.param) + "_" + std::get<1>(p.param);
    });

TEST(Articulation, DrawersPullOpenAndPushClosedByForces) {
  World w = Make({BuildAsset("wooden_cabinet", "cab", {{0, 0, 0}, 0.5})});
  ASSERT_TRUE(w.m);
  const int drawer = BodyId(w.m.get(), "cab/middle_region_drawer");
  ASSERT_GT(drawer, 0);
  // Pull along the cabinet's local -y, in world coordinates.
  const double fy = 15.0;
  w.d->xfrc_applied[6 * drawer + 0] = fy * std::sin(0.5);
  w.d->xfrc_applied[6 * drawer + 1] = -fy * std::cos(0.5);
  Step(w, 1.5);
  EXPECT_LT(Qpos(w, "cab/middle_region/joint"), -0.14) << "Open test fails";
  EXPECT_NEAR(Qpos(w, "cab/top_region/joint"), 0.0, 1e-4) << "neighbour drawer moved";
  for (int k = 0; k < 6; ++k) w.d->xfrc_applied[6 * drawer + k] = 0;
  const double open_q = Qpos(w, "cab/middle_region/joint");
  Step(w, 1.0);
  EXPECT_NEAR(Qpos(w, "cab/middle_region/joint"), open_q, 0.005) << "drawer drifts";
  w.d->xfrc_applied[6 * drawer + 0] = -fy * std::sin(0.5);
  w.d->xfrc_applied[6 * drawer + 1] = fy * std::cos(0.5);
  Step(w, 1.5);
  EXPECT_GT(Qpos(w, "cab/middle_region/joint"), 0.0) << "Close test fails";
  EXPECT_EQ(WarningCount(w.d.get()), 0);
}

TEST(Articulation, KnobTurnsOnAndStays) {
  World w = Make({BuildAsset("flat_stove", "stove", {{0, 0, 0}, 0})});
  ASSERT_TRUE(w.m);
  EXPECT_NEAR(Qpos(w, "stove/knob"), 0.0, 1e-9);
  SetJointForce(w, "stove/knob", 1.0);
  Step(w, 1.0);
  SetJointForce(w, "stove/knob", 0.0);
  const double q = Qpos(w, "stove/knob");
  EXPECT_GE(q, 0.5) << "TurnOn test fails";
  EXPECT_LE(q, 2.1 + 0.01);
  Step(w, 1.0);
  EXPECT_NEAR(Qpos(w, "stove/knob"), q, 0.01) << "knob drifts";
  SetJointForce(w, "stove/knob", -1.0);
  Step(w, 2.0);
  EXPECT_LT(Qpos(w, "stove/knob"), 0.0) << "TurnOff test fails";
}

TEST(Articulation, MicrowaveDoorSwingsOpenAndShut) {
  World w = Make({BuildAsset("microwave", "mw", {{0, 0, 0}, 0})});
  ASSERT_TRUE(w.m);
  SetJointForce(w, "mw/door", -0.5);
  Step(w, 1.5);
  EXPECT_LT(Qpos(w, "mw/door"), -1.3) << "Open test fails";
  SetJointForce(w, "mw/door", 0.0);
  Step(w, 0.5);  // the door coasts briefly (damping 0.5), then rests
  const double q = Qpos(w, "mw/door");
  EXPECT_LT(q, -1.3);
  Step(w, 1.0);
  EXPECT_NEAR(Qpos(w, "mw/door"), q, 0.005) << "door drifts";
  // The open door's free end points toward local -y (out of the front).
  const int handle = mj_name2id(w.m.get(), mjOBJ_GEOM, "mw/handle");
  ASSERT_GE(handle, 0);
  EXPECT_LT(w.d->geom_xpos[3 * handle + 1], -0.15);
  SetJointForce(w, "mw/door", 0.5);
  Step(w, 3.0);
  EXPECT_GT(Qpos(w, "mw/door"), -0.005) << "Close test fails";
  EXPECT_EQ(WarningCount(w.d.get()), 0);
}

}  // namespace
}  // namespace foresight::sim
