// Registry of every object and fixture category the LIBERO-like tasks use, each generated as
// MJCF by our own code (primitives plus lathe-revolved visual meshes; no external mesh files).
//
// Naming contract (task predicates and the expert depend on it):
//   * BuildAsset(category, instance, pose) returns one XmlFragment whose worldbody holds a single
//     top-level body named `<instance>`, origin at the object's bottom centre, placed at
//     pose.pos with yaw pose.yaw_rad about world z. Every other name is `<instance>/<local>`.
//   * Movable objects (fixture == false) carry `<freejoint name="<instance>/joint"/>`; fixtures
//     are welded (no freejoint) and stay where the pose puts them.
//   * Every region is a box site `<instance>/<region>` whose size is the spec half-size
//     (libero-spec.md section 1.5), on the body it moves with (drawer regions on the drawer).
//     Sites are invisible (alpha 0, group 4).
//   * Articulations:
//       cabinets:  slide joints `<instance>/<region>/joint`, region in {top_region,
//                  middle_region, bottom_region}, axis cabinet-local +y, range [-0.16, 0.01] m,
//                  damping 50; negative q pulls the drawer out toward local -y (handle side).
//       microwave: hinge `<instance>/door` about local z, range [-2.094, 0] rad, damping 0.5;
//                  0 = closed, negative = open (door swings toward local -y).
//       flat_stove: hinge `<instance>/knob` about local z, range [-0.005, 2.1] rad, damping 1;
//                  the burner visual `<instance>/burner_glow` (contype/conaffinity 0) starts
//                  with rgba alpha 0: the task runtime sets alpha 1 while the stove is on.
//   * Named geoms for the expert: drawer handle bars `<instance>/<region>_handle` (9 x 1.2 x
//     1.2 cm, 2.5 cm gap to the drawer front, centre at cabinet-local y -0.111, z = region
//     centre z - 0.009), microwave door handle `<instance>/handle` (vertical 1.2 x 1.2 x 12 cm
//     bar, door-local x 0.30, 2.5 cm gap), stove knob `<instance>/knob_base` (disk r 2.2 cm)
//     and `<instance>/knob_fin` (6 x 1.4 x 2.4 cm lever, world z 0.044..0.068 above the stove
//     base). Drawer bodies are `<instance>/<region>_drawer`, the door `<instance>/door_body`,
//     the knob `<instance>/knob_body`. tests/assets/asset_grasp_test.cc shows strategies that
//     work with an 8 cm parallel gripper (e.g. close a drawer by pushing its handle bar: the
//     drawer fronts are flush, so a hand pushing a lower front would hit the one above).
//   * All collision geoms of an asset belong to bodies under its root body. Visual-only geoms
//     (group 1) never collide; hidden collision geoms of movable objects are in group 3.
//   * Joint ranges are written in radians / metres: the composed scene must use
//     `<compiler angle="radian">`. Joints carry limited="true", so autolimits does not matter.
//   * Names in fragments are unique per instance, so two instances of one category can coexist;
//     fragments use no default classes.
#ifndef FORESIGHT_SIM_ASSETS_ASSET_LIBRARY_H_
#define FORESIGHT_SIM_ASSETS_ASSET_LIBRARY_H_

#include <array>
#include <string>
#include <vector>

#include "sim/scene_xml.h"

namespace foresight::sim {

// Where an asset's root body goes: world position of its bottom centre (m) and yaw about
// world z (rad).
struct AssetPose {
  std::array<double, 3> pos{0, 0, 0};
  double yaw_rad = 0;
};

// Read-only facts about a category, for placement samplers and predicates.
struct AssetInfo {
  std::string category;
  bool fixture = false;              // fixtures are welded (no freejoint)
  double horizontal_radius_m;        // radius of a vertical cylinder about the origin enclosing it
  double height_m;                   // top of the object above its origin
  double bottom_offset_m;            // origin height above the object's lowest point (0: at bottom)
  std::vector<std::string> regions;  // site-backed regions, e.g. "top_region", "cook_region"
};

// True when `category` is a registered asset category.
bool HasCategory(const std::string& category);

// Facts about `category`; throws Error listing the known categories if it is unknown.
const AssetInfo& GetAssetInfo(const std::string& category);

// All registered categories, in registry order.
std::vector<std::string> AssetCategories();

// MJCF for one instance of `category` (see the naming contract above). Throws Error for an
// unknown category or an instance name that is empty or has characters MJCF names cannot hold.
XmlFragment BuildAsset(const std::string& category, const std::string& instance,
                       const AssetPose& pose);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_ASSETS_ASSET_LIBRARY_H_
