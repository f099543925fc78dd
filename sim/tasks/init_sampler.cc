#include "sim/tasks/init_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/error.h"

namespace foresight::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

int FreeJointQposAdr(const mjModel* m, const std::string& object) {
  const std::string name = object + "/joint";
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  FS_CHECK(j >= 0 && m->jnt_type[j] == mjJNT_FREE, "object '", object,
           "' has no free joint named '", name, "'");
  return m->jnt_qposadr[j];
}

void SetFreePose(const mjModel* m, mjData* d, const std::string& object,
                 const std::array<double, 3>& pos, double yaw) {
  double* q = d->qpos + FreeJointQposAdr(m, object);
  q[0] = pos[0], q[1] = pos[1], q[2] = pos[2];
  q[3] = std::cos(yaw / 2), q[4] = 0, q[5] = 0, q[6] = std::sin(yaw / 2);
}

// Highest collision surface under the footprint (centre + 6 points at 0.7 r), casting straight
// down from z_start. Visual-only geoms (contype = conaffinity = 0) are passed through.
double SurfaceBelow(const mjModel* m, const mjData* d, double x, double y, double z_start,
                    double radius) {
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 7; ++k) {
    const double a = 2 * kPi * k / 6;
    const double px = k == 0 ? x : x + 0.7 * radius * std::cos(a);
    const double py = k == 0 ? y : y + 0.7 * radius * std::sin(a);
    mjtNum pnt[3] = {px, py, z_start};
    const mjtNum down[3] = {0, 0, -1};
    for (int pass = 0; pass < 16; ++pass) {
      int geom = -1;
      const mjtNum dist = mj_ray(m, d, pnt, down, nullptr, 1, -1, &geom);
      if (dist < 0 || geom < 0) break;
      const double hit = pnt[2] - dist;
      if (m->geom_contype[geom] == 0 && m->geom_conaffinity[geom] == 0) {
        pnt[2] = hit - 1e-6;
        continue;
      }
      best = std::max(best, hit);
      break;
    }
  }
  return best;
}

double Clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

std::vector<FixturePose> SampleFixturePoses(const TaskSpec& task, const ArenaFrame& arena,
                                            Rng& rng) {
  std::vector<FixturePose> out;
  for (const auto& f : task.fixtures) {
    const TableRegion* r = task.FindRegion(f.placement.target);
    FS_CHECK(r != nullptr, task.file, ": fixture '", f.name, "' has no table region");
    FixturePose p;
    p.name = f.name;
    p.pos_m[0] = rng.Uniform(r->x_m[0], r->x_m[1]) + arena.workspace_offset_m[0];
    p.pos_m[1] = rng.Uniform(r->y_m[0], r->y_m[1]) + arena.workspace_offset_m[1];
    p.pos_m[2] = arena.support_top_z_m;
    p.yaw_rad = r->yaw_rad ? rng.Uniform((*r->yaw_rad)[0], (*r->yaw_rad)[1]) : 0.0;
    out.push_back(p);
  }
  return out;
}

std::vector<int> RobotJointIds(const mjModel* m, const TaskSpec& task) {
  std::set<int> instance_bodies;
  for (const auto& [name, category] : task.Categories()) {
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (b > 0) instance_bodies.insert(b);
  }
  std::vector<int> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (instance_bodies.count(m->body_rootid[m->jnt_bodyid[j]]) == 0) out.push_back(j);
  }
  return out;
}

std::vector<PlacedObject> PlaceScene(const TaskSpec& task, const mjModel* m, mjData* d,
                                     const SceneIndex& index, const ArenaFrame& arena,
                                     const GeometryLookup& geometry,
                                     const std::map<std::string, double>& robot_home,
                                     const InitSamplerOptions& options, Rng& rng) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  mju_zero(d->qvel, m->nv);
  // Park every object far away so ray casts only see what is already placed.
  for (size_t k = 0; k < task.objects.size(); ++k) {
    SetFreePose(m, d, task.objects[k].name, {100.0 + 2.0 * k, 100.0, -50.0}, 0.0);
  }
  for (int j : RobotJointIds(m, task)) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    auto it = name ? robot_home.find(name) : robot_home.end();
    double q = it != robot_home.end() ? it->second : m->qpos0[m->jnt_qposadr[j]];
    if (m->jnt_type[j] == mjJNT_HINGE) {
      q += rng.Uniform(-options.robot_joint_noise_rad, options.robot_joint_noise_rad);
    }
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
      d->qpos[m->jnt_qposadr[j]] = q;
    }
  }
  for (const Atom& atom : task.init) {
    const ArticulationRef ref = index.Articulation(atom.args[0]);
    for (int adr : ref.qpos_adr) {
      d->qpos[adr] = rng.Uniform(ref.rule->init_open_lo, ref.rule->init_open_hi);
    }
  }
  mj_kinematics(m, d);

  std::vector<PlacedObject> placed;
  struct Circle {
    double x, y, r;
  };
  std::vector<Circle> circles;
  auto find_placed = [&](const std::string& name) -> const PlacedObject* {
    for (const auto& p : placed) {
      if (p.name == name) return &p;
    }
    return nullptr;
  };

  // Table regions first, in file order (LIBERO's sequential sampler).
  for (const auto& o : task.objects) {
    if (o.placement.kind != Placement::Kind::kOnTableRegion) continue;
    const TableRegion& r = *task.FindRegion(o.placement.target);
    const double rs = Clamp(geometry(o.category).horizontal_radius_m, options.min_sampling_radius_m,
                            options.max_sampling_radius_m);
    const double shrink = task.shrink_regions_by_radius ? rs : 0.0;
    bool ok = false;
    double x = 0, y = 0;
    for (int t = 0; t < options.placement_tries && !ok; ++t) {
      // lo may exceed hi: numpy's uniform(low, high) then samples the inverted window.
      x = rng.Uniform(r.x_m[0] + shrink, r.x_m[1] - shrink) + arena.workspace_offset_m[0];
      y = rng.Uniform(r.y_m[0] + shrink, r.y_m[1] - shrink) + arena.workspace_offset_m[1];
      ok = std::none_of(circles.begin(), circles.end(),
                        [&](const Circle& c) { return std::hypot(c.x - x, c.y - y) < c.r + rs; });
    }
    FS_CHECK(ok, task.file, ": cannot place '", o.name, "' in region '", r.name, "' after ",
             options.placement_tries, " tries without overlapping another object");
    circles.push_back({x, y, rs});
    const double yaw = r.yaw_rad ? rng.Uniform((*r.yaw_rad)[0], (*r.yaw_rad)[1]) : 0.0;
    const std::array<double, 3> pos = {x, y, arena.support_top_z_m + options.drop_height_m};
    SetFreePose(m, d, o.name, pos, yaw);
    placed.push_back({o.name, pos, arena.support_top_z_m});
  }
  mj_kinematics(m, d);

  // Stacked objects, supports before what they carry.
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& o : task.objects) {
      if (find_placed(o.name) != nullptr) continue;
      const std::string support = InstanceOf(o.placement.target);
      const InstanceSpec* s = task.FindInstance(support);
      if (!s->fixture && find_placed(support) == nullptr) continue;
      const PlacementGeometry g = geometry(o.category);
      double x = 0, y = 0, z_start = 0;
      if (o.placement.kind == Placement::Kind::kOnInstance) {
        const int b = index.Entity(support).body_id;
        x = d->xpos[3 * b], y = d->xpos[3 * b + 1];
        z_start = d->xpos[3 * b + 2] + geometry(s->category).height_m + 0.05;
      } else {
        const RegionRef region = index.Region(o.placement.target);
        const mjtNum* c = d->site_xpos + 3 * region.site_id;
        const mjtNum* rot = d->site_xmat + 9 * region.site_id;
        const mjtNum* half = m->site_size + 3 * region.site_id;
        const double hx = std::max(half[0] - g.horizontal_radius_m, 0.0);
        const double hy = std::max(half[1] - g.horizontal_radius_m, 0.0);
        const double u = rng.Uniform(-hx, hx), v = rng.Uniform(-hy, hy);
        x = c[0] + rot[0] * u + rot[1] * v;
        y = c[1] + rot[3] * u + rot[4] * v;
        const double half_z = std::fabs(rot[6] * half[0] + rot[7] * half[1] + rot[8] * half[2]);
        z_start = c[2] + half_z + (o.placement.kind == Placement::Kind::kOnSite ? 0.10 : 0.0);
      }
      const double surface = SurfaceBelow(m, d, x, y, z_start, g.horizontal_radius_m);
      FS_CHECK(std::isfinite(surface), task.file, ": nothing below '", o.name, "' at (", x, ", ", y,
               ") to place it ", o.placement.target);
      const std::array<double, 3> pos = {x, y, surface + options.drop_height_m};
      SetFreePose(m, d, o.name, pos, 0.0);
      placed.push_back({o.name, pos, surface});
      mj_kinematics(m, d);
      progress = true;
    }
  }
  FS_CHECK(placed.size() == task.objects.size(), task.file,
           ": some objects could not be placed (placement through an unplaced support)");
  mj_forward(m, d);
  return placed;
}

std::string SettleAndCheck(const mjModel* m, mjData* d, const SceneIndex& index,
                           const Conjunction& goal, const std::vector<PlacedObject>& placed,
                           const InitSamplerOptions& options) {
  // Joints held fixed: everything that is not an object's free joint.
  std::vector<int> held;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) held.push_back(j);
  }
  std::vector<double> held_q;
  for (int j : held) held_q.push_back(d->qpos[m->jnt_qposadr[j]]);
  auto hold = [&] {
    for (size_t k = 0; k < held.size(); ++k) {
      d->qpos[m->jnt_qposadr[held[k]]] = held_q[k];
      d->qvel[m->jnt_dofadr[held[k]]] = 0;
    }
  };
  mju_zero(d->ctrl, m->nu);
  const int steps = static_cast<int>(std::ceil(options.settle_time_s / m->opt.timestep));
  const int window = static_cast<int>(std::ceil(options.drift_window_s / m->opt.timestep));
  std::vector<int> bodies;
  for (const auto& p : placed) bodies.push_back(index.Entity(p.name).body_id);
  std::vector<std::array<double, 3>> before(bodies.size());
  for (int s = 0; s < steps; ++s) {
    if (s == steps - window) {
      for (size_t k = 0; k < bodies.size(); ++k) {
        for (int c = 0; c < 3; ++c) before[k][c] = d->qpos[FreeJointQposAdr(m, placed[k].name) + c];
      }
    }
    hold();
    mj_step(m, d);
  }
  hold();
  mj_forward(m, d);
  for (size_t k = 0; k < placed.size(); ++k) {
    const PlacedObject& p = placed[k];
    const int b = bodies[k];
    const mjtNum* x = d->xpos + 3 * b;
    const double shift = std::hypot(x[0] - p.spawn_pos_m[0], x[1] - p.spawn_pos_m[1]);
    if (shift > options.max_settle_xy_shift_m) {
      return StrCat(p.name, " slid ", shift, " m while settling");
    }
    if (x[2] < p.support_z_m - options.max_settle_drop_m) {
      return StrCat(p.name, " fell ", p.support_z_m - x[2], " m below its support");
    }
    const double up = d->xmat[9 * b + 8];
    if (up < options.min_upright_cos) return StrCat(p.name, " tipped over (cos ", up, ")");
    const double drift = mju_dist3(x, before[k].data());
    if (drift > options.max_final_drift_m) {
      return StrCat(p.name, " still moving: ", drift, " m in the last ", options.drift_window_s,
                    " s of settling");
    }
  }
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  if (goal.Holds(m, d)) return "the goal already holds";
  return "";
}

}  // namespace foresight::sim
