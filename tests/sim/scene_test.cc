#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/robot_xml.h"
#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::SimTest;

class SceneTest : public SimTest {};

TEST_F(SceneTest, ParsesAndNamesEveryArena) {
  for (const char* name : {"tabletop", "kitchen", "floor", "living_room", "study"}) {
    EXPECT_EQ(ArenaName(ParseArena(name)), name);
  }
  EXPECT_THROW(ParseArena("garage"), Error);
}

TEST_F(SceneTest, ArenaFactsMatchTheSpec) {
  const ArenaInfo t = GetArenaInfo(Arena::kTabletop);
  EXPECT_DOUBLE_EQ(t.robot_base_pos[0], -0.66);
  EXPECT_DOUBLE_EQ(t.support_top_z, 0.90);
  EXPECT_DOUBLE_EQ(t.agentview_pos[2], 1.6104);
  const ArenaInfo s = GetArenaInfo(Arena::kStudy);
  EXPECT_DOUBLE_EQ(s.robot_base_pos[0], -0.75);
  EXPECT_DOUBLE_EQ(s.workspace_offset[0], -0.2);
  EXPECT_DOUBLE_EQ(s.support_top_z, 0.867);
  const ArenaInfo f = GetArenaInfo(Arena::kFloor);
  EXPECT_FALSE(f.has_table);
  EXPECT_DOUBLE_EQ(f.robot_base_pos[2], 0.0);
  const ArenaInfo l = GetArenaInfo(Arena::kLivingRoom);
  EXPECT_DOUBLE_EQ(l.robot_base_pos[0], -0.51);
  EXPECT_DOUBLE_EQ(l.robot_base_pos[2], 0.42);
  EXPECT_DOUBLE_EQ(l.table_size[1], 1.6);
}

// Every arena compiles, the table top is where ArenaInfo says, and the start pose puts the grip
// site where LIBERO's robot has it (0.4515 m in front of and 0.2613 m above the base).
TEST_F(SceneTest, EveryArenaCompilesWithRobotAtSpecPose) {
  for (Arena arena :
       {Arena::kTabletop, Arena::kKitchen, Arena::kFloor, Arena::kLivingRoom, Arena::kStudy}) {
    SCOPED_TRACE(ArenaName(arena));
    auto model = Scene(arena);
    const ArenaInfo info = GetArenaInfo(arena);
    Env env(model);
    const mjData* d = env.data();
    const mjtNum* grip = d->site_xpos + 3 * model->robot().grip_site;
    EXPECT_NEAR(grip[0] - info.robot_base_pos[0], 0.4515, 2e-3);
    EXPECT_NEAR(grip[1] - info.robot_base_pos[1], 0.0, 1e-6);
    EXPECT_NEAR(grip[2] - info.robot_base_pos[2], 0.2613, 2e-3);
    // Hand approach axis points down, tilted ~3.3 degrees toward the base.
    const mjtNum* r = d->xmat + 9 * model->robot().hand_body;
    EXPECT_NEAR(r[8], -0.998, 2e-3);
    EXPECT_EQ(d->ncon, 0) << "robot touches something at the start pose";
    if (info.has_table) {
      const int g = model->RequireId(mjOBJ_GEOM, kTableTopGeom);
      const double top = d->geom_xpos[3 * g + 2] + model->raw()->geom_size[3 * g + 2];
      EXPECT_NEAR(top, info.support_top_z, 1e-9);
    } else {
      EXPECT_EQ(model->Id(mjOBJ_BODY, kTableBody), -1);
    }
    const int cam = model->robot().agentview_camera;
    ASSERT_GE(cam, 0);
    EXPECT_DOUBLE_EQ(model->raw()->cam_fovy[cam], 45.0);
    EXPECT_DOUBLE_EQ(model->raw()->cam_fovy[model->robot().eye_in_hand_camera], 75.0);
  }
}

TEST_F(SceneTest, CompilerAndOptionSettings) {
  SceneXmlOptions o;
  o.offscreen_width = 128;
  o.offscreen_height = 96;
  const std::string xml = ComposeSceneXml(o, {});
  EXPECT_NE(xml.find("autolimits=\"true\""), std::string::npos);
  auto model = Model::FromXmlString(xml, "settings");
  const mjModel* m = model->raw();
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  EXPECT_EQ(m->vis.global.offwidth, 128);
  EXPECT_EQ(m->vis.global.offheight, 96);
  // Joint limits, damping and the base/link1 exclusion.
  const RobotIds& ids = model->robot();
  EXPECT_TRUE(m->jnt_limited[ids.arm_joints[3]]);
  EXPECT_NEAR(m->jnt_range[2 * ids.arm_joints[3]], -3.0718, 1e-9);
  EXPECT_NEAR(m->dof_damping[ids.arm_dof_adr[0]], 0.1, 1e-12);
  EXPECT_NEAR(m->dof_damping[ids.arm_dof_adr[6]], 0.01, 1e-12);
  EXPECT_EQ(m->nexclude, 1);
  double arm_mass = 0;
  for (int b = 0; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "";
    if (name.rfind("robot0/", 0) == 0) arm_mass += m->body_mass[b];
  }
  EXPECT_NEAR(arm_mass, 18.0, 2.0);  // Franka Panda arm + hand: ~18 kg
}

TEST_F(SceneTest, IntegratorOption) {
  SceneXmlOptions o;
  o.integrator = "Euler";
  EXPECT_EQ(Model::FromXmlString(ComposeSceneXml(o, {}), "euler")->raw()->opt.integrator,
            mjINT_EULER);
  o.integrator = "implicitfast";
  EXPECT_THROW(ComposeSceneXml(o, {}), Error);
}

// Fragments land in their sections; object freejoints do not inherit the arm's joint defaults.
TEST_F(SceneTest, FragmentsAreInsertedAndObjectsUnaffectedByArmDefaults) {
  XmlFragment f;
  f.assets = "<material name=\"box_1/mat\" rgba=\"0 0 1 1\"/>\n";
  f.worldbody =
      "<body name=\"box_1\" pos=\"0 0 0.9\"><freejoint name=\"box_1/joint\"/>"
      "<geom type=\"box\" size=\"0.02 0.02 0.02\" pos=\"0 0 0.02\" material=\"box_1/mat\"/>"
      "</body>\n";
  f.sensors = "<framepos name=\"box_1/pos\" objtype=\"body\" objname=\"box_1\"/>\n";
  auto model = Scene(Arena::kTabletop, {f});
  const mjModel* m = model->raw();
  const int j = model->RequireId(mjOBJ_JOINT, "box_1/joint");
  EXPECT_EQ(m->jnt_type[j], mjJNT_FREE);
  EXPECT_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.0);
  EXPECT_EQ(m->dof_damping[m->jnt_dofadr[j]], 0.0);
  EXPECT_EQ(m->nsensor, 1);
  // The box rests on the table: after 1 s it has not moved.
  Env env(model);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(env.Step(NoOpAction()).ok);
  const int b = model->RequireId(mjOBJ_BODY, "box_1");
  EXPECT_NEAR(env.data()->xpos[3 * b + 2], 0.9, 2e-3);
  EXPECT_NEAR(env.data()->xpos[3 * b + 0], 0.0, 1e-3);
}

// A cluttered scene (48 boxes dropped in a pile, ~200 contacts) fits the contact/constraint
// and stack sizes the composed scene reserves: no MuJoCo warning, no error.
TEST_F(SceneTest, ClutteredSceneFitsMemoryLimits) {
  XmlFragment f;
  for (int i = 0; i < 48; ++i) {
    const double x = -0.1 + 0.045 * (i % 4), y = -0.1 + 0.045 * ((i / 4) % 4);
    const double z = 0.92 + 0.05 * (i / 16);
    f.worldbody += StrCat("<body name=\"b", i, "\" pos=\"", x, " ", y, " ", z,
                          "\"><freejoint/><geom type=\"box\" size=\"0.02 0.02 0.02\"/></body>\n");
  }
  auto model = Scene(Arena::kTabletop, {f});
  Env env(model);
  int max_contacts = 0;
  for (int t = 0; t < 15; ++t) {
    const StepResult r = env.Step(NoOpAction());
    ASSERT_TRUE(r.ok) << r.failure_reason;
    max_contacts = std::max(max_contacts, env.data()->ncon);
  }
  EXPECT_GT(max_contacts, 100);
}

}  // namespace
}  // namespace foresight::sim
