#include "sim/predicates/articulation.h"

#include <vector>

namespace foresight::sim {
namespace {

const std::vector<ArticulationRule>& Rules() {
  static const std::vector<ArticulationRule> rules = {
      // 3-drawer cabinets: slide joints, range [-0.16, 0.01] m, negative = pulled out.
      {"wooden_cabinet", true, "", kDrawerOpenBelowM, kDrawerClosedAboveM, -0.16, -0.14, false, 0,
       0},
      {"white_cabinet", true, "", kDrawerOpenBelowM, kDrawerClosedAboveM, -0.16, -0.14, false, 0,
       0},
      // Microwave door hinge, range [-2.094, 0] rad, negative = open.
      {"microwave", false, "door", kMicrowaveOpenBelowRad, kMicrowaveClosedAboveRad, -2.094, -1.3,
       false, 0, 0},
      // Stove knob hinge, range [-0.005, 2.1] rad, positive = on.
      {"flat_stove", false, "knob", 0, 0, kKnobOnAtLeastRad, 2.1, true, kKnobOnAtLeastRad,
       kKnobOffBelowRad},
  };
  return rules;
}

}  // namespace

const ArticulationRule* FindArticulationRule(const std::string& category) {
  for (const auto& r : Rules()) {
    if (r.category == category) return &r;
  }
  return nullptr;
}

}  // namespace foresight::sim
