#include "sim/predicates/registry.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "sim/predicates/geometry.h"

namespace foresight::sim {

std::string AtomToString(const Atom& atom) {
  std::string s = "(" + atom.predicate;
  for (const auto& a : atom.args) s += " " + a;
  return s + ")";
}

namespace {

class OnObjectPredicate : public Predicate {
 public:
  OnObjectPredicate(int item, int support) : item_(item), support_(support) {}
  bool Holds(const mjModel* m, const mjData* d) const override {
    return OnObject(m, d, item_, support_);
  }

 private:
  int item_, support_;
};

class OnRegionPredicate : public Predicate {
 public:
  OnRegionPredicate(int item, RegionRef region) : item_(item), region_(std::move(region)) {}
  bool Holds(const mjModel* m, const mjData* d) const override {
    return OnRegion(m, d, item_, region_.site_id, region_.parent_body_id);
  }

 private:
  int item_;
  RegionRef region_;
};

class InRegionPredicate : public Predicate {
 public:
  InRegionPredicate(int item, int site) : item_(item), site_(site) {}
  bool Holds(const mjModel* m, const mjData* d) const override {
    return InRegion(m, d, item_, site_);
  }

 private:
  int item_, site_;
};

// Open/Close/TurnOn/TurnOff on the joints of an articulation. LIBERO: Open = any joint open,
// Close = all joints closed; our fixtures have one joint per atom, so the two readings agree.
class JointPredicate : public Predicate {
 public:
  enum class Test { kOpen, kClose, kOn, kOff };
  JointPredicate(ArticulationRef ref, Test test) : ref_(std::move(ref)), test_(test) {}
  bool Holds(const mjModel*, const mjData* d) const override {
    const ArticulationRule& r = *ref_.rule;
    bool any = false, all = true;
    for (int adr : ref_.qpos_adr) {
      const double q = d->qpos[adr];
      bool v = false;
      switch (test_) {
        case Test::kOpen:
          v = q < r.open_below;
          break;
        case Test::kClose:
          v = q > r.closed_above;
          break;
        case Test::kOn:
          v = q >= r.on_at_least;
          break;
        case Test::kOff:
          v = q < r.off_below;
          break;
      }
      any = any || v;
      all = all && v;
    }
    return test_ == Test::kOpen ? any : all;
  }

 private:
  ArticulationRef ref_;
  Test test_;
};

std::unique_ptr<Predicate> BindOn(const Atom& atom, const SceneIndex& index) {
  const EntityRef item = index.Entity(atom.args[0]);
  if (IsRegionName(atom.args[1])) {
    return std::make_unique<OnRegionPredicate>(item.body_id, index.Region(atom.args[1]));
  }
  return std::make_unique<OnObjectPredicate>(item.body_id, index.Entity(atom.args[1]).body_id);
}

std::unique_ptr<Predicate> BindIn(const Atom& atom, const SceneIndex& index) {
  const EntityRef item = index.Entity(atom.args[0]);
  return std::make_unique<InRegionPredicate>(item.body_id, index.Region(atom.args[1]).site_id);
}

ArticulationRef CheckedArticulation(const SceneIndex& index, const std::string& name,
                                    bool want_knob) {
  ArticulationRef ref = index.Articulation(name);
  FS_CHECK(ref.rule->is_knob == want_knob, "'", name, "' (", ref.rule->category, ") ",
           want_knob ? "has no knob: use Open/Close" : "is a knob: use TurnOn/TurnOff");
  return ref;
}

template <JointPredicate::Test kTest>
std::unique_ptr<Predicate> BindJoint(const Atom& atom, const SceneIndex& index) {
  const bool knob = kTest == JointPredicate::Test::kOn || kTest == JointPredicate::Test::kOff;
  return std::make_unique<JointPredicate>(CheckedArticulation(index, atom.args[0], knob), kTest);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const char* KindName(ArgKind k) {
  switch (k) {
    case ArgKind::kEntity:
      return "an object or fixture";
    case ArgKind::kRegion:
      return "a region '<instance>/<region>'";
    case ArgKind::kEntityOrRegion:
      return "an instance or a region";
  }
  return "?";
}

}  // namespace

const std::vector<PredicateInfo>& Predicates() {
  using K = ArgKind;
  using T = JointPredicate::Test;
  static const std::vector<PredicateInfo> table = {
      {"On",
       {K::kEntity, K::kEntityOrRegion},
       "a rests on object b (contact, z(b) <= z(a), xy < 3 cm) or in region b's slab",
       &BindOn},
      {"In", {K::kEntity, K::kRegion}, "a's origin inside region b's box", &BindIn},
      {"Open", {K::kEntityOrRegion}, "drawer region or microwave open", &BindJoint<T::kOpen>},
      {"Close", {K::kEntityOrRegion}, "drawer region or microwave closed", &BindJoint<T::kClose>},
      {"TurnOn", {K::kEntity}, "stove knob at >= 0.5 rad", &BindJoint<T::kOn>},
      {"TurnOff", {K::kEntity}, "stove knob below 0 rad", &BindJoint<T::kOff>},
  };
  return table;
}

const PredicateInfo* FindPredicate(const std::string& name) {
  const std::string key = Lower(name);
  for (const auto& p : Predicates()) {
    if (Lower(p.name) == key) return &p;
  }
  return nullptr;
}

void CheckAtomShape(const Atom& atom) {
  const PredicateInfo* info = FindPredicate(atom.predicate);
  if (info == nullptr) {
    std::string known;
    for (const auto& p : Predicates()) known += (known.empty() ? "" : ", ") + p.name;
    throw Error(StrCat("unknown predicate '", atom.predicate, "' in ", AtomToString(atom),
                       " (known: ", known, ")"));
  }
  FS_CHECK(atom.args.size() == info->args.size(), AtomToString(atom), ": ", info->name, " takes ",
           info->args.size(), " argument(s), got ", atom.args.size());
  for (size_t i = 0; i < atom.args.size(); ++i) {
    const std::string& a = atom.args[i];
    FS_CHECK(!a.empty() && a.front() != '/' && a.back() != '/', AtomToString(atom),
             ": malformed name '", a, "'");
    const bool region = IsRegionName(a);
    const ArgKind k = info->args[i];
    FS_CHECK(k == ArgKind::kEntityOrRegion || region == (k == ArgKind::kRegion), AtomToString(atom),
             ": argument ", i + 1, " '", a, "' must be ", KindName(k));
  }
}

std::unique_ptr<Predicate> BindAtom(const Atom& atom, const SceneIndex& index) {
  CheckAtomShape(atom);
  try {
    return FindPredicate(atom.predicate)->bind(atom, index);
  } catch (const Error& e) {
    throw Error(StrCat(AtomToString(atom), ": ", e.what()));
  }
}

Conjunction::Conjunction(const std::vector<Atom>& atoms, const SceneIndex& index) : atoms_(atoms) {
  for (const auto& a : atoms) bound_.push_back(BindAtom(a, index));
}

bool Conjunction::Holds(const mjModel* m, const mjData* d) const {
  for (const auto& p : bound_) {
    if (!p->Holds(m, d)) return false;
  }
  return true;
}

std::vector<bool> Conjunction::AtomValues(const mjModel* m, const mjData* d) const {
  std::vector<bool> out;
  for (const auto& p : bound_) out.push_back(p->Holds(m, d));
  return out;
}

}  // namespace foresight::sim
