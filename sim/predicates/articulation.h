// Thresholds of the articulated fixtures' Open / Close / TurnOn / TurnOff tests and of the
// initial-state samples for "starts open" / "starts on" (libero-spec.md section 1.5, 2.4).
//
// Deliberate difference from LIBERO: LIBERO calls a drawer closed only if q > 0.0, so a drawer
// resting exactly at its closed position (q = 0, where every scene starts) is *not* closed and
// must be pushed into the 1 cm over-travel of its [-0.16, 0.01] m range. We use the same 5 mm
// tolerance LIBERO itself uses for the microwave door (q > -0.005): a flush drawer is closed.
// This changes the required push by at most 5 mm of the 160 mm travel. The stove's TurnOff
// keeps LIBERO's strict q < 0 (a fresh stove at q = 0 is neither on nor off); no task of the
// four suites tests TurnOff.
#ifndef FORESIGHT_SIM_PREDICATES_ARTICULATION_H_
#define FORESIGHT_SIM_PREDICATES_ARTICULATION_H_

#include <string>

namespace foresight::sim {

// How one kind of articulated fixture is read. Joint positions in m (slide) or rad (hinge).
struct ArticulationRule {
  std::string category;      // asset category, e.g. "wooden_cabinet"
  bool per_region;           // true: one joint per region ("<instance>/<region>/joint")
  std::string joint_suffix;  // per_region == false: joint "<instance>/<suffix>"
  double open_below;         // Open (or TurnOn, inverted: see below) threshold
  double closed_above;       // Close threshold
  double init_open_lo;       // initial "Open" / "TurnOn" samples are uniform in [lo, hi)
  double init_open_hi;
  // Knob-style rules (stove) read TurnOn as q >= on_at_least and TurnOff as q < off_below;
  // Open/Close do not apply to them.
  bool is_knob;
  double on_at_least;
  double off_below;
};

// The rule for a category, or nullptr if the category is not articulated.
const ArticulationRule* FindArticulationRule(const std::string& category);

// Constants, exposed for tests and for the init-state sampler.
inline constexpr double kDrawerOpenBelowM = -0.14;
inline constexpr double kDrawerClosedAboveM = -0.005;  // LIBERO: 0.0 (see file comment)
inline constexpr double kMicrowaveOpenBelowRad = -1.3;
inline constexpr double kMicrowaveClosedAboveRad = -0.005;
inline constexpr double kKnobOnAtLeastRad = 0.5;
inline constexpr double kKnobOffBelowRad = 0.0;

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_PREDICATES_ARTICULATION_H_
