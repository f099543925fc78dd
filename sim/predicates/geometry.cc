#include "sim/predicates/geometry.h"

#include <cmath>

namespace foresight::sim {
namespace {

// d = R * v, with R the row-major 3x3 site_xmat.
void MulRowMajor(const mjtNum* r, const mjtNum v[3], mjtNum out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2];
}

}  // namespace

bool InContact(const mjModel* m, const mjData* d, int root_a, int root_b) {
  for (int i = 0; i < d->ncon; ++i) {
    const int ra = m->body_rootid[m->geom_bodyid[d->contact[i].geom1]];
    const int rb = m->body_rootid[m->geom_bodyid[d->contact[i].geom2]];
    if ((ra == root_a && rb == root_b) || (ra == root_b && rb == root_a)) return true;
  }
  return false;
}

bool OnObject(const mjModel* m, const mjData* d, int item_body, int support_body) {
  const mjtNum* p = d->xpos + 3 * item_body;
  const mjtNum* q = d->xpos + 3 * support_body;
  if (q[2] > p[2]) return false;
  if (std::hypot(p[0] - q[0], p[1] - q[1]) >= kOnObjectMaxXyDistM) return false;
  return InContact(m, d, item_body, support_body);
}

bool OnRegion(const mjModel* m, const mjData* d, int item_body, int site, int parent_body) {
  const mjtNum* p = d->xpos + 3 * item_body;
  const mjtNum* c = d->site_xpos + 3 * site;
  const mjtNum* s = m->site_size + 3 * site;
  const mjtNum v[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  mjtNum local[3];
  MulRowMajor(d->site_xmat + 9 * site, v, local);
  const bool in_slab = local[2] > s[2] - kOnRegionBelowM && local[2] < s[2] + kOnRegionAboveM &&
                       std::fabs(local[0]) < s[0] && std::fabs(local[1]) < s[1];
  if (!in_slab) return false;
  return parent_body < 0 || InContact(m, d, item_body, parent_body);
}

bool InRegion(const mjModel* m, const mjData* d, int item_body, int site) {
  const mjtNum* p = d->xpos + 3 * item_body;
  const mjtNum* c = d->site_xpos + 3 * site;
  mjtNum half[3];
  MulRowMajor(d->site_xmat + 9 * site, m->site_size + 3 * site, half);
  for (int i = 0; i < 3; ++i) {
    const double h = std::fabs(half[i]);
    const double lower = c[i] - h - (i == 2 ? kInRegionLowerZSlackM : 0.0);
    if (!(p[i] > lower && p[i] < c[i] + h)) return false;
  }
  return true;
}

}  // namespace foresight::sim
