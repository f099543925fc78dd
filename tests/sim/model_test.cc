#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <thread>
#include <vector>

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

// mj_loadXML keeps the last parsed model in a global that each load frees (mj_freeLastXML):
// concurrent loads freed it twice. `foresight demos --jobs 14` crashed within seconds of every
// start on a 16-core machine until loads took one lock.
TEST_F(ModelTest, ConcurrentLoadsAreSafe) {
  const std::string xml = ComposeSceneXml(SceneXmlOptions{}, {});
  constexpr int kThreads = 8, kLoads = 6;
  std::vector<int> loaded(kThreads, 0), rejected(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kLoads; ++i) {
        loaded[t] += Model::FromXmlString(xml, "scene")->raw()->nq > 0;
        // A model without the robot compiles in microseconds: many loads end at once.
        for (int k = 0; k < 20; ++k) {
          rejected[t] += !ErrorOf([] {
                            Model::FromXmlString(
                                "<mujoco><worldbody><geom size=\"1 1 1\" type=\"plane\"/>"
                                "</worldbody></mujoco>",
                                "bare");
                          }).empty();
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(loaded[t], kLoads);
    EXPECT_EQ(rejected[t], 20 * kLoads);
  }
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
