// Each predicate on constructed states of a small hand-written scene that follows the asset
// naming contract (sim/predicates/scene_index.h): true and false cases, and LIBERO's quirks.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "core/error.h"
#include "sim/predicates/articulation.h"
#include "sim/predicates/registry.h"
#include "sim/predicates/scene_index.h"

namespace foresight::sim {
namespace {

// Table top at z 0.9. Plate and bowl are free bodies; the cabinet's top drawer slides along y;
// the stove knob and microwave door are hinges. Zone and region sites as in real scenes.
constexpr char kSceneXml[] = R"(
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="main_table" pos="0 0 0.45"><geom type="box" size="0.5 0.6 0.45"/></body>
    <site name="main_table/zone" type="box" pos="0.1 0.1 0.895" size="0.04 0.04 0.007"/>
    <site name="main_table/rotated_zone" type="box" pos="-0.1 -0.3 0.895" size="0.08 0.02 0.007"
          euler="0 0 90"/>
    <body name="plate_1" pos="0 0 0.9">
      <freejoint name="plate_1/joint"/>
      <geom type="cylinder" size="0.07 0.01" pos="0 0 0.01" mass="0.1"/>
    </body>
    <body name="bowl_1" pos="0.3 0 0.9">
      <freejoint name="bowl_1/joint"/>
      <geom type="box" size="0.04 0.04 0.025" pos="0 0 0.025" mass="0.1"/>
    </body>
    <body name="cab_1" pos="-0.3 0 0.9">
      <geom type="box" size="0.12 0.1 0.005" pos="0 0 0.215"/>
      <site name="cab_1/top_side" type="box" pos="0 0 0.222" size="0.125 0.094 0.0015"/>
      <body name="cab_1/top_drawer" pos="0 0 0.1">
        <joint name="cab_1/top_region/joint" type="slide" axis="0 1 0" range="-0.16 0.01"/>
        <geom type="box" size="0.1 0.08 0.005"/>
        <site name="cab_1/top_region" type="box" pos="0 0 0.035" size="0.102 0.076 0.03"/>
      </body>
    </body>
    <body name="stove_1" pos="0.3 0.3 0.9">
      <geom type="box" size="0.15 0.1 0.01" pos="0.1 0 0.01"/>
      <site name="stove_1/cook_region" type="box" pos="0.15 0 0.02" size="0.075 0.075 0.0025"/>
      <body name="stove_1/knob_body" pos="0 0 0.03">
        <joint name="stove_1/knob" type="hinge" axis="0 0 1" range="-0.005 2.1"/>
        <geom type="cylinder" size="0.01 0.01"/>
      </body>
    </body>
    <body name="mw_1" pos="0.3 -0.4 0.9">
      <geom type="box" size="0.1 0.1 0.01"/>
      <site name="mw_1/heating_region" type="box" pos="0 0.01 0.096" size="0.12 0.0835 0.08"/>
      <body name="mw_1/door_body" pos="-0.17 -0.09 0.1">
        <joint name="mw_1/door" type="hinge" axis="0 0 1" range="-2.094 0"/>
        <geom type="box" size="0.1 0.01 0.08" pos="0.1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

class PredicatesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char err[1000] = "";
    auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "scene.xml", sizeof(kSceneXml));
    const int f = mj_findFileVFS(vfs.get(), "scene.xml");
    std::memcpy(vfs->filedata[f], kSceneXml, sizeof(kSceneXml) - 1);
    vfs->filesize[f] = sizeof(kSceneXml) - 1;
    m_ = mj_loadXML("scene.xml", vfs.get(), err, sizeof(err));
    mj_deleteVFS(vfs.get());
    ASSERT_NE(m_, nullptr) << err;
    d_ = mj_makeData(m_);
    index_ = std::make_unique<SceneIndex>(
        m_, std::map<std::string, std::string>{{"plate_1", "plate"},
                                               {"bowl_1", "akita_black_bowl"},
                                               {"cab_1", "wooden_cabinet"},
                                               {"stove_1", "flat_stove"},
                                               {"mw_1", "microwave"}});
    mj_forward(m_, d_);
  }
  void TearDown() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }

  // Moves a free body's origin (identity orientation) and recomputes positions and contacts.
  void Place(const std::string& body, double x, double y, double z) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, (body + "/joint").c_str());
    double* q = d_->qpos + m_->jnt_qposadr[j];
    q[0] = x, q[1] = y, q[2] = z, q[3] = 1, q[4] = q[5] = q[6] = 0;
    mj_forward(m_, d_);
  }
  void SetJoint(const std::string& joint, double value) {
    d_->qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, joint.c_str())]] = value;
    mj_forward(m_, d_);
  }
  bool Eval(const std::string& pred, std::vector<std::string> args) {
    return BindAtom({pred, std::move(args)}, *index_)->Holds(m_, d_);
  }

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<SceneIndex> index_;
};

TEST_F(PredicatesTest, OnObjectNeedsContactHeightOrderAndCentring) {
  Place("plate_1", 0, 0, 0.9);
  Place("bowl_1", 0.01, 0.01, 0.919);  // 1 mm into the plate top (0.92)
  EXPECT_TRUE(Eval("On", {"bowl_1", "plate_1"}));
  EXPECT_FALSE(Eval("On", {"plate_1", "bowl_1"}));  // support must not be above the item
  Place("bowl_1", 0.035, 0, 0.919);                 // touching but 3.5 cm off-centre
  EXPECT_FALSE(Eval("On", {"bowl_1", "plate_1"}));
  Place("bowl_1", 0.029, 0, 0.919);
  EXPECT_TRUE(Eval("On", {"bowl_1", "plate_1"}));
  Place("bowl_1", 0, 0, 0.95);  // centred above but not touching
  EXPECT_FALSE(Eval("On", {"bowl_1", "plate_1"}));
}

TEST_F(PredicatesTest, OnTableZoneIsAPureSlabTest) {
  Place("bowl_1", 0.1, 0.1, 0.9);  // resting on the table inside the zone
  EXPECT_TRUE(Eval("On", {"bowl_1", "main_table/zone"}));
  // Quirk kept from LIBERO: zones have no parent, so no contact is needed; anything whose
  // origin is within 10 cm above the zone counts (e.g. an object still held by the gripper).
  Place("bowl_1", 0.1, 0.1, 0.99);
  EXPECT_TRUE(Eval("On", {"bowl_1", "main_table/zone"}));
  Place("bowl_1", 0.1, 0.1, 1.01);  // above the slab (site z 0.895 + 0.007 + 0.10)
  EXPECT_FALSE(Eval("On", {"bowl_1", "main_table/zone"}));
  Place("bowl_1", 0.1, 0.1, 0.89);  // below the slab's lower face (0.895 + 0.007 - 0.005)
  EXPECT_FALSE(Eval("On", {"bowl_1", "main_table/zone"}));
  Place("bowl_1", 0.145, 0.1, 0.9);  // outside in x (half-size 4 cm)
  EXPECT_FALSE(Eval("On", {"bowl_1", "main_table/zone"}));
}

TEST_F(PredicatesTest, OnFixtureRegionAlsoNeedsContactWithTheFixture) {
  Place("bowl_1", 0.45, 0.3, 0.919);  // on the stove plate top (z 0.92), over the cook region
  EXPECT_TRUE(Eval("On", {"bowl_1", "stove_1/cook_region"}));
  Place("bowl_1", 0.45, 0.3, 0.94);  // inside the slab, but hovering
  EXPECT_FALSE(Eval("On", {"bowl_1", "stove_1/cook_region"}));
  Place("bowl_1", 0.34, 0.3, 0.919);  // touching the stove, outside the 7.5 cm half-width
  EXPECT_FALSE(Eval("On", {"bowl_1", "stove_1/cook_region"}));
}

TEST_F(PredicatesTest, InIsPointInBoxWithOneCentimetreLowerSlackAndMovesWithTheDrawer) {
  // Drawer region centre: z 0.9 + 0.1 + 0.035 = 1.035, half z 0.03 -> box z (1.005, 1.065).
  Place("bowl_1", -0.3, 0, 1.01);
  EXPECT_TRUE(Eval("In", {"bowl_1", "cab_1/top_region"}));
  Place("bowl_1", -0.3, 0, 0.999);  // 6 mm under the box, within LIBERO's 1 cm slack
  EXPECT_TRUE(Eval("In", {"bowl_1", "cab_1/top_region"}));
  Place("bowl_1", -0.3, 0, 0.99);
  EXPECT_FALSE(Eval("In", {"bowl_1", "cab_1/top_region"}));
  Place("bowl_1", -0.3, 0, 1.01);
  SetJoint("cab_1/top_region/joint", -0.15);  // drawer pulled out 15 cm without the bowl
  EXPECT_FALSE(Eval("In", {"bowl_1", "cab_1/top_region"}));
  Place("bowl_1", -0.3, -0.15, 1.01);
  EXPECT_TRUE(Eval("In", {"bowl_1", "cab_1/top_region"}));
}

TEST_F(PredicatesTest, InUsesTheSiteBoxRotatedIntoWorldAxes) {
  // Half-size (0.08, 0.02) rotated 90 deg about z: world half extents (0.02, 0.08).
  Place("bowl_1", -0.1, -0.3 + 0.07, 0.9);
  EXPECT_TRUE(Eval("In", {"bowl_1", "main_table/rotated_zone"}));
  Place("bowl_1", -0.1 + 0.07, -0.3, 0.9);
  EXPECT_FALSE(Eval("In", {"bowl_1", "main_table/rotated_zone"}));
}

TEST_F(PredicatesTest, DrawerOpenCloseThresholds) {
  const std::string drawer = "cab_1/top_region";
  SetJoint(drawer + "/joint", -0.15);
  EXPECT_TRUE(Eval("Open", {drawer}));
  EXPECT_FALSE(Eval("Close", {drawer}));
  SetJoint(drawer + "/joint", -0.14);  // strict: exactly at the threshold is not open
  EXPECT_FALSE(Eval("Open", {drawer}));
  SetJoint(drawer + "/joint", -0.05);  // half open: neither
  EXPECT_FALSE(Eval("Open", {drawer}));
  EXPECT_FALSE(Eval("Close", {drawer}));
  // Our documented tolerance (articulation.h): flush (q = 0) and 4 mm out count as closed;
  // LIBERO would need q > 0.
  SetJoint(drawer + "/joint", 0.0);
  EXPECT_TRUE(Eval("Close", {drawer}));
  SetJoint(drawer + "/joint", -0.004);
  EXPECT_TRUE(Eval("Close", {drawer}));
  SetJoint(drawer + "/joint", -0.006);
  EXPECT_FALSE(Eval("Close", {drawer}));
}

TEST_F(PredicatesTest, MicrowaveDoorThresholds) {
  SetJoint("mw_1/door", -1.5);
  EXPECT_TRUE(Eval("Open", {"mw_1"}));
  EXPECT_FALSE(Eval("Close", {"mw_1"}));
  SetJoint("mw_1/door", -1.2);
  EXPECT_FALSE(Eval("Open", {"mw_1"}));
  SetJoint("mw_1/door", -0.004);
  EXPECT_TRUE(Eval("Close", {"mw_1"}));
  SetJoint("mw_1/door", -0.006);
  EXPECT_FALSE(Eval("Close", {"mw_1"}));
}

TEST_F(PredicatesTest, StoveKnobThresholdsAndCaseInsensitiveNames) {
  SetJoint("stove_1/knob", 0.5);
  EXPECT_TRUE(Eval("TurnOn", {"stove_1"}));
  EXPECT_TRUE(Eval("Turnon", {"stove_1"}));  // LIBERO's BDDL spelling
  SetJoint("stove_1/knob", 0.49);
  EXPECT_FALSE(Eval("TurnOn", {"stove_1"}));
  // Quirk kept from LIBERO: at rest (q = 0) the stove is neither on nor off.
  SetJoint("stove_1/knob", 0.0);
  EXPECT_FALSE(Eval("TurnOn", {"stove_1"}));
  EXPECT_FALSE(Eval("TurnOff", {"stove_1"}));
  SetJoint("stove_1/knob", -0.004);
  EXPECT_TRUE(Eval("TurnOff", {"stove_1"}));
}

TEST_F(PredicatesTest, ConjunctionNeedsEveryAtomAtOnce) {
  Conjunction goal({{"TurnOn", {"stove_1"}}, {"Open", {"mw_1"}}}, *index_);
  SetJoint("stove_1/knob", 1.0);
  EXPECT_FALSE(goal.Holds(m_, d_));
  EXPECT_EQ(goal.AtomValues(m_, d_), (std::vector<bool>{true, false}));
  SetJoint("mw_1/door", -1.5);
  EXPECT_TRUE(goal.Holds(m_, d_));
}

std::string BindError(const SceneIndex& index, const Atom& atom) {
  try {
    BindAtom(atom, index);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(PredicatesTest, BindingErrorsNameTheAtomAndTheProblem) {
  EXPECT_NE(BindError(*index_, {"Above", {"bowl_1", "plate_1"}}).find("unknown predicate 'Above'"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"On", {"bowl_1"}}).find("takes 2 argument(s), got 1"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"In", {"bowl_1", "plate_1"}}).find("must be a region"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"On", {"cup_1", "plate_1"}}).find("no body named 'cup_1'"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"In", {"bowl_1", "cab_1/attic"}}).find("no site named"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"Open", {"stove_1"}}).find("is a knob"), std::string::npos);
  EXPECT_NE(BindError(*index_, {"Open", {"cab_1"}}).find("one joint per region"),
            std::string::npos);
  EXPECT_NE(BindError(*index_, {"Close", {"plate_1"}}).find("not an articulated fixture"),
            std::string::npos);
  // The region's parent must exist as a body for the region to count.
  EXPECT_EQ(BindError(*index_, {"On", {"bowl_1", "cab_1/top_side"}}), "");
}

}  // namespace
}  // namespace foresight::sim
