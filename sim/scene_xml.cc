#include "sim/scene_xml.h"

#include <sstream>

#include "core/error.h"
#include "sim/robot_xml.h"

namespace foresight::sim {

Arena ParseArena(const std::string& name) {
  if (name == "tabletop") return Arena::kTabletop;
  if (name == "kitchen") return Arena::kKitchen;
  if (name == "floor") return Arena::kFloor;
  if (name == "living_room") return Arena::kLivingRoom;
  if (name == "study") return Arena::kStudy;
  throw Error(StrCat("unknown arena '", name,
                     "' (expected tabletop, kitchen, floor, living_room or study)"));
}

std::string ArenaName(Arena arena) {
  switch (arena) {
    case Arena::kTabletop:
      return "tabletop";
    case Arena::kKitchen:
      return "kitchen";
    case Arena::kFloor:
      return "floor";
    case Arena::kLivingRoom:
      return "living_room";
    case Arena::kStudy:
      return "study";
  }
  return "unknown";
}

ArenaInfo GetArenaInfo(Arena arena) {
  // Camera quats: tabletop/kitchen/study pitch 38.9 deg down, floor/living room 31.9 deg
  // (libero-spec.md section 4). Base heights: RethinkMount ~0.912 m (section 3.1).
  constexpr std::array<double, 4> kSteepCam = {0.6380, 0.3048, 0.3048, 0.6380};
  constexpr std::array<double, 4> kFlatCam = {0.6182, 0.3432, 0.3432, 0.6182};
  ArenaInfo info;
  switch (arena) {
    case Arena::kTabletop:
    case Arena::kKitchen:
      info.robot_base_pos = {-0.66, 0.0, 0.912};
      info.support_top_z = 0.90;
      info.workspace_offset = {0.0, 0.0};
      info.agentview_pos = {0.6586, 0.0, 1.6104};
      info.agentview_quat = kSteepCam;
      info.table_size = {1.0, 1.2, 0.05};
      break;
    case Arena::kStudy:
      info.robot_base_pos = {-0.75, 0.0, 0.912};
      info.support_top_z = 0.867;
      info.workspace_offset = {-0.2, 0.0};
      info.agentview_pos = {0.4586, 0.0, 1.6104};
      info.agentview_quat = kSteepCam;
      info.table_size = {1.0, 1.2, 0.05};
      break;
    case Arena::kFloor:
      info.robot_base_pos = {-0.6, 0.0, 0.0};
      info.support_top_z = 0.0;
      info.workspace_offset = {0.0, 0.0};
      info.agentview_pos = {0.8966, 0.0, 0.65};
      info.agentview_quat = kFlatCam;
      info.has_table = false;
      info.robot_on_mount = false;
      break;
    case Arena::kLivingRoom:
      info.robot_base_pos = {-0.51, 0.0, 0.42};
      info.support_top_z = 0.42;
      info.workspace_offset = {0.0, 0.0};
      info.agentview_pos = {0.6066, 0.0, 0.96};
      info.agentview_quat = kFlatCam;
      info.table_size = {0.70, 1.6, 0.05};
      break;
  }
  info.table_center_xy = {0.0, 0.0};
  return info;
}

namespace {

// Colours that make each arena recognisable in a 128 px image while costing nothing to render:
// one checker texture on the floor, flat colours elsewhere, no reflections, no shadows.
struct ArenaLook {
  const char* floor1;
  const char* floor2;
  int floor_repeat;
  const char* table;
  const char* legs;
  const char* wall;
};

ArenaLook LookOf(Arena arena) {
  switch (arena) {
    case Arena::kTabletop:
      return {"0.42 0.42 0.44", "0.36 0.36 0.38", 10,
              "0.66 0.58 0.47", "0.35 0.3 0.25",  "0.78 0.78 0.8"};
    case Arena::kKitchen:
      return {"0.8 0.8 0.78",  "0.45 0.52 0.6", 14,
              "0.82 0.82 0.8", "0.6 0.6 0.62",  "0.93 0.86 0.72"};
    case Arena::kLivingRoom:
      return {"0.56 0.33 0.28", "0.5 0.3 0.25",  20,
              "0.36 0.23 0.14", "0.25 0.16 0.1", "0.7 0.8 0.88"};
    case Arena::kStudy:
      return {"0.45 0.5 0.42",  "0.4 0.45 0.38", 16,
              "0.78 0.62 0.42", "0.45 0.33 0.2", "0.86 0.84 0.74"};
    case Arena::kFloor:
      return {"0.62 0.46 0.3", "0.55 0.4 0.26", 12, "0 0 0", "0 0 0", "0.8 0.8 0.78"};
  }
  return LookOf(Arena::kTabletop);
}

void AppendArenaAssets(Arena arena, std::ostringstream& os) {
  const ArenaLook look = LookOf(arena);
  os << "    <texture name=\"arena/floor_tex\" type=\"2d\" builtin=\"checker\" rgb1=\""
     << look.floor1 << "\" rgb2=\"" << look.floor2 << "\" width=\"64\" height=\"64\"/>\n"
     << "    <material name=\"arena/floor_mat\" texture=\"arena/floor_tex\" texrepeat=\""
     << look.floor_repeat << " " << look.floor_repeat << "\" reflectance=\"0\"/>\n"
     << "    <material name=\"arena/table_mat\" rgba=\"" << look.table << " 1\"/>\n"
     << "    <material name=\"arena/leg_mat\" rgba=\"" << look.legs << " 1\"/>\n"
     << "    <material name=\"arena/wall_mat\" rgba=\"" << look.wall << " 1\"/>\n";
}

void AppendArenaWorld(Arena arena, const ArenaInfo& info, std::ostringstream& os) {
  os << "    <light name=\"arena/sun\" directional=\"true\" castshadow=\"false\" pos=\"0.5 0 3\""
        " dir=\"-0.3 0 -1\" diffuse=\"0.45 0.45 0.45\" specular=\"0.1 0.1 0.1\"/>\n"
     << "    <geom name=\"" << kFloorGeom
     << "\" type=\"plane\" size=\"3 3 0.05\" material=\"arena/floor_mat\"/>\n";
  // Visual-only walls behind and beside the robot give the agentview a bounded background.
  os << "    <geom name=\"arena/wall_back\" type=\"box\" size=\"0.02 2.2 1.5\" pos=\"-1.6 0 1.5\""
        " material=\"arena/wall_mat\" contype=\"0\" conaffinity=\"0\"/>\n"
     << "    <geom name=\"arena/wall_left\" type=\"box\" size=\"2.2 0.02 1.5\" pos=\"0.6 2.2 1.5\""
        " material=\"arena/wall_mat\" contype=\"0\" conaffinity=\"0\"/>\n"
     << "    <geom name=\"arena/wall_right\" type=\"box\" size=\"2.2 0.02 1.5\""
        " pos=\"0.6 -2.2 1.5\" material=\"arena/wall_mat\" contype=\"0\" conaffinity=\"0\"/>\n";
  if (arena == Arena::kKitchen) {
    // A counter along the back wall marks the kitchen.
    os << "    <geom name=\"arena/counter\" type=\"box\" size=\"0.3 1.6 0.45\""
          " pos=\"-1.3 0 0.45\" rgba=\"0.55 0.42 0.3 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  if (info.has_table) {
    const double hx = info.table_size[0] / 2, hy = info.table_size[1] / 2;
    const double ht = info.table_size[2] / 2;
    const double zc = info.support_top_z - ht;
    os.precision(10);
    os << "    <body name=\"" << kTableBody << "\" pos=\"" << info.table_center_xy[0] << " "
       << info.table_center_xy[1] << " " << zc << "\">\n"
       << "      <geom name=\"" << kTableTopGeom << "\" type=\"box\" size=\"" << hx << " " << hy
       << " " << ht << "\" material=\"arena/table_mat\" friction=\"0.6 0.005 0.0001\"/>\n";
    const double leg_h = (zc - ht) / 2;  // from the floor to the underside of the top
    for (int sx = -1; sx <= 1; sx += 2) {
      for (int sy = -1; sy <= 1; sy += 2) {
        os << "      <geom type=\"box\" size=\"0.025 0.025 " << leg_h << "\" pos=\""
           << sx * (hx - 0.05) << " " << sy * (hy - 0.05) << " " << -ht - leg_h
           << "\" material=\"arena/leg_mat\" contype=\"0\" conaffinity=\"0\"/>\n";
      }
    }
    os << "    </body>\n";
  }
  os << "    <camera name=\"" << kAgentviewCamera << "\" mode=\"fixed\" fovy=\"45\" pos=\""
     << info.agentview_pos[0] << " " << info.agentview_pos[1] << " " << info.agentview_pos[2]
     << "\" quat=\"" << info.agentview_quat[0] << " " << info.agentview_quat[1] << " "
     << info.agentview_quat[2] << " " << info.agentview_quat[3] << "\"/>\n";
}

}  // namespace

std::string ComposeSceneXml(const SceneXmlOptions& options,
                            const std::vector<XmlFragment>& fragments) {
  FS_CHECK(options.offscreen_width > 0 && options.offscreen_height > 0,
           "ComposeSceneXml: offscreen size must be positive, got ", options.offscreen_width, "x",
           options.offscreen_height);
  FS_CHECK(options.integrator == "implicit" || options.integrator == "Euler",
           "ComposeSceneXml: integrator must be \"implicit\" or \"Euler\", got \"",
           options.integrator, "\"");
  const ArenaInfo info = GetArenaInfo(options.arena);
  const RobotXml robot = MakeRobotXml(info.robot_base_pos, info.robot_on_mount);
  std::ostringstream os;
  os << "<mujoco model=\"foresight_" << ArenaName(options.arena) << "\">\n"
     << "  <compiler autolimits=\"true\" angle=\"radian\"/>\n"
     << "  <option timestep=\"0.002\" integrator=\"" << options.integrator << "\"/>\n"
     // Stacked ring-of-boxes objects (bowl on ramekin, LIBERO-Spatial 5) produce > 500 contacts
     // at reset, so the buffers are generous. Cost: MuJoCo 2.2 allocates an njmax^2 buffer per
     // mjData (128 MB here) and compiles slower; lowering it needs coarser collision geometry.
     // TODO(foresight): fewer collision boxes per ring, then njmax 1000. #3
     << "  <size njmax=\"4000\" nconmax=\"1000\" nstack=\"1000000\"/>\n"
     << "  <visual>\n"
     << "    <global offwidth=\"" << options.offscreen_width << "\" offheight=\""
     << options.offscreen_height << "\"/>\n"
     << "    <quality shadowsize=\"0\" offsamples=\"0\" numslices=\"16\" numstacks=\"8\" "
        "numquads=\"1\"/>\n"
     << "    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.3 0.3 0.3\""
        " specular=\"0.05 0.05 0.05\"/>\n"
     << "    <map znear=\"0.005\" zfar=\"30\"/>\n"
     << "  </visual>\n";
  os << "  <asset>\n";
  AppendArenaAssets(options.arena, os);
  for (const auto& f : fragments) os << f.assets;
  os << "  </asset>\n";
  os << "  <default>\n" << robot.defaults;
  for (const auto& f : fragments) os << f.defaults;
  os << "  </default>\n";
  os << "  <worldbody>\n";
  AppendArenaWorld(options.arena, info, os);
  os << robot.worldbody;
  for (const auto& f : fragments) os << f.worldbody;
  os << "  </worldbody>\n";
  os << "  <contact>\n" << robot.contacts;
  for (const auto& f : fragments) os << f.contacts;
  os << "  </contact>\n";
  std::string equality, sensors;
  for (const auto& f : fragments) {
    equality += f.equality;
    sensors += f.sensors;
  }
  if (!equality.empty()) os << "  <equality>\n" << equality << "  </equality>\n";
  os << "  <actuator>\n" << robot.actuators << "  </actuator>\n";
  if (!sensors.empty()) os << "  <sensor>\n" << sensors << "  </sensor>\n";
  os << "</mujoco>\n";
  return os.str();
}

}  // namespace foresight::sim
