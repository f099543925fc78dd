// Resolves the names used in goal atoms to ids of a compiled MuJoCo model.
//
// Naming contract (shared with the asset library, sim/assets/):
//   * an object or fixture instance is a top-level body named "<instance>" whose origin is the
//     object's bottom centre; every geom below it belongs to the instance (m->body_rootid);
//   * a region is a site "<instance>/<region>" on the body it moves with; table zones are
//     sites "<table>/<region>" (e.g. "main_table/stove_front_region") on the world body;
//   * a drawer's joint is "<instance>/<region>/joint"; single-joint fixtures name it
//     "<instance>/<suffix>" (microwave "door", stove "knob", see articulation.h).
#ifndef FORESIGHT_SIM_PREDICATES_SCENE_INDEX_H_
#define FORESIGHT_SIM_PREDICATES_SCENE_INDEX_H_

#include <mujoco/mujoco.h>

#include <map>
#include <string>
#include <vector>

#include "sim/predicates/articulation.h"

namespace foresight::sim {

// An instance: its top-level body.
struct EntityRef {
  std::string name;
  int body_id = -1;
};

// A region site and, if the site belongs to an object or fixture, that instance's body
// (region On then also requires contact with it, as in LIBERO).
struct RegionRef {
  std::string name;
  int site_id = -1;
  int parent_body_id = -1;  // -1: the site is on the world body (table zone)
};

// The joints an Open/Close/TurnOn/TurnOff atom reads, with the rule that interprets them.
struct ArticulationRef {
  std::string name;
  std::vector<int> qpos_adr;  // one entry per joint
  const ArticulationRule* rule = nullptr;
};

// True for "<instance>/<region>" names.
bool IsRegionName(const std::string& name);
// "<instance>" part of a region or instance name.
std::string InstanceOf(const std::string& name);

class SceneIndex {
 public:
  // `categories` maps every instance of the scene to its asset category; it decides which
  // articulation rule applies. The model must outlive the index.
  SceneIndex(const mjModel* model, std::map<std::string, std::string> categories);

  // Each throws foresight::Error naming the missing body / site / joint.
  EntityRef Entity(const std::string& name) const;
  RegionRef Region(const std::string& name) const;
  ArticulationRef Articulation(const std::string& name) const;

  // The category of an instance ("" if unknown).
  std::string CategoryOf(const std::string& instance) const;
  const mjModel* model() const { return model_; }

 private:
  const mjModel* model_;
  std::map<std::string, std::string> categories_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_PREDICATES_SCENE_INDEX_H_
