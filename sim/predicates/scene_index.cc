#include "sim/predicates/scene_index.h"

#include "core/error.h"

namespace foresight::sim {

bool IsRegionName(const std::string& name) { return name.find('/') != std::string::npos; }

std::string InstanceOf(const std::string& name) { return name.substr(0, name.find('/')); }

SceneIndex::SceneIndex(const mjModel* model, std::map<std::string, std::string> categories)
    : model_(model), categories_(std::move(categories)) {}

std::string SceneIndex::CategoryOf(const std::string& instance) const {
  auto it = categories_.find(instance);
  return it == categories_.end() ? std::string() : it->second;
}

EntityRef SceneIndex::Entity(const std::string& name) const {
  FS_CHECK(!IsRegionName(name), "'", name, "' is a region, expected an object or fixture");
  const int id = mj_name2id(model_, mjOBJ_BODY, name.c_str());
  FS_CHECK(id > 0, "scene has no body named '", name, "'");
  FS_CHECK(model_->body_rootid[id] == id, "body '", name,
           "' is not a top-level body (instances must be children of <worldbody>)");
  return {name, id};
}

RegionRef SceneIndex::Region(const std::string& name) const {
  FS_CHECK(IsRegionName(name), "'", name, "' is not a region name '<instance>/<region>'");
  const int id = mj_name2id(model_, mjOBJ_SITE, name.c_str());
  FS_CHECK(id >= 0, "scene has no site named '", name, "'");
  const int root = model_->body_rootid[model_->site_bodyid[id]];
  return {name, id, root > 0 ? root : -1};
}

ArticulationRef SceneIndex::Articulation(const std::string& name) const {
  const std::string instance = InstanceOf(name);
  const std::string category = CategoryOf(instance);
  const ArticulationRule* rule = FindArticulationRule(category);
  FS_CHECK(rule != nullptr, "'", instance, "' (category '", category,
           "') is not an articulated fixture");
  std::string joint;
  if (rule->per_region) {
    FS_CHECK(IsRegionName(name), "'", name, "': a ", category,
             " has one joint per region; name a region, e.g. '", instance, "/top_region'");
    joint = name + "/joint";
  } else {
    FS_CHECK(!IsRegionName(name), "'", name, "': name the ", category, " itself ('", instance,
             "')");
    joint = instance + "/" + rule->joint_suffix;
  }
  const int jid = mj_name2id(model_, mjOBJ_JOINT, joint.c_str());
  FS_CHECK(jid >= 0, "scene has no joint named '", joint, "' (needed by '", name, "')");
  const int type = model_->jnt_type[jid];
  FS_CHECK(type == mjJNT_SLIDE || type == mjJNT_HINGE, "joint '", joint,
           "' must be a slide or hinge joint");
  return {name, {model_->jnt_qposadr[jid]}, rule};
}

}  // namespace foresight::sim
