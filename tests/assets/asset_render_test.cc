// Renders every category (and the articulated fixtures in their "open"/"on" states) offscreen
// with OSMesa into one contact sheet, so a person can look at the assets; asserts each tile
// shows the object. The sheet goes to $FORESIGHT_ASSET_SHEET or <tmp>/asset_sheet.png.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>

#include "core/image_io.h"
#include "sim/assets/asset_library.h"
#include "tests/assets/test_scene.h"

namespace foresight::sim {
namespace {

constexpr int kTile = 224;

struct Shot {
  std::string category;
  std::string label;
  std::function<void(const mjModel*, mjData*)> pose;  // articulation state, or null
};

void SetJoint(const mjModel* m, mjData* d, const std::string& name, double q) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  ASSERT_GE(j, 0) << name;
  d->qpos[m->jnt_qposadr[j]] = q;
}

class OffscreenGl {
 public:
  OffscreenGl() : buf_(kTile * kTile * 4) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ok_ = ctx_ && OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, kTile, kTile);
  }
  ~OffscreenGl() {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  bool ok() const { return ok_; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buf_;
  bool ok_ = false;
};

ImageU8 Render(const Shot& shot, double* foreground_fraction) {
  const AssetInfo& info = GetAssetInfo(shot.category);
  XmlFragment f = BuildAsset(shot.category, "a", {{0, 0, 0}, 0});
  std::string xml = testing::MinimalSceneXml({f});
  // Offscreen buffer at tile size; a lighter ground so dark objects stand out.
  xml.replace(xml.find("<option"), 0,
              "<visual><global offwidth=\"224\" offheight=\"224\"/>"
              "<quality shadowsize=\"2048\"/></visual>\n");
  xml.replace(xml.find("friction=\"0.6"), 0, "rgba=\"0.62 0.6 0.55 1\" ");
  std::string error;
  testing::ModelPtr m = testing::CompileXml(xml, &error);
  EXPECT_TRUE(m) << error;
  ImageU8 img;
  img.width = img.height = kTile;
  img.pixels.assign(kTile * kTile * 3, 0);
  if (!m) return img;
  mjData* d = mj_makeData(m.get());
  if (shot.pose) shot.pose(m.get(), d);
  mj_forward(m.get(), d);
  const int glow = mj_name2id(m.get(), mjOBJ_GEOM, "a/burner_glow");
  if (glow >= 0 && shot.label.find("on") != std::string::npos) m->geom_rgba[4 * glow + 3] = 1;

  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjv_defaultScene(&scn);
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjr_defaultContext(&con);
  mjv_makeScene(m.get(), &scn, 2000);
  mjr_makeContext(m.get(), &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  EXPECT_GE(con.offWidth, kTile);
  cam.type = mjCAMERA_FREE;
  const double size = std::max(info.height_m, info.horizontal_radius_m * 1.6);
  cam.lookat[0] = 0;
  cam.lookat[1] = 0;
  cam.lookat[2] = 0.45 * info.height_m;
  cam.distance = 2.6 * size + 0.05;
  cam.azimuth = 60;  // camera on the -y (front) side, a little toward -x
  cam.elevation = -28;
  mjrRect vp{0, 0, kTile, kTile};
  mjv_updateScene(m.get(), d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  mjr_render(vp, &scn, &con);
  std::vector<unsigned char> rgb(kTile * kTile * 3);
  mjr_readPixels(rgb.data(), nullptr, vp, &con);
  for (int y = 0; y < kTile; ++y) {  // bottom-to-top -> top-first
    std::copy(rgb.begin() + (kTile - 1 - y) * kTile * 3, rgb.begin() + (kTile - y) * kTile * 3,
              img.Row(y));
  }
  // Foreground: pixels far from the ground colour in the central region.
  int fg = 0, total = 0;
  const unsigned char* corner = img.Row(2) + 6;
  for (int y = kTile / 4; y < 3 * kTile / 4; ++y) {
    for (int x = kTile / 4; x < 3 * kTile / 4; ++x) {
      const unsigned char* p = img.Row(y) + 3 * x;
      const int diff =
          std::abs(p[0] - corner[0]) + std::abs(p[1] - corner[1]) + std::abs(p[2] - corner[2]);
      fg += diff > 60;
      ++total;
    }
  }
  *foreground_fraction = static_cast<double>(fg) / total;
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  mj_deleteData(d);
  return img;
}

TEST(AssetRender, ContactSheetShowsEveryAsset) {
  OffscreenGl gl;
  ASSERT_TRUE(gl.ok());
  std::vector<Shot> shots;
  for (const std::string& c : AssetCategories()) shots.push_back({c, c, nullptr});
  shots.push_back({"wooden_cabinet", "cabinet top drawer open", [](const mjModel* m, mjData* d) {
                     SetJoint(m, d, "a/top_region/joint", -0.15);
                   }});
  shots.push_back({"microwave", "microwave door open",
                   [](const mjModel* m, mjData* d) { SetJoint(m, d, "a/door", -1.7); }});
  shots.push_back({"flat_stove", "stove on",
                   [](const mjModel* m, mjData* d) { SetJoint(m, d, "a/knob", 1.2); }});
  const int cols = 8;
  const int rows = (static_cast<int>(shots.size()) + cols - 1) / cols;
  ImageU8 sheet;
  sheet.width = cols * kTile;
  sheet.height = rows * kTile;
  sheet.pixels.assign(static_cast<size_t>(sheet.width) * sheet.height * 3, 255);
  for (size_t i = 0; i < shots.size(); ++i) {
    double fg = 0;
    const ImageU8 tile = Render(shots[i], &fg);
    EXPECT_GT(fg, 0.05) << shots[i].label << " barely visible";
    const int ox = static_cast<int>(i % cols) * kTile, oy = static_cast<int>(i / cols) * kTile;
    for (int y = 0; y < kTile; ++y) {
      std::copy(tile.Row(y), tile.Row(y) + kTile * 3, sheet.Row(oy + y) + 3 * ox);
    }
  }
  const char* env = std::getenv("FORESIGHT_ASSET_SHEET");
  const std::string path = env ? env : ::testing::TempDir() + "asset_sheet.png";
  WritePng(path, sheet);
  std::printf("contact sheet: %s\n", path.c_str());
}

}  // namespace
}  // namespace foresight::sim
