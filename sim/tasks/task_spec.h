// A task as data: the read-only description loaded from scenes/tasks/<suite>/<NN>_<name>.yaml.
//
// The file format mirrors LIBERO's BDDL (libero-spec.md sections 0-1): table regions with xy
// ranges (and yaw ranges for what is placed there), fixtures and objects with one placement
// each, initial articulation atoms ("drawer starts open"), and the goal as a conjunction of
// predicate atoms. See scenes/tasks/README.md for the schema. Nothing here touches MuJoCo:
// TaskScene (task_scene.h) turns a TaskSpec into a model.
#ifndef FORESIGHT_SIM_TASKS_TASK_SPEC_H_
#define FORESIGHT_SIM_TASKS_TASK_SPEC_H_

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/predicates/predicate.h"

namespace foresight::sim {

// A rectangle on the arena's support surface where things are placed, or a goal zone.
// Coordinates are in the table frame (the workspace offset of the arena is added at build time).
struct TableRegion {
  std::string name;                              // e.g. "plate_region"
  std::array<double, 2> x_m;                     // [min, max]
  std::array<double, 2> y_m;                     // [min, max]
  std::optional<std::array<double, 2>> yaw_rad;  // yaw range applied to what is placed here
};

// Where an instance starts.
struct Placement {
  enum class Kind {
    kOnTableRegion,  // on: <table>/<region>    uniform in a table region
    kOnInstance,     // on: <instance>          stacked on an object or fixture (LIBERO: On)
    kOnSite,         // on: <instance>/<region> on a fixture/object region site (cook_region)
    kInSite,         // in: <instance>/<region> inside a region site (drawer interior)
  };
  Kind kind = Kind::kOnTableRegion;
  std::string target;  // table region name, instance name, or "<instance>/<region>"
};

struct InstanceSpec {
  std::string name;      // unique instance name, e.g. "akita_black_bowl_1"
  std::string category;  // asset category, e.g. "akita_black_bowl"
  bool fixture = false;  // fixtures are static (or articulated) and not part of the free qpos
  Placement placement;
};

struct TaskSpec {
  std::string file;         // path it was loaded from
  std::string id;           // "<suite>/<file stem>", e.g. "libero_goal/07_turn_on_stove"
  std::string suite;        // "libero_spatial", "libero_object", "libero_goal", "libero_10"
  int index = 0;            // task id within the suite (LIBERO's task order)
  std::string libero_file;  // LIBERO's BDDL file stem the task reproduces
  std::string instruction;  // filename-derived language instruction given to policies
  std::string arena;        // "tabletop", "kitchen", "floor", "living_room", "study"
  std::string table;        // the arena's support name in region names, e.g. "main_table"
  int max_steps = 0;        // policy steps after the 10 settle steps (220/280/300/520)
  // LIBERO-Spatial/Object/Goal shrink each table region by the object's horizontal radius
  // (TableRegionSampler); LIBERO-10 samples the full region (Libero100TableRegionSampler).
  bool shrink_regions_by_radius = true;
  std::vector<TableRegion> regions;
  std::vector<InstanceSpec> fixtures;
  std::vector<InstanceSpec> objects;  // movable; their free joints follow this order in qpos
  std::vector<Atom> init;             // Open / TurnOn atoms sampled at init
  std::vector<Atom> goal;             // conjunction

  const InstanceSpec* FindInstance(const std::string& name) const;
  const TableRegion* FindRegion(const std::string& name) const;
  // Instance name -> category, for every fixture and object.
  std::map<std::string, std::string> Categories() const;
};

// What the loader asks about asset categories (normally the asset library, see
// task_registry.h); tests pass their own. Unset functions skip the corresponding check.
struct CategoryCatalog {
  std::function<bool(const std::string& category)> has_category;
  std::function<bool(const std::string& category)> is_fixture;
  std::function<bool(const std::string& category, const std::string& region)> has_region;
};

// The support name of an arena ("tabletop" -> "main_table"); throws Error for unknown arenas.
std::string TableNameForArena(const std::string& arena);

// LIBERO's grab_language_from_filename: underscores -> spaces, and a leading
// "<KITCHEN|LIVING_ROOM|STUDY>_SCENE<n>_" prefix is dropped.
std::string InstructionFromLiberoFile(const std::string& stem);

// Loads and validates one task file. Throws Error("<file>:<line>: field '<f>': ...") for
// missing or unknown fields, unknown categories / regions / predicates / instance names, and
// bad ranges (min > max).
TaskSpec LoadTaskFile(const std::string& path, const CategoryCatalog& catalog);

// Loads every task file under `dir` (recursively), validates each with `catalog`, and sorts
// them by (suite order, index). Throws Error on a bad file or a duplicate (suite, index).
std::vector<TaskSpec> LoadTaskDirectory(const std::string& dir, const CategoryCatalog& catalog);

// Position of a suite in the canonical order (unknown suites sort after the four).
int SuiteOrder(const std::string& suite);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_TASK_SPEC_H_
