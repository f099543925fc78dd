#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "core/error.h"
#include "sim/robot_xml.h"
#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using ::testing::HasSubstr;
using testing::SimTest;

class ModelTest : public SimTest {};

std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(ModelTest, MissingFileNamesThePath) {
  const std::string msg = ErrorOf([] { Model::FromFile("/nonexistent/scene.xml"); });
  EXPECT_THAT(msg, HasSubstr("/nonexistent/scene.xml"));
  EXPECT_THAT(msg, HasSubstr("not found"));
}

TEST_F(ModelTest, MalformedFileNamesThePathAndMujocosMessage) {
  const std::string path = ::testing::TempDir() + "/malformed_scene.xml";
  std::ofstream(path) << "<mujoco><worldbody><body name=\"a\"><geom type=\"sphere\"/>"
                         "</worldbody></mujoco>";
  const std::string msg = ErrorOf([&] { Model::FromFile(path); });
  EXPECT_THAT(msg, HasSubstr(path));
  EXPECT_THAT(msg, HasSubstr("XML"));  // MuJoCo's "XML parse error ..."
  std::remove(path.c_str());
}

TEST_F(ModelTest, InvalidXmlStringNamesSourceAndMujocosMessage) {
  SceneXmlOptions o;
  std::string xml = ComposeSceneXml(o, {});
  xml.replace(xml.find("integrator=\"implicit\""), 21, "integrator=\"implicitfast\"");
  const std::string msg = ErrorOf([&] { Model::FromXmlString(xml, "my task"); });
  EXPECT_THAT(msg, HasSubstr("my task"));
  EXPECT_THAT(msg, HasSubstr("invalid keyword"));
}

TEST_F(ModelTest, SceneWithoutRobotIsRejected) {
  const std::string msg = ErrorOf([] {
    Model::FromXmlString(
        "<mujoco><worldbody><geom type=\"plane\" size=\"1 1 1\"/>"
        "</worldbody></mujoco>",
        "bare");
  });
  EXPECT_THAT(msg, HasSubstr("bare"));
  EXPECT_THAT(msg, HasSubstr("robot0/joint1"));
}

TEST_F(ModelTest, IdLookups) {
  auto model = Scene();
  EXPECT_GE(model->Id(mjOBJ_BODY, RobotNames::kHand), 0);
  EXPECT_EQ(model->Id(mjOBJ_BODY, "no_such_body"), -1);
  const std::string msg = ErrorOf([&] { model->RequireId(mjOBJ_SITE, "no_such_site"); });
  EXPECT_THAT(msg, HasSubstr("no_such_site"));
  EXPECT_THAT(msg, HasSubstr("site"));
  const RobotIds& ids = model->robot();
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model->raw()->actuator_trnid[2 * ids.arm_actuators[i]], ids.arm_joints[i]);
  }
}

TEST_F(ModelTest, MujocoErrorsThrowInsteadOfExiting) {
  InstallMujocoHandlers();
  EXPECT_THROW(mju_error("deliberate test error"), Error);
  const std::string msg = ErrorOf([] { mju_error_i("deliberate error %d", 7); });
  EXPECT_THAT(msg, HasSubstr("deliberate error 7"));
}

}  // namespace
}  // namespace foresight::sim
