#include "sim/assets/mjcf_writer.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.h"

namespace foresight::sim::assets {

namespace {
// LIBERO object contact parameters (libero-spec.md section 1.6).
constexpr char kObjectContact[] =
    "friction=\"0.95 0.3 0.1\" solref=\"0.001 1\" solimp=\"0.998 0.998 0.001\" condim=\"4\"";
// Fixtures: wooden/painted surfaces, default MuJoCo solver parameters.
constexpr char kFixtureContact[] = "friction=\"1 0.005 0.0001\" condim=\"3\"";

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}
}  // namespace

std::string Nums(const std::vector<double>& values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out.push_back(' ');
    out += Num(v);
  }
  return out;
}

Quat QuatAxisAngle(const Vec3& axis, double angle_rad) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double s = std::sin(angle_rad / 2) / n;
  return {std::cos(angle_rad / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}

Quat QuatMul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

AssetWriter::AssetWriter(std::string instance, bool movable)
    : instance_(std::move(instance)), movable_(movable) {
  FS_CHECK(!instance_.empty(), "AssetWriter: empty instance name");
  FS_CHECK(instance_.find_first_of("\"<>& ") == std::string::npos, "AssetWriter: instance name '",
           instance_, "' has characters not allowed in MJCF names");
}

void AssetWriter::Indent() {
  for (int i = 0; i < depth_ + 1; ++i) body_ << "  ";
}

void AssetWriter::Material(const std::string& name, const Rgba& rgba, double specular,
                           double shininess, double reflectance) {
  frag_.assets += "<material name=\"" + Name(name) + "\" rgba=\"" +
                  Nums({rgba[0], rgba[1], rgba[2], rgba[3]}) + "\" specular=\"" + Num(specular) +
                  "\" shininess=\"" + Num(shininess) + "\" reflectance=\"" + Num(reflectance) +
                  "\"/>\n";
}

void AssetWriter::Mesh(const std::string& name, const TriMesh& mesh) {
  frag_.assets += MeshElement(Name(name), mesh);
}

void AssetWriter::OpenBody(const std::string& local_name, const Vec3& pos, const Quat& quat) {
  Indent();
  body_ << "<body name=\"" << BodyName(local_name) << "\" pos=\"" << Nums({pos[0], pos[1], pos[2]})
        << "\"";
  if (quat != kIdentityQuat)
    body_ << " quat=\"" << Nums({quat[0], quat[1], quat[2], quat[3]}) << "\"";
  body_ << ">\n";
  ++depth_;
}

void AssetWriter::CloseBody() {
  FS_CHECK(depth_ > 0, "AssetWriter: CloseBody without OpenBody in ", instance_);
  --depth_;
  Indent();
  body_ << "</body>\n";
}

void AssetWriter::FreeJoint() {
  Indent();
  body_ << "<freejoint name=\"" << Name("joint") << "\"/>\n";
}

void AssetWriter::Inertial(const Vec3& com, double mass_kg, const Vec3& diag) {
  Indent();
  body_ << "<inertial pos=\"" << Nums({com[0], com[1], com[2]}) << "\" mass=\"" << Num(mass_kg)
        << "\" diaginertia=\"" << Nums({diag[0], diag[1], diag[2]}) << "\"/>\n";
}

void AssetWriter::BoxInertial(const Vec3& com, double mass_kg, const Vec3& e) {
  const double k = mass_kg / 12.0;
  Inertial(com, mass_kg,
           {k * (e[1] * e[1] + e[2] * e[2]), k * (e[0] * e[0] + e[2] * e[2]),
            k * (e[0] * e[0] + e[1] * e[1])});
}

void AssetWriter::Geom(const GeomSpec& g) {
  Indent();
  body_ << "<geom";
  if (!g.name.empty()) body_ << " name=\"" << Name(g.name) << "\"";
  body_ << " type=\"" << g.type << "\"";
  if (!g.size.empty()) body_ << " size=\"" << Nums(g.size) << "\"";
  if (g.pos != Vec3{0, 0, 0}) body_ << " pos=\"" << Nums({g.pos[0], g.pos[1], g.pos[2]}) << "\"";
  if (g.quat != kIdentityQuat) {
    body_ << " quat=\"" << Nums({g.quat[0], g.quat[1], g.quat[2], g.quat[3]}) << "\"";
  }
  if (!g.mesh.empty()) body_ << " mesh=\"" << Name(g.mesh) << "\"";
  if (!g.material.empty()) body_ << " material=\"" << Name(g.material) << "\"";
  if (g.rgba[3] >= 0)
    body_ << " rgba=\"" << Nums({g.rgba[0], g.rgba[1], g.rgba[2], g.rgba[3]}) << "\"";
  switch (g.role) {
    case GeomRole::kVisual:
      body_ << " group=\"1\" contype=\"0\" conaffinity=\"0\" mass=\"0\"";
      break;
    case GeomRole::kCollision:
      body_ << " group=\"3\" " << (movable_ ? kObjectContact : kFixtureContact);
      if (g.rgba[3] < 0 && g.material.empty()) body_ << " rgba=\"0.4 0.6 0.9 0.5\"";
      break;
    case GeomRole::kSolid:
      body_ << " group=\"0\" " << (movable_ ? kObjectContact : kFixtureContact);
      break;
  }
  body_ << "/>\n";
}

void AssetWriter::Box(const Vec3& half, const Vec3& pos, const std::string& material, GeomRole role,
                      const Quat& quat, const std::string& name) {
  GeomSpec g;
  g.type = "box";
  g.size = {half[0], half[1], half[2]};
  g.pos = pos;
  g.quat = quat;
  g.material = material;
  g.role = role;
  g.name = name;
  Geom(g);
}

void AssetWriter::Cylinder(double radius, double half_height, const Vec3& pos,
                           const std::string& material, GeomRole role, const Quat& quat,
                           const std::string& name) {
  GeomSpec g;
  g.type = "cylinder";
  g.size = {radius, half_height};
  g.pos = pos;
  g.quat = quat;
  g.material = material;
  g.role = role;
  g.name = name;
  Geom(g);
}

void AssetWriter::CollisionRing(int count, ProfilePoint from, ProfilePoint to, double half_thick,
                                double yaw_offset_rad, GeomRole role, const std::string& material) {
  const double dr = to.r_m - from.r_m, dz = to.z_m - from.z_m;
  const double len = std::sqrt(dr * dr + dz * dz);
  const double tilt = std::atan2(dr, dz);  // rotation about the tangential axis
  const double r_mid = 0.5 * (from.r_m + to.r_m);
  const double z_mid = 0.5 * (from.z_m + to.z_m);
  // Tangential half-width: overlap neighbours slightly so no gap opens between boxes.
  const double half_w = 1.15 * (r_mid + half_thick) * std::tan(M_PI / count);
  for (int i = 0; i < count; ++i) {
    const double a = yaw_offset_rad + 2.0 * M_PI * i / count;
    // Local frame: x radial (outward), y tangential, z along the wall.
    const Quat q = QuatMul(QuatZ(a), QuatY(tilt));
    Box({half_thick, half_w, 0.5 * len}, {r_mid * std::cos(a), r_mid * std::sin(a), z_mid},
        material, role, q);
  }
}

void AssetWriter::LatheVisual(const std::string& mesh_name,
                              const std::vector<ProfilePoint>& profile, const std::string& material,
                              int segments, double scale_x, double scale_y, const Vec3& pos) {
  Mesh(mesh_name, Lathe(profile, segments, scale_x, scale_y));
  GeomSpec g;
  g.type = "mesh";
  g.mesh = mesh_name;
  g.material = material;
  g.role = GeomRole::kVisual;
  g.pos = pos;
  Geom(g);
}

void AssetWriter::RegionSite(const std::string& region, const Vec3& half, const Vec3& pos,
                             const Quat& quat) {
  Indent();
  body_ << "<site name=\"" << Name(region) << "\" type=\"box\" size=\""
        << Nums({half[0], half[1], half[2]}) << "\" pos=\"" << Nums({pos[0], pos[1], pos[2]})
        << "\"";
  if (quat != kIdentityQuat)
    body_ << " quat=\"" << Nums({quat[0], quat[1], quat[2], quat[3]}) << "\"";
  body_ << " group=\"4\" rgba=\"0 1 0 0\"/>\n";
}

void AssetWriter::Joint(const std::string& local_name, const std::string& type, const Vec3& axis,
                        double range_lo, double range_hi, double damping, double armature,
                        const Vec3& pos) {
  Indent();
  body_ << "<joint name=\"" << Name(local_name) << "\" type=\"" << type << "\" axis=\""
        << Nums({axis[0], axis[1], axis[2]}) << "\" pos=\"" << Nums({pos[0], pos[1], pos[2]})
        << "\" limited=\"true\" range=\"" << Nums({range_lo, range_hi}) << "\" damping=\""
        << Num(damping) << "\" armature=\"" << Num(armature) << "\"/>\n";
}

void AssetWriter::Exclude(const std::string& body1, const std::string& body2) {
  frag_.contacts +=
      "<exclude body1=\"" + BodyName(body1) + "\" body2=\"" + BodyName(body2) + "\"/>\n";
}

void AssetWriter::Raw(const std::string& text) {
  Indent();
  body_ << text << "\n";
}

XmlFragment AssetWriter::Finish() {
  FS_CHECK(depth_ == 0, "AssetWriter: ", depth_, " unclosed bodies in ", instance_);
  frag_.worldbody = body_.str();
  return frag_;
}

}  // namespace foresight::sim::assets
