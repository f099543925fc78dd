#include "sim/tasks/task_spec.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <tuple>

#include "core/error.h"
#include "core/yaml_fields.h"
#include "sim/predicates/articulation.h"
#include "sim/predicates/registry.h"
#include "sim/predicates/scene_index.h"

namespace foresight::sim {

const InstanceSpec* TaskSpec::FindInstance(const std::string& name) const {
  for (const auto* list : {&fixtures, &objects}) {
    for (const auto& inst : *list) {
      if (inst.name == name) return &inst;
    }
  }
  return nullptr;
}

const TableRegion* TaskSpec::FindRegion(const std::string& name) const {
  for (const auto& r : regions) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::map<std::string, std::string> TaskSpec::Categories() const {
  std::map<std::string, std::string> out;
  for (const auto* list : {&fixtures, &objects}) {
    for (const auto& inst : *list) out[inst.name] = inst.category;
  }
  return out;
}

std::string TableNameForArena(const std::string& arena) {
  static const std::map<std::string, std::string> kTables = {{"tabletop", "main_table"},
                                                             {"kitchen", "kitchen_table"},
                                                             {"floor", "floor"},
                                                             {"living_room", "living_room_table"},
                                                             {"study", "study_table"}};
  auto it = kTables.find(arena);
  FS_CHECK(it != kTables.end(), "unknown arena '", arena,
           "' (known: tabletop, kitchen, floor, living_room, study)");
  return it->second;
}

std::string InstructionFromLiberoFile(const std::string& stem) {
  std::string s = stem;
  // LIBERO-90/10 stems start with an upper-case scene name, e.g. "KITCHEN_SCENE10_".
  if (!s.empty() && std::isupper(static_cast<unsigned char>(s[0]))) {
    const size_t scene = s.find("SCENE");
    if (scene != std::string::npos) {
      size_t end = scene + 5;
      while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
      if (end < s.size() && s[end] == '_') s = s.substr(end + 1);
    }
  }
  for (char& c : s) {
    if (c == '_') c = ' ';
  }
  return s;
}

namespace {

struct Loader {
  const CategoryCatalog& catalog;
  TaskSpec spec;

  static std::string ElementWhere(const YamlFields& parent, const std::string& key, size_t i,
                                  const YAML::Node& node) {
    return StrCat(parent.file(), ":", node.Mark().line + 1, ": field '", key, "[", i, "]'");
  }

  std::array<double, 2> Range(const YamlFields& f, const std::string& key) {
    const auto v = f.Get<std::vector<double>>(key);
    FS_CHECK(v.size() == 2, f.Where(key), ": expected [min, max], got ", v.size(), " values");
    FS_CHECK(v[0] <= v[1], f.Where(key), ": bad range [", v[0], ", ", v[1], "]: min > max");
    return {v[0], v[1]};
  }

  void ReadRegions(const YamlFields& top) {
    if (!top.Has("regions")) return;
    const YamlFields regions = top.Child("regions");
    for (const auto& kv : regions.node()) {
      const std::string name = kv.first.as<std::string>();
      const YamlFields r = regions.Child(name);
      r.RejectUnknown({"x", "y", "yaw"});
      TableRegion region{name, Range(r, "x"), Range(r, "y"), std::nullopt};
      if (r.Has("yaw")) region.yaw_rad = Range(r, "yaw");
      spec.regions.push_back(region);
    }
  }

  InstanceSpec ReadInstance(const YamlFields& f, bool fixture) {
    f.RejectUnknown(fixture ? std::set<std::string>{"name", "category", "on"}
                            : std::set<std::string>{"name", "category", "on", "in"});
    InstanceSpec inst;
    inst.name = f.Get<std::string>("name");
    inst.category = f.Get<std::string>("category");
    inst.fixture = fixture;
    FS_CHECK(!inst.name.empty() && !IsRegionName(inst.name) && inst.name != spec.table,
             f.Where("name"), ": bad instance name '", inst.name, "'");
    FS_CHECK(spec.FindInstance(inst.name) == nullptr, f.Where("name"), ": duplicate instance '",
             inst.name, "'");
    if (catalog.has_category) {
      FS_CHECK(catalog.has_category(inst.category), f.Where("category"), ": unknown category '",
               inst.category, "'");
    }
    if (catalog.is_fixture) {
      FS_CHECK(catalog.is_fixture(inst.category) == fixture, f.Where("category"), ": '",
               inst.category, "' is ",
               fixture ? "a movable object: list it under objects"
                       : "a fixture: list it under fixtures");
    }
    const bool on = f.Has("on"), in = f.Has("in");
    FS_CHECK(on != in, f.Where(on ? "in" : "on"), ": give exactly one placement, 'on' or 'in'");
    const std::string key = on ? "on" : "in";
    const std::string target = f.Get<std::string>(key);
    inst.placement.target = target;
    if (!IsRegionName(target)) {
      FS_CHECK(on, f.Where(key), ": 'in' needs a region '<instance>/<region>', got '", target, "'");
      inst.placement.kind = Placement::Kind::kOnInstance;
    } else if (InstanceOf(target) == spec.table) {
      FS_CHECK(on, f.Where(key), ": use 'on' for table regions ('", target, "')");
      inst.placement.kind = Placement::Kind::kOnTableRegion;
      inst.placement.target = target.substr(spec.table.size() + 1);
      FS_CHECK(spec.FindRegion(inst.placement.target) != nullptr, f.Where(key),
               ": unknown table region '", target, "' (declare it under regions)");
    } else {
      inst.placement.kind = on ? Placement::Kind::kOnSite : Placement::Kind::kInSite;
    }
    FS_CHECK(!fixture || inst.placement.kind == Placement::Kind::kOnTableRegion, f.Where(key),
             ": fixtures are placed on a table region '", spec.table, "/<region>'");
    return inst;
  }

  // Checks the instance part of a name and, for regions, that the region exists.
  void CheckName(const std::string& where, const std::string& name) {
    const std::string inst = InstanceOf(name);
    if (inst == spec.table && IsRegionName(name)) {
      FS_CHECK(spec.FindRegion(name.substr(inst.size() + 1)) != nullptr, where,
               ": unknown table region '", name, "'");
      return;
    }
    const InstanceSpec* s = spec.FindInstance(inst);
    FS_CHECK(s != nullptr, where, ": unknown instance '", inst, "' in '", name, "'");
    if (IsRegionName(name) && catalog.has_region) {
      const std::string region = name.substr(inst.size() + 1);
      FS_CHECK(catalog.has_region(s->category, region), where, ": category '", s->category,
               "' has no region '", region, "'");
    }
  }

  void CheckPlacements(const YamlFields& top) {
    const auto entries = top.Sequence("objects");
    for (size_t i = 0; i < spec.objects.size(); ++i) {
      const InstanceSpec& o = spec.objects[i];
      const std::string where =
          entries[i].Where(o.placement.kind == Placement::Kind::kInSite ? "in" : "on");
      if (o.placement.kind == Placement::Kind::kOnTableRegion) continue;
      CheckName(where, o.placement.target);
      FS_CHECK(InstanceOf(o.placement.target) != o.name, where, ": '", o.name,
               "' cannot be placed on itself");
      // Follow the support chain to catch cycles (a on b, b on a).
      std::string cur = o.name;
      for (int depth = 0;; ++depth) {
        FS_CHECK(depth <= static_cast<int>(spec.objects.size()), where,
                 ": placement cycle through '", o.name, "'");
        const InstanceSpec* s = spec.FindInstance(cur);
        if (s->placement.kind == Placement::Kind::kOnTableRegion) break;
        cur = InstanceOf(s->placement.target);
      }
    }
  }

  std::vector<Atom> ReadAtoms(const YamlFields& top, const std::string& key, bool init) {
    std::vector<Atom> atoms;
    if (!top.Has(key) && init) return atoms;
    const YAML::Node list = top.node()[key];
    FS_CHECK(list.IsSequence(), top.Where(key), " must be a list of [Predicate, args...]");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = ElementWhere(top, key, i, list[i]);
      FS_CHECK(list[i].IsSequence() && list[i].size() >= 1, where,
               ": expected [Predicate, args...]");
      Atom atom;
      try {
        atom.predicate = list[i][0].as<std::string>();
        for (size_t k = 1; k < list[i].size(); ++k)
          atom.args.push_back(list[i][k].as<std::string>());
      } catch (const YAML::Exception&) {
        throw Error(StrCat(where, ": atom entries must be names"));
      }
      try {
        CheckAtomShape(atom);
      } catch (const Error& e) {
        throw Error(StrCat(where, ": ", e.what()));
      }
      for (const auto& a : atom.args) CheckName(where, a);
      if (init) {
        const PredicateInfo* p = FindPredicate(atom.predicate);
        FS_CHECK(p->name == "Open" || p->name == "TurnOn", where, ": ", AtomToString(atom),
                 ": initial states can only sample Open or TurnOn");
        const InstanceSpec* s = spec.FindInstance(InstanceOf(atom.args[0]));
        FS_CHECK(s != nullptr && FindArticulationRule(s->category) != nullptr, where, ": '",
                 atom.args[0], "' is not an articulated fixture");
      }
      atom.predicate = FindPredicate(atom.predicate)->name;  // canonical spelling
      atoms.push_back(atom);
    }
    FS_CHECK(init || !atoms.empty(), top.Where(key), ": the goal needs at least one atom");
    return atoms;
  }

  void Load(const std::string& path) {
    const YamlFields top(LoadYamlFile(path), path);
    top.RejectUnknown({"suite", "index", "libero_file", "instruction", "arena", "max_steps",
                       "shrink_regions_by_radius", "regions", "fixtures", "objects", "init",
                       "goal"});
    spec.file = path;
    spec.suite = top.Get<std::string>("suite");
    for (char c : spec.suite) {
      FS_CHECK(std::islower(static_cast<unsigned char>(c)) ||
                   std::isdigit(static_cast<unsigned char>(c)) || c == '_',
               top.Where("suite"), ": bad suite name '", spec.suite, "'");
    }
    spec.index = top.Get<int>("index");
    FS_CHECK(spec.index >= 0, top.Where("index"), ": must be >= 0, got ", spec.index);
    const std::filesystem::path p(path);
    const std::string stem = p.stem().string();
    FS_CHECK(stem.size() > 3 && std::isdigit(static_cast<unsigned char>(stem[0])) &&
                 std::isdigit(static_cast<unsigned char>(stem[1])) && stem[2] == '_' &&
                 std::stoi(stem.substr(0, 2)) == spec.index,
             top.Where("index"), ": file name '", p.filename().string(),
             "' must start with the two-digit index (", spec.index, ")");
    spec.id = spec.suite + "/" + stem;
    spec.libero_file = top.Get<std::string>("libero_file");
    spec.instruction = top.Get<std::string>("instruction");
    const std::string expected = InstructionFromLiberoFile(spec.libero_file);
    FS_CHECK(spec.instruction == expected, top.Where("instruction"), ": '", spec.instruction,
             "' differs from the instruction LIBERO derives from libero_file: '", expected, "'");
    spec.arena = top.Get<std::string>("arena");
    try {
      spec.table = TableNameForArena(spec.arena);
    } catch (const Error& e) {
      throw Error(StrCat(top.Where("arena"), ": ", e.what()));
    }
    spec.max_steps = top.Get<int>("max_steps");
    FS_CHECK(spec.max_steps > 0, top.Where("max_steps"), ": must be > 0, got ", spec.max_steps);
    spec.shrink_regions_by_radius = top.Get<bool>("shrink_regions_by_radius");
    ReadRegions(top);
    if (top.Has("fixtures")) {
      for (const auto& f : top.Sequence("fixtures")) spec.fixtures.push_back(ReadInstance(f, true));
    }
    for (const auto& f : top.Sequence("objects")) spec.objects.push_back(ReadInstance(f, false));
    CheckPlacements(top);
    spec.init = ReadAtoms(top, "init", true);
    spec.goal = ReadAtoms(top, "goal", false);
  }
};

}  // namespace

TaskSpec LoadTaskFile(const std::string& path, const CategoryCatalog& catalog) {
  Loader loader{catalog, {}};
  loader.Load(path);
  return std::move(loader.spec);
}

int SuiteOrder(const std::string& suite) {
  static const std::vector<std::string> kOrder = {"libero_spatial", "libero_object", "libero_goal",
                                                  "libero_10"};
  auto it = std::find(kOrder.begin(), kOrder.end(), suite);
  return it == kOrder.end() ? static_cast<int>(kOrder.size())
                            : static_cast<int>(it - kOrder.begin());
}

std::vector<TaskSpec> LoadTaskDirectory(const std::string& dir, const CategoryCatalog& catalog) {
  namespace fs = std::filesystem;
  FS_CHECK(fs::is_directory(dir), dir, ": task directory not found");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<TaskSpec> tasks;
  for (const auto& f : files) tasks.push_back(LoadTaskFile(f, catalog));
  std::sort(tasks.begin(), tasks.end(), [](const TaskSpec& a, const TaskSpec& b) {
    return std::make_tuple(SuiteOrder(a.suite), a.suite, a.index) <
           std::make_tuple(SuiteOrder(b.suite), b.suite, b.index);
  });
  for (size_t i = 1; i < tasks.size(); ++i) {
    FS_CHECK(tasks[i].suite != tasks[i - 1].suite || tasks[i].index != tasks[i - 1].index,
             tasks[i].file, ": duplicate task index ", tasks[i].index, " in suite '",
             tasks[i].suite, "' (also ", tasks[i - 1].file, ")");
  }
  return tasks;
}

}  // namespace foresight::sim
