// Goal predicates: the interface every LIBERO-style predicate implements.
//
// A task file states its goal as atoms such as (On akita_black_bowl_1 plate_1). The registry
// (registry.h) binds each atom to a compiled model once, resolving names to body, site and
// joint ids, so evaluating a goal after every control step costs a few array reads.
#ifndef FORESIGHT_SIM_PREDICATES_PREDICATE_H_
#define FORESIGHT_SIM_PREDICATES_PREDICATE_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace foresight::sim {

// One predicate application as written in a task file.
//   predicate: registry name (case-insensitive, e.g. "On", "TurnOn").
//   args: instance names ("plate_1") or region names "<instance>/<region>"
//         ("wooden_cabinet_1/top_region", "main_table/stove_front_region").
struct Atom {
  std::string predicate;
  std::vector<std::string> args;
};

// "(On akita_black_bowl_1 plate_1)".
std::string AtomToString(const Atom& atom);

// A predicate bound to one compiled model. Holds() reads only the current mjData (positions,
// contacts, joint values), so it must be called after mj_forward / mj_step has updated them.
class Predicate {
 public:
  virtual ~Predicate() = default;
  virtual bool Holds(const mjModel* m, const mjData* d) const = 0;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_PREDICATES_PREDICATE_H_
