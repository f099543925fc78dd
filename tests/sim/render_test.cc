// Rendering: images are non-blank, upright and unmirrored, and show the robot where a pinhole
// projection of the camera says it should be.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "sim/renderer.h"
#include "sim/robot_xml.h"
#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::RenderSized;
using testing::SimTest;
using testing::Sized;

constexpr int kSize = 128;

class RenderTest : public SimTest {
 protected:
  static void SetUpTestSuite() { model_ = Scene(); }
  static std::shared_ptr<const Model> model_;
};
std::shared_ptr<const Model> RenderTest::model_;

// Pixel (column, row) of world point p in camera `cam` (MuJoCo camera looks along -z,
// image-up = +y), for a square image of `size` px.
std::array<double, 2> Project(const mjModel* m, const mjData* d, int cam, const mjtNum* p,
                              int size) {
  const mjtNum* c = d->cam_xpos + 3 * cam;
  const mjtNum* r = d->cam_xmat + 9 * cam;  // row-major, columns are camera axes
  double v[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = r[0 + i] * (p[0] - c[0]) + r[3 + i] * (p[1] - c[1]) + r[6 + i] * (p[2] - c[2]);
  }
  const double f = (size / 2.0) / std::tan(m->cam_fovy[cam] * M_PI / 360.0);
  return {size / 2.0 + f * v[0] / -v[2], size / 2.0 - f * v[1] / -v[2]};
}

double PatchDiff(const ImageU8& a, const ImageU8& b, std::array<double, 2> px, int half) {
  double sum = 0;
  int n = 0;
  for (int y = int(px[1]) - half; y <= int(px[1]) + half; ++y) {
    for (int x = int(px[0]) - half; x <= int(px[0]) + half; ++x) {
      if (x < 0 || y < 0 || x >= a.width || y >= a.height) continue;
      for (int ch = 0; ch < 3; ++ch) {
        sum += std::abs(int(a.Row(y)[3 * x + ch]) - int(b.Row(y)[3 * x + ch]));
        ++n;
      }
    }
  }
  return n ? sum / n : 0;
}

double StdDev(const ImageU8& im) {
  double s = 0, s2 = 0;
  for (auto v : im.pixels) {
    s += v;
    s2 += double(v) * v;
  }
  const double n = im.pixels.size();
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

TEST_F(RenderTest, ImagesHaveRequestedSizeAndAreNotBlank) {
  Env env(model_, Sized(kSize));
  const Observation obs = env.Observe(true);
  for (const ImageU8* im : {&obs.agentview, &obs.wrist}) {
    EXPECT_EQ(im->width, kSize);
    EXPECT_EQ(im->height, kSize);
    EXPECT_EQ(im->channels, 3);
    ASSERT_EQ(im->pixels.size(), size_t(kSize * kSize * 3));
    EXPECT_GT(StdDev(*im), 10.0);
  }
  const Observation no_images = env.Observe(false);
  EXPECT_TRUE(no_images.agentview.empty());
  EXPECT_TRUE(no_images.wrist.empty());
}

// The robot appears where the projection of its links falls, and nowhere else: compare with the
// same scene with the arm sunk below the floor.
TEST_F(RenderTest, ArmVisibleWhereAgentviewProjectionPutsIt) {
  SceneXmlOptions o;
  std::string xml = ComposeSceneXml(o, {});
  const std::string base = "pos=\"-0.66 0 0.912\">";
  ASSERT_NE(xml.find(base), std::string::npos);
  xml.replace(xml.find(base), base.size(), "pos=\"-0.66 0 -3\">");
  auto hidden = Model::FromXmlString(xml, "robot below the floor");

  for (double yaw : {0.0, 0.5, -0.5}) {  // joint1 swings the arm toward +y / -y
    SCOPED_TRACE(::testing::Message() << "joint1 " << yaw);
    Env with(model_, Sized(kSize)), without(hidden, Sized(kSize));
    SimState s = with.DefaultState();
    s.qpos[model_->robot().arm_qpos_adr[0]] = yaw;
    with.Reset(s);
    without.Reset(s);
    const ImageU8 a = with.Observe(true).agentview;
    const ImageU8 b = without.Observe(true).agentview;
    const mjModel* m = model_->raw();
    const int cam = model_->robot().agentview_camera;
    const auto hand_px =
        Project(m, with.data(), cam, with.data()->xpos + 3 * model_->robot().hand_body, kSize);
    EXPECT_GT(PatchDiff(a, b, hand_px, 2), 40.0)
        << "hand at px " << hand_px[0] << "," << hand_px[1];
    // Unmirrored: the arm swung toward +y (robot's left) appears right of centre.
    if (yaw > 0) {
      EXPECT_GT(hand_px[0], kSize / 2 + 5);
    }
    if (yaw < 0) {
      EXPECT_LT(hand_px[0], kSize / 2 - 5);
    }
    // Bottom corners show only the table: no difference there.
    EXPECT_LT(PatchDiff(a, b, {8, kSize - 8.0}, 4), 1.0);
    EXPECT_LT(PatchDiff(a, b, {kSize - 8.0, kSize - 8.0}, 4), 1.0);
    EXPECT_GT(MeanAbsDiff(a, b), 2.0);
  }
}

// Wrist camera: the open fingers appear where their pads project, near the bottom edge
// (image-up = hand +x = away from the robot); closing the gripper moves them.
TEST_F(RenderTest, WristCameraSeesFingersAtProjectedPixels) {
  Env env(model_, Sized(kSize));
  const ImageU8 open = env.Observe(true).wrist;
  SimState closed = env.DefaultState();
  closed.qpos[model_->robot().finger_qpos_adr[0]] = 0.0;
  closed.qpos[model_->robot().finger_qpos_adr[1]] = 0.0;
  Env env2(model_, Sized(kSize));
  env2.Reset(closed);
  const ImageU8 shut = env2.Observe(true).wrist;
  const int cam = model_->robot().eye_in_hand_camera;
  const int pad = model_->RequireId(mjOBJ_GEOM, "robot0/left_pad");
  const auto px = Project(model_->raw(), env.data(), cam, env.data()->geom_xpos + 3 * pad, kSize);
  EXPECT_GT(px[1], kSize * 0.6) << "fingers should be in the lower part of the wrist image";
  EXPECT_GT(PatchDiff(open, shut, px, 2), 30.0);
  EXPECT_LT(PatchDiff(open, shut, {kSize / 2.0, 10}, 4), 1.0);  // top centre: table only
}

TEST_F(RenderTest, RendererSizesAndRepeatability) {
  Env env(model_);
  Renderer r224(*model_, RenderSized(224));
  Renderer r128(*model_, RenderSized(128));
  const ImageU8 a = r224.Render(env.data(), "agentview");
  const ImageU8 b = r224.Render(env.data(), "agentview");
  EXPECT_EQ(a.width, 224);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(r128.Render(env.data(), "robot0/eye_in_hand").width, 128);
  EXPECT_THROW(r128.Render(env.data(), "no_such_camera"), Error);
}

}  // namespace
}  // namespace foresight::sim
