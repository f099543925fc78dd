// Small MJCF text writer used by the asset builders: instance-prefixed names, geoms with the
// contact parameters of movable objects or fixtures, sites, joints and inertials.
#ifndef FORESIGHT_SIM_ASSETS_MJCF_WRITER_H_
#define FORESIGHT_SIM_ASSETS_MJCF_WRITER_H_

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "sim/assets/lathe.h"
#include "sim/scene_xml.h"

namespace foresight::sim::assets {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z
using Rgba = std::array<double, 4>;

constexpr Quat kIdentityQuat{1, 0, 0, 0};
Quat QuatAxisAngle(const Vec3& axis, double angle_rad);
Quat QuatMul(const Quat& a, const Quat& b);
inline Quat QuatZ(double a) { return QuatAxisAngle({0, 0, 1}, a); }
inline Quat QuatY(double a) { return QuatAxisAngle({0, 1, 0}, a); }
inline Quat QuatX(double a) { return QuatAxisAngle({1, 0, 0}, a); }

// What a geom is for. Visual geoms never collide and carry no mass; collision geoms of movable
// objects are hidden (group 3) and use the LIBERO object contact parameters; kSolid geoms are
// both visible and colliding (boxy objects and fixtures).
enum class GeomRole { kVisual, kCollision, kSolid };

struct GeomSpec {
  std::string type = "box";  // MJCF geom type
  std::vector<double> size;  // MJCF size (half-sizes for box, r/half-length for cylinder)
  Vec3 pos{0, 0, 0};         // in the enclosing body frame, m
  Quat quat = kIdentityQuat;
  std::string material;  // local material name (prefixed by the writer), or empty
  std::string mesh;      // local mesh name for type "mesh"
  std::string name;      // local geom name, or empty for unnamed
  GeomRole role = GeomRole::kSolid;
  Rgba rgba{0, 0, 0, -1};  // overrides the material when alpha >= 0
};

class AssetWriter {
 public:
  // `movable` selects the object contact parameters (friction 0.95/0.3/0.1, solref 0.001 1,
  // solimp 0.998 0.998 0.001, condim 4) over the fixture ones.
  AssetWriter(std::string instance, bool movable);

  const std::string& instance() const { return instance_; }
  std::string Name(const std::string& local) const { return instance_ + "/" + local; }

  void Material(const std::string& name, const Rgba& rgba, double specular = 0.3,
                double shininess = 0.3, double reflectance = 0.0);
  void Mesh(const std::string& name, const TriMesh& mesh);

  // Opens a child body; `local_name` empty names it `<instance>` (the root body).
  void OpenBody(const std::string& local_name, const Vec3& pos, const Quat& quat = kIdentityQuat);
  void CloseBody();
  void FreeJoint();
  // Explicit inertial (mass kg, diagonal inertia kg m^2, centre of mass in body frame).
  void Inertial(const Vec3& com, double mass_kg, const Vec3& diag_inertia);
  // Solid box inertial of the given full extents, COM at its centre.
  void BoxInertial(const Vec3& com, double mass_kg, const Vec3& extents_m);
  void Geom(const GeomSpec& g);
  // Convenience: box with half-sizes.
  void Box(const Vec3& half, const Vec3& pos, const std::string& material,
           GeomRole role = GeomRole::kSolid, const Quat& quat = kIdentityQuat,
           const std::string& name = "");
  void Cylinder(double radius, double half_height, const Vec3& pos, const std::string& material,
                GeomRole role = GeomRole::kSolid, const Quat& quat = kIdentityQuat,
                const std::string& name = "");
  // Ring of `count` hidden collision boxes approximating a wall of revolution between profile
  // points (r0, z0) and (r1, z1), with wall half-thickness `half_thick`.
  void CollisionRing(int count, ProfilePoint from, ProfilePoint to, double half_thick,
                     double yaw_offset_rad = 0.0, GeomRole role = GeomRole::kCollision,
                     const std::string& material = "");
  void LatheVisual(const std::string& mesh_name, const std::vector<ProfilePoint>& profile,
                   const std::string& material, int segments = 32, double scale_x = 1.0,
                   double scale_y = 1.0, const Vec3& pos = {0, 0, 0});
  // Region site: box with half-sizes, invisible (alpha 0, group 4).
  void RegionSite(const std::string& region, const Vec3& half, const Vec3& pos,
                  const Quat& quat = kIdentityQuat);
  void Joint(const std::string& local_name, const std::string& type, const Vec3& axis,
             double range_lo, double range_hi, double damping, double armature = 0.0,
             const Vec3& pos = {0, 0, 0});
  // Contact exclusion between two bodies given by local names ("" = root).
  void Exclude(const std::string& body1, const std::string& body2);
  void Raw(const std::string& worldbody_text);

  XmlFragment Finish();

 private:
  std::string BodyName(const std::string& local) const {
    return local.empty() ? instance_ : Name(local);
  }
  void Indent();

  std::string instance_;
  bool movable_;
  XmlFragment frag_;
  std::ostringstream body_;
  int depth_ = 0;
};

// Formats numbers compactly ("%.6g"), space separated.
std::string Nums(const std::vector<double>& values);

}  // namespace foresight::sim::assets

#endif  // FORESIGHT_SIM_ASSETS_MJCF_WRITER_H_
