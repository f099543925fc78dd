// Lathe (surface of revolution) mesh generator for visual meshes of round objects.
#ifndef FORESIGHT_SIM_ASSETS_LATHE_H_
#define FORESIGHT_SIM_ASSETS_LATHE_H_

#include <array>
#include <string>
#include <vector>

namespace foresight::sim::assets {

// One point of a lathe profile: radius from the z axis and height, both in metres.
struct ProfilePoint {
  double r_m;
  double z_m;
};

// Triangle mesh: vertices as x,y,z triples (m), faces as vertex-index triples.
struct TriMesh {
  std::vector<double> vertices;
  std::vector<int> faces;
};

// Revolves a closed profile polygon (r >= 0; the last point connects back to the first) about
// the z axis with `segments` steps. Points with r == 0 become single pole vertices, so a profile
// that starts and ends on the axis gives a watertight solid. The result is oriented with
// outward normals (positive volume), as MuJoCo needs for mesh inertia. `scale_x`/`scale_y`
// squash the solid into an elliptic cross-section (bottles). Throws Error on a bad profile.
TriMesh Lathe(const std::vector<ProfilePoint>& profile, int segments, double scale_x = 1.0,
              double scale_y = 1.0);

// Signed volume of a closed triangle mesh, m^3 (positive when normals point outward).
double SignedVolume(const TriMesh& mesh);

// MJCF `<mesh name=... vertex=... face=.../>` element with the data inline.
std::string MeshElement(const std::string& name, const TriMesh& mesh);

}  // namespace foresight::sim::assets

#endif  // FORESIGHT_SIM_ASSETS_LATHE_H_
