// Bowls, plates, ramekin, mugs, basket, frying pan and moka pot: lathe-revolved visual meshes
// with compound collision geoms (base disk + ring of boxes), because MuJoCo collides meshes as
// convex hulls and these objects are concave.
#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kCol = GeomRole::kCollision;
constexpr GeomRole kVis = GeomRole::kVisual;
constexpr GeomRole kSolid = GeomRole::kSolid;

// Cylinder inertia (solid), kg m^2.
void CylinderInertial(AssetWriter& w, double mass_kg, double radius, double height, double com_z) {
  const double ixx = mass_kg * (3 * radius * radius + height * height) / 12.0;
  w.Inertial({0, 0, com_z}, mass_kg, {ixx, ixx, 0.5 * mass_kg * radius * radius});
}

struct MugStyle {
  double radius_m;
  double height_m;
  Rgba body;
  Rgba band;  // upper outer band (alpha 0: none)
  Rgba handle;
  double mass_kg;
};

void BuildMug(AssetWriter& w, const MugStyle& s) {
  const double r = s.radius_m, h = s.height_m;
  w.Material("body", s.body, 0.5, 0.6);
  w.Material("handle", s.handle, 0.5, 0.6);
  CylinderInertial(w, s.mass_kg, r, h, 0.4 * h);
  w.LatheVisual("body_mesh",
                {{0, 0},
                 {r - 0.005, 0},
                 {r - 0.001, 0.003},
                 {r, 0.008},
                 {r, h - 0.002},
                 {r - 0.002, h},
                 {r - 0.0045, h},
                 {r - 0.0055, h - 0.003},
                 {r - 0.0055, 0.012},
                 {r - 0.01, 0.009},
                 {0, 0.009}},
                "body", 40);
  if (s.band[3] > 0) {
    w.Material("band", s.band, 0.5, 0.6);
    w.LatheVisual("band_mesh",
                  {{r + 0.0004, 0.55 * h},
                   {r + 0.0004, h - 0.003},
                   {r - 0.001, h - 0.003},
                   {r - 0.001, 0.55 * h}},
                  "band", 40);
  }
  // Collision: base disk, wall ring, handle (kept solid so it shows and can be grasped).
  w.Cylinder(r - 0.002, 0.0045, {0, 0, 0.0045}, "", kCol);
  w.CollisionRing(12, {r - 0.0025, 0.009}, {r - 0.0025, h}, 0.0025);
  const double reach = 0.032;  // handle outer face beyond the body
  const double hz0 = 0.25 * h, hz1 = 0.8 * h;
  w.Box({0.5 * reach, 0.006, 0.005}, {r + 0.5 * reach - 0.002, 0, hz1}, "handle", kSolid);
  w.Box({0.5 * reach, 0.006, 0.005}, {r + 0.5 * reach - 0.002, 0, hz0}, "handle", kSolid);
  w.Box({0.005, 0.006, 0.5 * (hz1 - hz0) + 0.005}, {r + reach - 0.005, 0, 0.5 * (hz0 + hz1)},
        "handle", kSolid);
}
}  // namespace

void BuildAkitaBlackBowl(AssetWriter& w) {
  // Diameter 10.7 cm, height 5.1 cm, glossy black.
  w.Material("glaze", {0.05, 0.05, 0.055, 1}, 0.8, 0.8, 0.05);
  CylinderInertial(w, 0.15, 0.05, 0.05, 0.02);
  w.LatheVisual("mesh",
                {{0, 0},
                 {0.026, 0},
                 {0.030, 0.004},
                 {0.036, 0.008},
                 {0.044, 0.018},
                 {0.050, 0.032},
                 {0.053, 0.046},
                 {0.0535, 0.051},
                 {0.0495, 0.051},
                 {0.049, 0.046},
                 {0.0462, 0.033},
                 {0.0405, 0.020},
                 {0.032, 0.0105},
                 {0.020, 0.0075},
                 {0, 0.007}},
                "glaze", 40);
  w.Cylinder(0.030, 0.0035, {0, 0, 0.0035}, "", kCol);
  w.CollisionRing(12, {0.031, 0.006}, {0.0445, 0.024}, 0.0025);
  w.CollisionRing(12, {0.0445, 0.024}, {0.0515, 0.051}, 0.0025);
}

void BuildPlate(AssetWriter& w) {
  // Diameter 13.8 cm, height 1.9 cm, white porcelain.
  w.Material("porcelain", {0.95, 0.95, 0.93, 1}, 0.6, 0.7);
  CylinderInertial(w, 0.2, 0.065, 0.015, 0.006);
  w.LatheVisual("mesh",
                {{0, 0},
                 {0.045, 0},
                 {0.048, 0.003},
                 {0.052, 0.005},
                 {0.060, 0.009},
                 {0.069, 0.017},
                 {0.069, 0.019},
                 {0.066, 0.019},
                 {0.058, 0.0115},
                 {0.050, 0.0085},
                 {0, 0.0075}},
                "porcelain", 48);
  w.Cylinder(0.050, 0.00375, {0, 0, 0.00375}, "", kCol);
  w.CollisionRing(14, {0.050, 0.0065}, {0.0675, 0.0175}, 0.0018);
  // The rim's vertical outer lip (r 6.9 cm, 1.55 to 1.9 cm): without it a pusher meets the
  // sloped end of the rim boxes, which presses the plate into the table (friction 1) instead
  // of sliding it.
  w.CollisionRing(14, {0.068, 0.0155}, {0.068, 0.019}, 0.001);
}

void BuildRamekin(AssetWriter& w) {
  // Diameter 8.9 cm, height 4.2 cm, ivory with a brown glazed rim.
  w.Material("porcelain", {0.93, 0.9, 0.82, 1}, 0.6, 0.7);
  w.Material("rim", {0.45, 0.25, 0.12, 1}, 0.7, 0.8);
  CylinderInertial(w, 0.15, 0.044, 0.042, 0.015);
  w.LatheVisual("mesh",
                {{0, 0},
                 {0.040, 0},
                 {0.0425, 0.003},
                 {0.0445, 0.036},
                 {0.0445, 0.042},
                 {0.0405, 0.042},
                 {0.0395, 0.008},
                 {0, 0.008}},
                "porcelain", 40);
  w.LatheVisual("rim_mesh", {{0.0449, 0.034}, {0.0449, 0.0424}, {0.0401, 0.0424}, {0.0401, 0.034}},
                "rim", 40);
  w.Cylinder(0.0425, 0.004, {0, 0, 0.004}, "", kCol);
  w.CollisionRing(12, {0.0425, 0.008}, {0.0425, 0.042}, 0.002);
}

void BuildPorcelainMug(AssetWriter& w) {
  BuildMug(w, {0.047, 0.106, {0.96, 0.96, 0.95, 1}, {0, 0, 0, 0}, {0.96, 0.96, 0.95, 1}, 0.25});
}

void BuildRedCoffeeMug(AssetWriter& w) {
  BuildMug(w, {0.046, 0.125, {0.75, 0.06, 0.06, 1}, {0, 0, 0, 0}, {0.75, 0.06, 0.06, 1}, 0.28});
}

void BuildWhiteYellowMug(AssetWriter& w) {
  BuildMug(w,
           {0.053, 0.103, {0.97, 0.97, 0.96, 1}, {0.98, 0.8, 0.1, 1}, {0.98, 0.8, 0.1, 1}, 0.28});
}

void BuildBasket(AssetWriter& w) {
  // 17.0 x 15.7 cm, 14.1 cm tall woven basket; walls are solid boxes (visible and colliding).
  const double hx = 0.085, hy = 0.0785, h = 0.141, t = 0.004;
  w.Material("wicker", {0.72, 0.55, 0.32, 1}, 0.1, 0.1);
  w.Material("weave", {0.55, 0.38, 0.2, 1}, 0.1, 0.1);
  w.BoxInertial({0, 0, 0.05}, 0.35, {2 * hx, 2 * hy, h});
  w.Box({hx, hy, t}, {0, 0, t}, "wicker");
  w.Box({t, hy, 0.5 * h}, {hx - t, 0, 0.5 * h}, "wicker");
  w.Box({t, hy, 0.5 * h}, {-hx + t, 0, 0.5 * h}, "wicker");
  w.Box({hx - 2 * t, t, 0.5 * h}, {0, hy - t, 0.5 * h}, "wicker");
  w.Box({hx - 2 * t, t, 0.5 * h}, {0, -hy + t, 0.5 * h}, "wicker");
  // Woven look: darker horizontal bands just outside the walls, and a rim.
  for (double z : {0.03, 0.065, 0.1}) {
    w.Box({hx + 0.0008, hy + 0.0008, 0.007}, {0, 0, z}, "weave", kVis);
  }
  w.Box({hx + 0.002, hy + 0.002, 0.005}, {0, 0, h - 0.005}, "weave", kVis);
  // Spec: half-size (0.061, 0.061, 0.069) at local z 0.072, rotated 180 deg about z.
  w.RegionSite("contain_region", {0.061, 0.061, 0.069}, {0, 0, 0.072}, {0, 0, 0, 1});
}

void BuildFrypan(AssetWriter& w) {
  // Pan diameter 20.4 cm, 35.6 cm long with the handle along local -x, 5.8 cm tall.
  w.Material("iron", {0.12, 0.12, 0.13, 1}, 0.6, 0.5);
  w.Material("handle", {0.05, 0.05, 0.05, 1}, 0.2, 0.2);
  w.Inertial({-0.03, 0, 0.02}, 0.4, {0.002, 0.004, 0.005});
  w.LatheVisual("mesh",
                {{0, 0},
                 {0.085, 0},
                 {0.09, 0.004},
                 {0.102, 0.045},
                 {0.099, 0.045},
                 {0.087, 0.007},
                 {0, 0.006}},
                "iron", 48);
  w.Cylinder(0.088, 0.003, {0, 0, 0.003}, "", kCol);
  w.CollisionRing(16, {0.0885, 0.006}, {0.1, 0.045}, 0.002);
  const double pitch = 0.17;  // handle rises away from the pan
  w.Box({0.077, 0.012, 0.006}, {-0.176, 0, 0.043}, "handle", kSolid, QuatY(pitch));
}

void BuildMokaPot(AssetWriter& w) {
  // Octagonal aluminium moka pot, 15.2 cm tall, body 8.1 cm across, black handle along -x.
  w.Material("alu", {0.72, 0.72, 0.75, 1}, 0.8, 0.7, 0.1);
  w.Material("handle", {0.06, 0.06, 0.06, 1}, 0.2, 0.2);
  w.Inertial({-0.004, 0, 0.06}, 0.3, {0.0006, 0.0006, 0.0003});
  w.LatheVisual("mesh",
                {{0, 0},
                 {0.0405, 0},
                 {0.0405, 0.064},
                 {0.029, 0.076},
                 {0.029, 0.082},
                 {0.034, 0.088},
                 {0.037, 0.136},
                 {0.025, 0.145},
                 {0.008, 0.147},
                 {0.008, 0.152},
                 {0, 0.152}},
                "alu", 8);
  w.Cylinder(0.0385, 0.034, {0, 0, 0.034}, "", kCol);
  w.Cylinder(0.029, 0.008, {0, 0, 0.074}, "", kCol);
  w.Cylinder(0.034, 0.027, {0, 0, 0.112}, "", kCol);
  // Spout toward +x (visual), handle toward -x.
  w.Box({0.012, 0.006, 0.01}, {0.038, 0, 0.13}, "alu", kVis, QuatY(-0.5));
  w.Box({0.022, 0.008, 0.005}, {-0.056, 0, 0.133}, "handle", kSolid);
  w.Box({0.022, 0.008, 0.005}, {-0.052, 0, 0.092}, "handle", kSolid);
  w.Box({0.006, 0.008, 0.026}, {-0.075, 0, 0.112}, "handle", kSolid);
}

}  // namespace foresight::sim::assets
