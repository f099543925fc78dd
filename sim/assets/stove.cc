// flat_stove: a low cooktop slab with one burner and a lever knob. Local frame: the knob sits
// at the origin; the burner (cook_region) is 0.15 m along +x.
#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kVis = GeomRole::kVisual;
constexpr double kSlabTopZ = 0.022;
constexpr double kBurnerX = 0.15;
}  // namespace

void BuildFlatStove(AssetWriter& w) {
  w.Material("slab", {0.16, 0.16, 0.17, 1}, 0.6, 0.6, 0.05);
  w.Material("trim", {0.7, 0.7, 0.72, 1}, 0.8, 0.7);
  w.Material("burner", {0.05, 0.05, 0.05, 1}, 0.3, 0.3);
  w.Material("knob", {0.85, 0.85, 0.87, 1}, 0.7, 0.6);
  // Slab: 29.7 x 19.0 cm, from x -0.06 to +0.237.
  const double x0 = -0.06, x1 = 0.237, hy = 0.095;
  w.Box({0.5 * (x1 - x0), hy, 0.5 * kSlabTopZ}, {0.5 * (x0 + x1), 0, 0.5 * kSlabTopZ}, "slab");
  w.Box({0.5 * (x1 - x0) + 0.002, hy + 0.002, 0.003}, {0.5 * (x0 + x1), 0, 0.003}, "trim", kVis);
  // Burner: dark ring and the glow disk (alpha 0 until the task runtime turns it on).
  w.Cylinder(0.07, 0.0006, {kBurnerX, 0, kSlabTopZ + 0.0002}, "burner", kVis);
  GeomSpec glow;
  glow.type = "cylinder";
  glow.size = {0.0625, 0.0008};
  glow.pos = {kBurnerX, 0, kSlabTopZ + 0.0006};
  glow.name = "burner_glow";
  glow.role = kVis;
  glow.rgba = {1.0, 0.25, 0.05, 0.0};
  w.Geom(glow);
  // Spec: cook_region half-size (0.075, 0.075, 0.0025) centred on the burner; placed at the
  // cooking surface so a pot resting there has d_z ~ 0 in the On test.
  w.RegionSite("cook_region", {0.075, 0.075, 0.0025}, {kBurnerX, 0, kSlabTopZ});
  // Knob: a disk with a 6 cm lever fin that a gripper can pinch or push.
  w.OpenBody("knob_body", {0, 0, kSlabTopZ});
  w.Joint("knob", "hinge", {0, 0, 1}, -0.005, 2.1, 1.0, 0.0005);
  w.Inertial({0, 0, 0.02}, 0.05, {2e-5, 2e-5, 2e-5});
  w.Cylinder(0.022, 0.011, {0, 0, 0.011}, "knob", GeomRole::kSolid, kIdentityQuat, "knob_base");
  w.Box({0.03, 0.007, 0.012}, {0, 0, 0.034}, "knob", GeomRole::kSolid, kIdentityQuat, "knob_fin");
  w.Box({0.004, 0.0075, 0.0005}, {0.024, 0, 0.0462}, "burner", kVis);  // pointer mark
  w.CloseBody();
  w.Exclude("", "knob_body");
}

}  // namespace foresight::sim::assets
