// Shared helpers for the simulator tests.
#ifndef FORESIGHT_TESTS_SIM_SIM_TEST_UTIL_H_
#define FORESIGHT_TESTS_SIM_SIM_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/env.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/scene_xml.h"

namespace foresight::sim::testing {

inline EnvOptions Sized(int px) {
  EnvOptions o;
  o.image_width = o.image_height = px;
  return o;
}
inline RenderOptions RenderSized(int px) {
  RenderOptions o;
  o.width = o.height = px;
  return o;
}

// Fails a test on any MuJoCo warning, unless the test calls ExpectMujocoWarnings().
class SimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    warnings_at_start_ = MujocoWarningCount();
  }
  void TearDown() override {
    if (!expect_warnings_) {
      EXPECT_EQ(MujocoWarningCount(), warnings_at_start_)
          << "unexpected MuJoCo warning: " << LastMujocoWarning();
    }
  }
  void ExpectMujocoWarnings() { expect_warnings_ = true; }

  // A composed scene, cached per arena (compiling takes ~20 ms).
  static std::shared_ptr<const Model> Scene(Arena arena = Arena::kTabletop,
                                            const std::vector<XmlFragment>& fragments = {}) {
    SceneXmlOptions o;
    o.arena = arena;
    return Model::FromXmlString(ComposeSceneXml(o, fragments), "test scene " + ArenaName(arena));
  }

 private:
  std::int64_t warnings_at_start_ = 0;
  bool expect_warnings_ = false;
};

}  // namespace foresight::sim::testing

#endif  // FORESIGHT_TESTS_SIM_SIM_TEST_UTIL_H_
