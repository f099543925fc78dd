// LIBERO's geometric tests (libero-spec.md section 1.5), on MuJoCo ids.
//
// All positions are the instances' root-body origins (bottom centres), world frame, m.
#ifndef FORESIGHT_SIM_PREDICATES_GEOMETRY_H_
#define FORESIGHT_SIM_PREDICATES_GEOMETRY_H_

#include <mujoco/mujoco.h>

namespace foresight::sim {

// Tolerances of LIBERO's tests.
inline constexpr double kOnObjectMaxXyDistM = 0.03;    // On(a, b): |xy(a) - xy(b)| < 3 cm
inline constexpr double kOnRegionBelowM = 0.005;       // slab: s_z - 5 mm < d_z
inline constexpr double kOnRegionAboveM = 0.10;        //       d_z < s_z + 10 cm
inline constexpr double kInRegionLowerZSlackM = 0.01;  // In: lower z bound lowered by 1 cm

// True iff an active contact (d->contact[0..ncon)) joins a geom of body tree `root_a` with a
// geom of body tree `root_b` (robosuite's check_contact).
bool InContact(const mjModel* m, const mjData* d, int root_a, int root_b);

// On(item, support) for an object/fixture support: z(support) <= z(item), the two touch, and
// their origins are less than 3 cm apart in xy.
bool OnObject(const mjModel* m, const mjData* d, int item_body, int support_body);

// On(item, region site): with d = R_site * (p - site_pos) and half-size s,
// s_z - 0.005 < d_z < s_z + 0.10, |d_x| < s_x, |d_y| < s_y; plus contact with parent_body if
// the site belongs to an instance (parent_body >= 0). As LIBERO, d multiplies by R_site (not
// its transpose); the two agree for the sites of the four suites (unrotated, or rotated by 0 or
// pi about z).
bool OnRegion(const mjModel* m, const mjData* d, int item_body, int site, int parent_body);

// In(item, region site): point-in-box of the item origin, box = site_pos -/+ |R_site * s| with
// the lower z bound lowered by 1 cm (LIBERO's in_box). No contact requirement.
bool InRegion(const mjModel* m, const mjData* d, int item_body, int site);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_PREDICATES_GEOMETRY_H_
