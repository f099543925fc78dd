#include "sim/assets/lathe.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.h"

namespace foresight::sim::assets {

namespace {
constexpr double kPoleEpsM = 1e-9;

void AppendNumber(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.5g", std::abs(v) < 1e-12 ? 0.0 : v);
  if (!out->empty() && out->back() != '"') out->push_back(' ');
  out->append(buf);
}
}  // namespace

TriMesh Lathe(const std::vector<ProfilePoint>& profile, int segments, double scale_x,
              double scale_y) {
  FS_CHECK(profile.size() >= 3, "Lathe: profile needs >= 3 points, got ", profile.size());
  FS_CHECK(segments >= 3, "Lathe: segments must be >= 3, got ", segments);
  TriMesh mesh;
  // Vertex index of profile point i at segment s (poles have one vertex).
  std::vector<int> first(profile.size());
  std::vector<bool> pole(profile.size());
  for (size_t i = 0; i < profile.size(); ++i) {
    FS_CHECK(profile[i].r_m >= 0, "Lathe: negative radius ", profile[i].r_m, " at point ", i);
    pole[i] = profile[i].r_m < kPoleEpsM;
    first[i] = static_cast<int>(mesh.vertices.size() / 3);
    const int count = pole[i] ? 1 : segments;
    for (int s = 0; s < count; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      mesh.vertices.push_back(profile[i].r_m * std::cos(a) * scale_x);
      mesh.vertices.push_back(profile[i].r_m * std::sin(a) * scale_y);
      mesh.vertices.push_back(profile[i].z_m);
    }
  }
  auto vid = [&](size_t i, int s) { return pole[i] ? first[i] : first[i] + (s % segments); };
  for (size_t i = 0; i < profile.size(); ++i) {
    const size_t j = (i + 1) % profile.size();
    if (pole[i] && pole[j]) continue;
    for (int s = 0; s < segments; ++s) {
      const int a = vid(i, s), b = vid(i, s + 1), c = vid(j, s + 1), d = vid(j, s);
      if (!pole[i]) mesh.faces.insert(mesh.faces.end(), {a, b, d});
      if (!pole[j]) mesh.faces.insert(mesh.faces.end(), {b, c, d});
    }
  }
  if (SignedVolume(mesh) < 0) {
    for (size_t f = 0; f < mesh.faces.size(); f += 3)
      std::swap(mesh.faces[f + 1], mesh.faces[f + 2]);
  }
  FS_CHECK(SignedVolume(mesh) > 0, "Lathe: profile encloses no volume");
  return mesh;
}

double SignedVolume(const TriMesh& mesh) {
  double v6 = 0;
  const auto& p = mesh.vertices;
  for (size_t f = 0; f + 2 < mesh.faces.size(); f += 3) {
    const double* a = &p[3 * mesh.faces[f]];
    const double* b = &p[3 * mesh.faces[f + 1]];
    const double* c = &p[3 * mesh.faces[f + 2]];
    v6 += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v6 / 6.0;
}

std::string MeshElement(const std::string& name, const TriMesh& mesh) {
  std::string out = "<mesh name=\"" + name + "\" vertex=\"";
  for (double v : mesh.vertices) AppendNumber(&out, v);
  out += "\" face=\"";
  for (int f : mesh.faces) {
    if (out.back() != '"') out.push_back(' ');
    out += std::to_string(f);
  }
  out += "\"/>\n";
  return out;
}

}  // namespace foresight::sim::assets
