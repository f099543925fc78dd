// The one registry of goal predicates: name -> argument kinds -> factory.
//
//   On(a, b)      a on object/fixture b, or a on region b       (geometry.h OnObject/OnRegion)
//   In(a, r)      a's origin inside region r                    (geometry.h InRegion)
//   Open(x)       drawer region or microwave open               (articulation.h thresholds)
//   Close(x)      drawer region or microwave closed
//   TurnOn(x)     stove knob on
//   TurnOff(x)    stove knob off
// Names are matched case-insensitively (LIBERO's BDDL writes "Turnon"). Adding a predicate is
// one row in registry.cc plus its Predicate class.
#ifndef FORESIGHT_SIM_PREDICATES_REGISTRY_H_
#define FORESIGHT_SIM_PREDICATES_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "sim/predicates/predicate.h"
#include "sim/predicates/scene_index.h"

namespace foresight::sim {

// What an argument may name.
enum class ArgKind {
  kEntity,          // an object or fixture instance: "plate_1"
  kRegion,          // a region: "flat_stove_1/cook_region"
  kEntityOrRegion,  // either (the form picks the test)
};

struct PredicateInfo {
  std::string name;  // canonical spelling
  std::vector<ArgKind> args;
  std::string doc;
  std::unique_ptr<Predicate> (*bind)(const Atom& atom, const SceneIndex& index);
};

// Every registered predicate, in documentation order.
const std::vector<PredicateInfo>& Predicates();

// Case-insensitive lookup; nullptr if unknown.
const PredicateInfo* FindPredicate(const std::string& name);

// Checks an atom against the registry without a model: known predicate, arity, and the
// syntactic form of each argument (region names contain '/'). Throws Error with a message
// naming the atom; the caller prefixes the file and line.
void CheckAtomShape(const Atom& atom);

// Checks the shape, then resolves the atom's names in the model. Throws Error.
std::unique_ptr<Predicate> BindAtom(const Atom& atom, const SceneIndex& index);

// A conjunction of bound atoms (LIBERO's goal: every atom holds at the same instant).
class Conjunction {
 public:
  Conjunction() = default;
  Conjunction(const std::vector<Atom>& atoms, const SceneIndex& index);

  // True iff every atom holds (true for an empty conjunction).
  bool Holds(const mjModel* m, const mjData* d) const;
  // Per-atom truth values, in the task file's order (for logs and debugging).
  std::vector<bool> AtomValues(const mjModel* m, const mjData* d) const;
  const std::vector<Atom>& atoms() const { return atoms_; }

 private:
  std::vector<Atom> atoms_;
  std::vector<std::shared_ptr<const Predicate>> bound_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_PREDICATES_REGISTRY_H_
