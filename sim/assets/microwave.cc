// microwave: box oven with a left-hinged door. Local frame: x across the front (34.5 cm), the
// door on the -y face, z up. Spec section 1.5: heating_region (0.12, 0.0835, 0.08) at
// (0, 0.01, 0.096), top_side (0.12, 0.0835, 0.005) at z 0.20, door hinge at
// (-0.1725, -0.088, 0.096).
#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kVis = GeomRole::kVisual;
constexpr GeomRole kSolid = GeomRole::kSolid;
}  // namespace

void BuildMicrowave(AssetWriter& w) {
  // Silver-grey shell and a charcoal door so it reads against white kitchen tables.
  w.Material("shell", {0.6, 0.61, 0.63, 1}, 0.6, 0.5);
  w.Material("door", {0.18, 0.18, 0.2, 1}, 0.5, 0.5);
  w.Material("cavity", {0.75, 0.75, 0.72, 1}, 0.2, 0.2);
  w.Material("panel", {0.15, 0.15, 0.16, 1}, 0.5, 0.5);
  w.Material("glass", {0.05, 0.06, 0.07, 1}, 0.9, 0.9, 0.2);
  w.Material("handle", {0.7, 0.7, 0.72, 1}, 0.8, 0.7);
  const double hx = 0.1725, y0 = -0.085, y1 = 0.115, top = 0.202;
  const double yc = 0.5 * (y0 + y1), hy = 0.5 * (y1 - y0);
  w.Box({hx, hy, 0.007}, {0, yc, 0.007}, "cavity");                           // floor, top 0.014
  w.Box({hx, hy, 0.008}, {0, yc, top - 0.008}, "shell");                      // roof
  w.Box({0.0075, hy, 0.086}, {-hx + 0.0075, yc, 0.1}, "shell");               // left wall
  w.Box({0.02375, hy, 0.086}, {0.14875, yc, 0.1}, "shell");                   // control block
  w.Box({0.14125, 0.0075, 0.086}, {-0.01625, y1 - 0.0075, 0.1}, "cavity");    // back wall
  w.Box({0.022, 0.0005, 0.07}, {0.14875, y0 - 0.0005, 0.11}, "panel", kVis);  // control face
  w.Cylinder(0.009, 0.002, {0.14875, y0 - 0.002, 0.06}, "handle", kVis, QuatX(M_PI / 2));
  w.RegionSite("heating_region", {0.12, 0.0835, 0.08}, {0, 0.01, 0.096});
  w.RegionSite("top_side", {0.12, 0.0835, 0.005}, {0, 0.01, 0.20});
  // Door: 34.5 cm panel spanning the whole front when closed; handle near the free end.
  w.OpenBody("door_body", {-hx, -0.088, 0.096});
  w.Joint("door", "hinge", {0, 0, 1}, -2.094, 0.0, 0.5, 0.002);
  w.Inertial({0.17, -0.01, 0}, 0.4, {0.0012, 0.0045, 0.004});
  w.Box({hx, 0.008, 0.094}, {hx, -0.008, 0}, "door");
  w.Box({0.13, 0.0005, 0.068}, {0.145, -0.0165, 0}, "glass", kVis);
  // Vertical bar with a 2.5 cm gap to the door for a gripper finger.
  w.Box({0.006, 0.006, 0.06}, {0.30, -0.047, 0}, "handle", kSolid, kIdentityQuat, "handle");
  for (double z : {-0.045, 0.045}) {
    w.Box({0.005, 0.0125, 0.005}, {0.30, -0.0285, z}, "handle");
  }
  w.CloseBody();
  w.Exclude("", "door_body");
}

}  // namespace foresight::sim::assets
