// Composing a complete MJCF scene from an arena variant, the robot and task contributions.
//
// The robot and arenas are owned by sim/; objects and fixtures (scenes issue) contribute XML
// fragments. Contract shared by sim/ and the task code:
//   * every fragment is plain MJCF text inserted verbatim into the named section;
//   * names are unique across fragments (callers prefix them with the object instance name,
//     e.g. "akita_black_bowl_1/...");
//   * an object's root body origin is its bottom centre, and movable objects carry one
//     <freejoint name="<instance>/joint"/>.
#ifndef FORESIGHT_SIM_SCENE_XML_H_
#define FORESIGHT_SIM_SCENE_XML_H_

#include <array>
#include <string>
#include <vector>

namespace foresight::sim {

// The five scene variants of libero-spec.md section 3.1.
enum class Arena { kTabletop, kKitchen, kFloor, kLivingRoom, kStudy };

// Parses "tabletop", "kitchen", "floor", "living_room", "study"; throws Error otherwise.
Arena ParseArena(const std::string& name);
std::string ArenaName(Arena arena);

// Fixed facts of an arena: where the robot stands, where the support surface is.
struct ArenaInfo {
  std::array<double, 3> robot_base_pos;    // world position of the arm's base, m
  double support_top_z;                    // table top (or floor) height, m
  std::array<double, 2> workspace_offset;  // xy added to table-frame region coordinates, m
  std::array<double, 3> agentview_pos;     // camera position, world, m
  std::array<double, 4> agentview_quat;    // camera orientation, wxyz
  // Extensions (sim helper): the support table, if any. The table is a static body named
  // kTableBody whose top surface is at support_top_z, centred at table_center_xy.
  bool has_table = true;
  std::array<double, 3> table_size{};       // full extents x, y, thickness, m
  std::array<double, 2> table_center_xy{};  // world xy of the table centre, m
  bool robot_on_mount = true;               // a pedestal is drawn under the base
};

// Names of arena elements other code may look up.
inline constexpr const char* kTableBody = "table";            // static body (absent on kFloor)
inline constexpr const char* kTableTopGeom = "table/top";     // the collision box of the top
inline constexpr const char* kFloorGeom = "floor";            // the ground plane (z = 0)
inline constexpr const char* kAgentviewCamera = "agentview";  // fixed camera, fovy 45
ArenaInfo GetArenaInfo(Arena arena);

// XML contributed by one object or fixture.
struct XmlFragment {
  std::string assets;     // children of <asset>
  std::string defaults;   // children of <default>
  std::string worldbody;  // children of <worldbody>
  std::string contacts;   // children of <contact>
  std::string equality;   // children of <equality>
  std::string sensors;    // children of <sensor>
};

// Options for the composed scene.
struct SceneXmlOptions {
  Arena arena = Arena::kTabletop;
  int offscreen_width = 224;   // <global offwidth>: must be >= every rendered image
  int offscreen_height = 224;  // <global offheight>
  // <option integrator>: "implicit" (default) or "Euler" (robosuite's MuJoCo default; MuJoCo
  // integrates joint damping implicitly in Euler too). Euler is ~1.8x cheaper per step at
  // nv ~45 (results/perf/sim.md). MuJoCo 2.2 has no "implicitfast".
  std::string integrator = "implicit";
};

// Returns the complete MJCF text: compiler/option settings, the arena, the robot with its
// cameras, and every fragment in order (fragments' worldbody after the robot's). Every name the
// arena and robot define starts with "arena/", "robot0/", "table", "floor" or "agentview".
// Mesh/texture files referenced by fragments must use absolute paths (e.g. RepoPath(...)).
std::string ComposeSceneXml(const SceneXmlOptions& options,
                            const std::vector<XmlFragment>& fragments);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_SCENE_XML_H_
