// Graspability with a generic parallel gripper (8 cm max aperture, 1 cm thick fingers, xyz +
// yaw position-controlled): drawer handles pull drawers open and push them shut, the knob fin
// turns the stove on, and small objects can be picked up by their body, rim or neck.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "sim/assets/asset_library.h"
#include "tests/assets/test_scene.h"

namespace foresight::sim {
namespace {

using testing::CompileXml;
using testing::DataPtr;
using testing::MinimalSceneXml;
using testing::ModelPtr;

// Gripper origin = centre between the fingertips; fingers hang down (-z) and close along the
// gripper's y axis. ctrl: x, y, z offsets from `start` (m), yaw (rad), finger half-opening (m).
// `horizontal`: fingers point along world +y instead and close along world z.
XmlFragment Gripper(const std::array<double, 3>& start, bool horizontal) {
  XmlFragment f;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g %g %g", start[0], start[1], start[2]);
  const std::string finger =
      "<geom type=\"box\" size=\"0.01 0.005 0.025\" pos=\"0 0 0.025\" mass=\"0.05\" "
      "friction=\"1 0.005 0.0001\" rgba=\"0.2 0.2 0.2 1\"/>";
  f.worldbody = std::string("<body name=\"g\" pos=\"") + buf + "\">\n" +
                "<joint name=\"gx\" type=\"slide\" axis=\"1 0 0\" damping=\"300\"/>\n"
                "<joint name=\"gy\" type=\"slide\" axis=\"0 1 0\" damping=\"300\"/>\n"
                "<joint name=\"gz\" type=\"slide\" axis=\"0 0 1\" damping=\"300\"/>\n"
                "<joint name=\"gyaw\" type=\"hinge\" axis=\"0 0 1\" damping=\"10\"/>\n" +
                std::string("<body name=\"hand\" quat=\"") +
                (horizontal ? "0.70710678 0.70710678 0 0" : "1 0 0 0") + "\">\n" +
                "<geom type=\"box\" size=\"0.012 0.05 0.01\" pos=\"0 0 0.06\" mass=\"0.5\"/>\n"
                "<body name=\"f1\"><joint name=\"f1\" type=\"slide\" axis=\"0 1 0\" "
                "limited=\"true\" range=\"0 0.04\" damping=\"20\"/>" +
                finger +
                "</body>\n"
                "<body name=\"f2\"><joint name=\"f2\" type=\"slide\" axis=\"0 -1 0\" "
                "limited=\"true\" range=\"0 0.04\" damping=\"20\"/>" +
                finger +
                "</body>\n"
                "</body>\n</body>\n";
  f.contacts = "<exclude body1=\"f1\" body2=\"f2\"/>\n";
  return f;
}

const char kActuators[] =
    "<actuator>\n"
    "<position joint=\"gx\" kp=\"8000\"/><position joint=\"gy\" kp=\"8000\"/>\n"
    "<position joint=\"gz\" kp=\"8000\"/><position joint=\"gyaw\" kp=\"200\"/>\n"
    "<position joint=\"f1\" kp=\"1000\"/><position joint=\"f2\" kp=\"1000\"/>\n"
    "</actuator>\n";

struct Waypoint {
  double duration_s;
  double x, y, z, yaw, half_open;  // targets relative to the start position
};

class Rig {
 public:
  Rig(const std::vector<XmlFragment>& assets, const std::array<double, 3>& start,
      bool horizontal = false) {
    std::vector<XmlFragment> frags = assets;
    frags.push_back(Gripper(start, horizontal));
    std::string xml = MinimalSceneXml(frags, "implicit");
    xml.replace(xml.find("</mujoco>"), 0, kActuators);
    if (const char* opt = std::getenv("GRASP_OPTION")) {
      xml.replace(xml.find("<option ") + 8, 0, opt);
    }
    std::string error;
    m_ = CompileXml(xml, &error);
    EXPECT_TRUE(m_) << error;
    EXPECT_EQ(error, "");
    if (!m_) return;
    d_.reset(mj_makeData(m_.get()));
    mj_forward(m_.get(), d_.get());
    cur_ = {0, 0, 0, 0, 0, 0};
  }
  bool ok() const { return m_ != nullptr; }
  // Moves linearly from the current targets to `w` over its duration.
  void Go(const Waypoint& w) {
    const std::array<double, 5> from{cur_[1], cur_[2], cur_[3], cur_[4], cur_[5]};
    const std::array<double, 5> to{w.x, w.y, w.z, w.yaw, w.half_open};
    const int n = static_cast<int>(std::lround(w.duration_s / m_->opt.timestep));
    for (int i = 1; i <= n; ++i) {
      const double a = static_cast<double>(i) / n;
      for (int k = 0; k < 4; ++k) d_->ctrl[k] = from[k] + a * (to[k] - from[k]);
      d_->ctrl[4] = d_->ctrl[5] = from[4] + a * (to[4] - from[4]);
      mj_step(m_.get(), d_.get());
    }
    cur_ = {0, w.x, w.y, w.z, w.yaw, w.half_open};
  }
  void SetJoint(const std::string& joint, double q) {
    d_->qpos[m_->jnt_qposadr[mj_name2id(m_.get(), mjOBJ_JOINT, joint.c_str())]] = q;
    mj_forward(m_.get(), d_.get());
  }
  double Q(const std::string& joint) const {
    return d_->qpos[m_->jnt_qposadr[mj_name2id(m_.get(), mjOBJ_JOINT, joint.c_str())]];
  }
  const double* Pos(const std::string& body) const {
    return d_->xpos + 3 * mj_name2id(m_.get(), mjOBJ_BODY, body.c_str());
  }
  int Warnings() const { return testing::WarningCount(d_.get()); }

 private:
  ModelPtr m_;
  DataPtr d_;
  std::array<double, 6> cur_{};
};

// The Open tasks pull the top drawer (LIBERO-Goal 3) and the middle drawer (Goal 0): the top
// handle is reachable top-down (fingers straddle the bar, one in the 2.5 cm gap), the middle
// one with a horizontal hand pinching the bar vertically. The bottom drawer is only pushed shut
// (LIBERO-10 task 3), which the Close test below covers.
struct HandleCase {
  std::string region;
  bool horizontal;
};

class DrawerHandle : public ::testing::TestWithParam<HandleCase> {};

TEST_P(DrawerHandle, GripperPullsDrawerOpenAndPushesItShut) {
  const HandleCase& hc = GetParam();
  const double region_z = hc.region == "top_region" ? 0.186 : 0.117;
  const double bar_y = -0.111, bar_z = region_z - 0.009;  // handle bar centre (cabinet yaw 0)
  const std::string joint = "cab/" + hc.region + "/joint";
  const std::vector<XmlFragment> cab = {BuildAsset("white_cabinet", "cab", {{0, 0, 0}, 0})};
  std::array<double, 3> in{};  // grasp position relative to the start
  double open = 0;
  std::unique_ptr<Rig> rig;
  if (hc.horizontal) {
    // Fingertips 8 mm past the bar centre, approaching from the front.
    const double back = 0.10;
    rig = std::make_unique<Rig>(cab, std::array<double, 3>{0, bar_y + 0.008 - back, bar_z}, true);
    in = {0, back, 0};
    open = 0.025;
  } else {
    const double above = 0.10;
    rig = std::make_unique<Rig>(cab, std::array<double, 3>{0, bar_y, bar_z - 0.004 + above});
    in = {0, 0, -above};
    open = 0.0175;
  }
  ASSERT_TRUE(rig->ok());
  rig->Go({0.4, 0, 0, 0, 0, open});
  rig->Go({1.0, in[0], in[1], in[2], 0, open});         // fingers around the bar
  rig->Go({0.5, in[0], in[1], in[2], 0, 0.0});          // close on it
  rig->Go({2.5, in[0], in[1] - 0.155, in[2], 0, 0.0});  // pull toward -y
  rig->Go({0.5, in[0], in[1] - 0.155, in[2], 0, 0.0});
  EXPECT_LT(rig->Q(joint), -0.14) << "Open test fails after pulling the handle";
  rig->Go({2.5, in[0], in[1] + 0.008, in[2], 0, 0.0});  // push back past closed
  rig->Go({0.5, in[0], in[1] + 0.008, in[2], 0, 0.0});
  EXPECT_GT(rig->Q(joint), 0.0) << "Close test fails after pushing the handle";
  EXPECT_EQ(rig->Warnings(), 0);
}

INSTANTIATE_TEST_SUITE_P(Cabinet, DrawerHandle,
                         ::testing::Values(HandleCase{"top_region", false},
                                           HandleCase{"middle_region", true}),
                         [](const ::testing::TestParamInfo<HandleCase>& p) {
                           return p.param.region;
                         });

TEST(DrawerFront, ClosedGripperPushesOpenBottomDrawerShutByItsHandle) {
  // Bottom drawer open at -0.15: its handle bar's front face is at y -0.117 - 0.15. Pushing the
  // bar (not the front panel) keeps the hand 3.7 cm clear of the middle drawer's front.
  const double bar_front = -0.117 - 0.15, tip_z = 0.030;
  Rig rig({BuildAsset("white_cabinet", "cab", {{0, 0, 0}, 0})},
          {0, bar_front - 0.05, tip_z + 0.08});
  ASSERT_TRUE(rig.ok());
  rig.SetJoint("cab/bottom_region/joint", -0.15);
  // Hand turned 90 deg: its narrow side (and a 1 cm finger width) faces the cabinet.
  const double yaw = M_PI / 2, travel = 0.05 + 0.15 + 0.003 - 0.01;
  rig.Go({0.5, 0, 0, 0, yaw, 0.0});
  rig.Go({1.0, 0, 0, -0.08, yaw, 0.0});  // fingertips down in front of the bar
  rig.Go({3.0, 0, travel, -0.08, yaw, 0.0});
  rig.Go({0.5, 0, travel, -0.08, yaw, 0.0});
  EXPECT_GT(rig.Q("cab/bottom_region/joint"), 0.0) << "Close test fails after pushing";
  EXPECT_EQ(rig.Warnings(), 0);
}

TEST(KnobFin, GripperTurnsStoveOn) {
  Rig rig({BuildAsset("flat_stove", "stove", {{0, 0, 0}, 0})}, {0, 0, 0.047 + 0.08});
  ASSERT_TRUE(rig.ok());
  rig.Go({0.4, 0, 0, 0, 0, 0.03});
  rig.Go({1.0, 0, 0, -0.08, 0, 0.03});    // fingers either side of the fin
  rig.Go({0.5, 0, 0, -0.08, 0, 0.0});     // pinch
  rig.Go({1.5, 0, 0, -0.08, 0.9, 0.0});   // twist
  rig.Go({0.5, 0, 0, -0.08, 0.9, 0.03});  // release
  rig.Go({0.5, 0, 0, 0.0, 0.9, 0.03});    // lift away
  EXPECT_GE(rig.Q("stove/knob"), 0.5) << "TurnOn test fails after twisting the fin";
  EXPECT_EQ(rig.Warnings(), 0);
}

// LIBERO-Goal task 5 pushes the plate across the table: it slides flat, without tipping.
TEST(PlatePush, ClosedGripperPushesPlateFlat) {
  // Fingertips 1 cm above the table, just outside the rim at -y, hand narrow side first.
  Rig rig({BuildAsset("plate", "obj", {{0, 0, 0}, 0})}, {0, -0.069 - 0.02, 0.01 + 0.08});
  ASSERT_TRUE(rig.ok());
  const double yaw = M_PI / 2;
  rig.Go({0.5, 0, 0, 0, yaw, 0.0});
  rig.Go({1.0, 0, 0, -0.08, yaw, 0.0});
  rig.Go({3.0, 0, 0.15, -0.08, yaw, 0.0});  // push 13 cm past first contact
  rig.Go({0.5, 0, 0.15, -0.08, yaw, 0.0});
  EXPECT_GT(rig.Pos("obj")[1], 0.10) << "plate did not slide";
  EXPECT_LT(std::abs(rig.Pos("obj")[0]), 0.02) << "plate veered";
  EXPECT_LT(std::abs(rig.Pos("obj")[2]), 0.003) << "plate lifted or tipped";
  EXPECT_EQ(rig.Warnings(), 0);
}

// Pick-up of an object at `grasp` (object frame, fingertip centre) with gripper `yaw`.
struct Pick {
  std::string category;
  std::array<double, 3> grasp;
  double yaw;
  double half_open;  // pre-grasp finger half-opening, m (<= 0.04)
};

class Picking : public ::testing::TestWithParam<Pick> {};

TEST_P(Picking, LiftsTenCentimetresWithoutSlipping) {
  const Pick& p = GetParam();
  const double above = 0.14;
  Rig rig({BuildAsset(p.category, "obj", {{0, 0, 0}, 0})},
          {p.grasp[0], p.grasp[1], p.grasp[2] + above});
  ASSERT_TRUE(rig.ok());
  rig.Go({0.3, 0, 0, 0, p.yaw, p.half_open});
  rig.Go({1.0, 0, 0, -above, p.yaw, p.half_open});
  rig.Go({0.6, 0, 0, -above, p.yaw, 0.0});
  const double z0 = rig.Pos("obj")[2], g0 = rig.Pos("g")[2];
  rig.Go({1.0, 0, 0, -above + 0.10, p.yaw, 0.0});
  rig.Go({1.0, 0, 0, -above + 0.10, p.yaw, 0.0});  // hold
  const double obj_rise = rig.Pos("obj")[2] - z0, grip_rise = rig.Pos("g")[2] - g0;
  std::printf("%s: lifted %.4f m, slip %.4f m\n", p.category.c_str(), obj_rise,
              grip_rise - obj_rise);
  EXPECT_GT(obj_rise, 0.08) << p.category << " was not lifted";
  // MuJoCo's soft contacts let a pinched object creep: over 2 s of lifting and holding we
  // measured 2-14 mm with the default pyramidal cone, and 0.1-6 mm (bowl rim 11 mm) with
  // cone="elliptic" impratio="10" (set GRASP_OPTION='cone="elliptic" impratio="10" ').
  EXPECT_LT(grip_rise - obj_rise, 0.02) << p.category << " slipped in the grasp";
  EXPECT_EQ(rig.Warnings(), 0);
}

const Pick kPicks[] = {
    {"alphabet_soup", {0, 0, 0.04}, 0, 0.04},
    {"tomato_sauce", {0, 0, 0.04}, 0, 0.04},
    {"cream_cheese", {0, 0, 0.004}, 0, 0.035},
    {"butter", {0, 0, 0.003}, 0, 0.03},
    {"chocolate_pudding", {0, 0, 0.006}, 0, 0.035},
    {"cookies", {0, 0, 0.004}, 0, 0.04},
    {"milk", {0, 0, 0.085}, 0, 0.035},
    {"orange_juice", {0, 0, 0.085}, 0, 0.035},
    {"ketchup", {0, 0, 0.08}, M_PI / 2, 0.03},
    {"salad_dressing", {0, 0, 0.08}, M_PI / 2, 0.03},
    {"bbq_sauce", {0, 0, 0.07}, M_PI / 2, 0.025},
    {"wine_bottle", {0, 0, 0.125}, 0, 0.02},
    {"black_book", {0, 0, 0.09}, M_PI / 2, 0.03},
    {"akita_black_bowl", {0.049, 0, 0.03}, M_PI / 2, 0.012},  // pinch the rim wall
    {"glazed_rim_porcelain_ramekin", {0.042, 0, 0.022}, M_PI / 2, 0.012},
    {"porcelain_mug", {-0.045, 0, 0.07}, M_PI / 2, 0.012},  // rim opposite the handle
    {"white_yellow_mug", {-0.051, 0, 0.07}, M_PI / 2, 0.012},
    {"red_coffee_mug", {-0.044, 0, 0.09}, M_PI / 2, 0.012},
    {"moka_pot", {0, 0, 0.105}, 0, 0.04},  // upper chamber
};

INSTANTIATE_TEST_SUITE_P(Objects, Picking, ::testing::ValuesIn(kPicks),
                         [](const ::testing::TestParamInfo<Pick>& p) { return p.param.category; });

}  // namespace
}  // namespace foresight::sim
