// Three-drawer cabinets (wooden_cabinet, white_cabinet): identical kinematics, different paint.
// Cabinet-local frame: x across the front (25.5 cm), y depth with the drawer fronts and handles
// on the -y side, z up (top surface at 0.2205 m).
#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kSolid = GeomRole::kSolid;

struct CabinetPaint {
  Rgba carcass;
  Rgba front;
  Rgba handle;
};

// Carcass outline (m).
constexpr double kHalfWidth = 0.1275;
constexpr double kFrontY = -0.080;
constexpr double kBackY = 0.110;
constexpr double kTopZ = 0.2205;
constexpr double kWall = 0.005;  // half-thickness of carcass panels

struct DrawerSpec {
  const char* region;
  double region_z;  // region site centre, cabinet-local z (spec section 1.5)
};
constexpr DrawerSpec kDrawers[] = {
    {"top_region", 0.186}, {"middle_region", 0.117}, {"bottom_region", 0.047}};

void BuildDrawer(AssetWriter& w, const DrawerSpec& d) {
  // The drawer floor top sits at the region's bottom face; walls 4.8 cm high.
  const double floor_top = d.region_z - 0.030;
  const double wall_h = 0.048, t = 0.003;
  const double hx = 0.112, y0 = kFrontY + 0.012, y1 = 0.094;
  const std::string body = std::string(d.region) + "_drawer";
  w.OpenBody(body, {0, 0, 0});
  w.Joint(std::string(d.region) + "/joint", "slide", {0, 1, 0}, -0.16, 0.01, 50.0, 0.0,
          {0, 0, floor_top});
  w.BoxInertial({0, 0.01, floor_top + 0.02}, 0.5, {2 * hx, y1 - kFrontY, wall_h});
  const double yc = 0.5 * (y0 + y1), hy = 0.5 * (y1 - y0);
  w.Box({hx, hy, t}, {0, yc, floor_top - t}, "front");  // floor
  w.Box({t, hy, 0.5 * wall_h}, {hx - t, yc, floor_top + 0.5 * wall_h}, "front");
  w.Box({t, hy, 0.5 * wall_h}, {-hx + t, yc, floor_top + 0.5 * wall_h}, "front");
  w.Box({hx, t, 0.5 * wall_h}, {0, y1 - t, floor_top + 0.5 * wall_h}, "front");  // back
  // Front panel covering the slot, and the handle bar with a 2.5 cm gap behind it, so a
  // gripper finger (1 cm thick) fits between bar and panel.
  const double fz0 = floor_top - 0.006, fz1 = floor_top + wall_h;
  const double fzc = 0.5 * (fz0 + fz1);
  w.Box({kHalfWidth - 0.011, 0.006, 0.5 * (fz1 - fz0)}, {0, kFrontY + 0.006, fzc}, "front");
  w.Box({0.045, 0.006, 0.006}, {0, kFrontY - 0.031, fzc}, "handle", kSolid, kIdentityQuat,
        std::string(d.region) + "_handle");
  for (double x : {-0.035, 0.035}) {
    w.Box({0.005, 0.0125, 0.005}, {x, kFrontY - 0.0125, fzc}, "handle");
  }
  // Region site (spec: half-size (0.030, 0.076, 0.102) rotated 90 deg about y).
  w.RegionSite(d.region, {0.030, 0.076, 0.102}, {0.003, 0.011, d.region_z}, QuatY(M_PI / 2));
  w.CloseBody();
  // The carcass is welded to the world, so MuJoCo's parent filter does not apply: exclude
  // drawer-carcass contacts explicitly; the joint limits keep the drawer in its slot.
  w.Exclude("", body);
}

void BuildCabinet(AssetWriter& w, const CabinetPaint& paint) {
  w.Material("carcass", paint.carcass, 0.2, 0.2);
  w.Material("front", paint.front, 0.2, 0.2);
  w.Material("handle", paint.handle, 0.8, 0.7, 0.1);
  const double yc = 0.5 * (kFrontY + kBackY), hy = 0.5 * (kBackY - kFrontY);
  // Thin top and shelves leave >= 5.4 cm above each drawer floor: a bowl (5.1 cm) rides in any
  // drawer while it closes.
  w.Box({kHalfWidth, hy, 0.00425}, {0, yc, kTopZ - 0.00425}, "carcass");  // top
  w.Box({kHalfWidth, hy, kWall}, {0, yc, kWall}, "carcass");              // bottom
  for (double x : {kHalfWidth - kWall, -kHalfWidth + kWall}) {            // sides
    w.Box({kWall, hy, 0.5 * kTopZ}, {x, yc, 0.5 * kTopZ}, "carcass");
  }
  w.Box({kHalfWidth, kWall, 0.5 * kTopZ}, {0, kBackY - kWall, 0.5 * kTopZ}, "carcass");  // back
  // Shelves between the drawer slots.
  for (double z : {0.1445, 0.0755}) {
    w.Box({kHalfWidth - 2 * kWall, hy - kWall, 0.002}, {0, yc - kWall, z}, "carcass");
  }
  // Spec: top_side half-size (0.125, 0.094, 0.0015) at (0.004, 0.016, 0.222).
  w.RegionSite("top_side", {0.125, 0.094, 0.0015}, {0.004, 0.016, 0.222});
  for (const DrawerSpec& d : kDrawers) BuildDrawer(w, d);
  // Drawers never touch each other (3 mm+ gaps); excluding the pairs saves MuJoCo ~190 box-box
  // narrow-phase tests per step, since their bounding spheres overlap.
  w.Exclude("top_region_drawer", "middle_region_drawer");
  w.Exclude("middle_region_drawer", "bottom_region_drawer");
  w.Exclude("top_region_drawer", "bottom_region_drawer");
}
}  // namespace

void BuildWoodenCabinet(AssetWriter& w) {
  BuildCabinet(w, {{0.55, 0.36, 0.2, 1}, {0.46, 0.29, 0.15, 1}, {0.75, 0.75, 0.78, 1}});
}

void BuildWhiteCabinet(AssetWriter& w) {
  // Off-white carcass with light-grey fronts and dark handles (reads on white tables).
  BuildCabinet(w, {{0.9, 0.89, 0.86, 1}, {0.78, 0.79, 0.8, 1}, {0.15, 0.15, 0.17, 1}});
}

}  // namespace foresight::sim::assets
