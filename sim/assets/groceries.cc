// Grocery items (HOPE-like boxes, cans, bottles, cartons), the wine bottle and the book. Boxy
// items are one solid box plus coloured visual label bands; round items use lathe visuals over
// cylinder/box collision geoms.
#include <utility>

#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kCol = GeomRole::kCollision;
constexpr GeomRole kVis = GeomRole::kVisual;
constexpr GeomRole kSolid = GeomRole::kSolid;

// A box lying flat (extents x, y, z full, m) with a label band around its middle and a stripe
// on the top face, so the item reads at 224x224.
void FlatBox(AssetWriter& w, const Vec3& e, const Rgba& body, const Rgba& label, const Rgba& stripe,
             double mass_kg) {
  w.Material("body", body, 0.3, 0.3);
  w.Material("label", label, 0.3, 0.3);
  w.Material("stripe", stripe, 0.3, 0.3);
  w.BoxInertial({0, 0, 0.5 * e[2]}, mass_kg, e);
  w.Box({0.5 * e[0], 0.5 * e[1], 0.5 * e[2]}, {0, 0, 0.5 * e[2]}, "body");
  w.Box({0.22 * e[0], 0.5 * e[1] + 0.0005, 0.5 * e[2] + 0.0005}, {0, 0, 0.5 * e[2]}, "label", kVis);
  w.Box({0.45 * e[0], 0.12 * e[1], 0.0005}, {0, 0.25 * e[1], e[2] + 0.0003}, "stripe", kVis);
}

// Food can of radius r and height h: metal lathe with rims, two label bands.
void Can(AssetWriter& w, double r, double h, const Rgba& upper, const Rgba& lower, double split,
         double mass_kg) {
  w.Material("metal", {0.75, 0.75, 0.77, 1}, 0.9, 0.8, 0.1);
  w.Material("upper", upper, 0.4, 0.4);
  w.Material("lower", lower, 0.4, 0.4);
  const double ixx = mass_kg * (3 * r * r + h * h) / 12.0;
  w.Inertial({0, 0, 0.5 * h}, mass_kg, {ixx, ixx, 0.5 * mass_kg * r * r});
  w.LatheVisual("mesh",
                {{0, 0.001},
                 {r - 0.004, 0.001},
                 {r - 0.002, 0},
                 {r, 0.003},
                 {r, h - 0.003},
                 {r - 0.002, h},
                 {r - 0.004, h - 0.002},
                 {0, h - 0.002}},
                "metal", 40);
  w.LatheVisual("upper_mesh",
                {{r + 0.0005, h * split},
                 {r + 0.0005, h - 0.006},
                 {r - 0.001, h - 0.006},
                 {r - 0.001, h * split}},
                "upper", 40);
  w.LatheVisual(
      "lower_mesh",
      {{r + 0.0005, 0.006}, {r + 0.0005, h * split}, {r - 0.001, h * split}, {r - 0.001, 0.006}},
      "lower", 40);
  w.Cylinder(r, 0.5 * h, {0, 0, 0.5 * h}, "", kCol);
}

// Squeeze bottle / sauce bottle with an elliptic section: full extents sx x sy, height h.
void Bottle(AssetWriter& w, double sx, double sy, double h, const Rgba& body, const Rgba& label,
            const Rgba& cap, double mass_kg) {
  w.Material("body", body, 0.6, 0.6);
  w.Material("label", label, 0.3, 0.3);
  w.Material("cap", cap, 0.4, 0.4);
  const double r = 0.5 * sy;
  const double scale_x = sx / sy;
  const double shoulder = 0.72 * h, neck_r = 0.011;
  w.BoxInertial({0, 0, 0.4 * h}, mass_kg, {sx, sy, h});
  w.LatheVisual("mesh",
                {{0, 0},
                 {r - 0.004, 0},
                 {r, 0.005},
                 {r, shoulder - 0.01},
                 {0.75 * r, shoulder + 0.008},
                 {neck_r + 0.002, h - 0.025},
                 {0, h - 0.025}},
                "body", 32, scale_x, 1.0);
  w.LatheVisual(
      "label_mesh",
      {{r + 0.0006, 0.2 * h}, {r + 0.0006, 0.58 * h}, {r - 0.002, 0.58 * h}, {r - 0.002, 0.2 * h}},
      "label", 32, scale_x, 1.0);
  w.Cylinder(neck_r, 0.0125, {0, 0, h - 0.0125}, "cap", kSolid);
  w.Box({0.5 * sx, 0.5 * sy, 0.5 * shoulder}, {0, 0, 0.5 * shoulder}, "", kCol);
  w.Box({0.35 * sx, 0.35 * sy, 0.5 * (h - 0.025 - shoulder)}, {0, 0, 0.5 * (h - 0.025 + shoulder)},
        "", kCol);
}

// Gable-top carton: square section s, height h (ridge included).
void Carton(AssetWriter& w, double s, double h, const Rgba& body, const Rgba& band, const Rgba& cap,
            double mass_kg) {
  const double gable = 0.022, fin = 0.006;
  const double hb = h - gable - fin;  // height of the vertical walls
  w.Material("body", body, 0.2, 0.2);
  w.Material("band", band, 0.2, 0.2);
  w.Material("cap", cap, 0.4, 0.4);
  w.BoxInertial({0, 0, 0.45 * h}, mass_kg, {s, s, h});
  w.Box({0.5 * s, 0.5 * s, 0.5 * hb}, {0, 0, 0.5 * hb}, "body");
  w.Box({0.5 * s + 0.0005, 0.5 * s + 0.0005, 0.16 * hb}, {0, 0, 0.45 * hb}, "band", kVis);
  // Gable roof: two sloped panels (visual) over a collision wedge approximated by a box.
  TriMesh roof;
  const double a = 0.5 * s;
  roof.vertices = {-a, -a, 0, a, -a, 0, a, a, 0, -a, a, 0, -a, 0, gable, a, 0, gable};
  roof.faces = {0, 2, 1, 0, 3, 2, 0, 1, 5, 0, 5, 4, 3, 4, 5, 3, 5, 2, 0, 4, 3, 1, 2, 5};
  if (SignedVolume(roof) < 0) {
    for (size_t f = 0; f < roof.faces.size(); f += 3)
      std::swap(roof.faces[f + 1], roof.faces[f + 2]);
  }
  w.Mesh("roof", roof);
  GeomSpec g;
  g.type = "mesh";
  g.mesh = "roof";
  g.material = "body";
  g.role = kVis;
  g.pos = {0, 0, hb};
  w.Geom(g);
  w.Box({0.5 * s, 0.25 * s, 0.5 * gable}, {0, 0, hb + 0.5 * gable}, "", kCol);
  w.Box({0.5 * s, 0.5 * fin, 0.5 * fin}, {0, 0, hb + gable + 0.5 * fin}, "body");
  w.Cylinder(0.009, 0.003, {0.012, 0.012, hb + 0.55 * gable}, "cap", kVis, QuatX(0.0));
}
}  // namespace

void BuildCookies(AssetWriter& w) {
  FlatBox(w, {0.083, 0.062, 0.019}, {0.1, 0.2, 0.55, 1}, {0.95, 0.75, 0.2, 1}, {0.85, 0.1, 0.1, 1},
          0.1);
}

void BuildButter(AssetWriter& w) {
  FlatBox(w, {0.076, 0.040, 0.017}, {0.98, 0.85, 0.25, 1}, {0.95, 0.95, 0.9, 1},
          {0.2, 0.45, 0.2, 1}, 0.1);
}

void BuildCreamCheese(AssetWriter& w) {
  FlatBox(w, {0.102, 0.053, 0.022}, {0.82, 0.85, 0.9, 1}, {0.15, 0.3, 0.7, 1},
          {0.95, 0.95, 0.95, 1}, 0.12);
}

void BuildChocolatePudding(AssetWriter& w) {
  FlatBox(w, {0.080, 0.046, 0.027}, {0.35, 0.2, 0.1, 1}, {0.9, 0.8, 0.6, 1}, {0.7, 0.1, 0.15, 1},
          0.1);
}

void BuildAlphabetSoup(AssetWriter& w) {
  Can(w, 0.031, 0.076, {0.8, 0.05, 0.05, 1}, {0.95, 0.95, 0.92, 1}, 0.5, 0.2);
}

void BuildTomatoSauce(AssetWriter& w) {
  Can(w, 0.031, 0.076, {0.2, 0.5, 0.15, 1}, {0.95, 0.4, 0.05, 1}, 0.78, 0.2);
}

void BuildBbqSauce(AssetWriter& w) {
  Bottle(w, 0.029, 0.047, 0.130, {0.3, 0.1, 0.04, 1}, {0.95, 0.65, 0.15, 1}, {0.1, 0.1, 0.1, 1},
         0.15);
}

void BuildKetchup(AssetWriter& w) {
  Bottle(w, 0.037, 0.056, 0.146, {0.82, 0.06, 0.04, 1}, {0.95, 0.95, 0.9, 1}, {0.95, 0.95, 0.95, 1},
         0.15);
}

void BuildSaladDressing(AssetWriter& w) {
  Bottle(w, 0.036, 0.053, 0.146, {0.93, 0.88, 0.62, 1}, {0.25, 0.55, 0.2, 1}, {0.2, 0.5, 0.15, 1},
         0.15);
}

void BuildMilk(AssetWriter& w) {
  Carton(w, 0.053, 0.131, {0.97, 0.97, 0.97, 1}, {0.15, 0.35, 0.8, 1}, {0.15, 0.35, 0.8, 1}, 0.2);
}

void BuildOrangeJuice(AssetWriter& w) {
  Carton(w, 0.053, 0.131, {1.0, 0.6, 0.1, 1}, {0.2, 0.6, 0.15, 1}, {0.2, 0.6, 0.15, 1}, 0.2);
}

void BuildWineBottle(AssetWriter& w) {
  // 4.3 cm diameter, 15.8 cm tall dark green glass with a cream label and red capsule.
  w.Material("glass", {0.08, 0.28, 0.12, 1}, 0.9, 0.9, 0.15);
  w.Material("label", {0.93, 0.88, 0.75, 1}, 0.2, 0.2);
  w.Material("capsule", {0.55, 0.05, 0.1, 1}, 0.6, 0.6);
  w.Inertial({0, 0, 0.055}, 0.35, {0.0007, 0.0007, 0.00008});
  w.LatheVisual("mesh",
                {{0, 0.002},
                 {0.019, 0},
                 {0.0215, 0.004},
                 {0.0215, 0.1},
                 {0.017, 0.114},
                 {0.0095, 0.125},
                 {0.0085, 0.152},
                 {0.0095, 0.154},
                 {0.0095, 0.158},
                 {0, 0.158}},
                "glass", 32);
  w.LatheVisual("label_mesh", {{0.0219, 0.03}, {0.0219, 0.08}, {0.021, 0.08}, {0.021, 0.03}},
                "label", 32);
  w.LatheVisual("capsule_mesh", {{0.0092, 0.135}, {0.0099, 0.1585}, {0, 0.1585}, {0, 0.135}},
                "capsule", 24);
  w.Cylinder(0.0215, 0.05, {0, 0, 0.05}, "", kCol);
  w.Cylinder(0.016, 0.011, {0, 0, 0.111}, "", kCol);
  w.Cylinder(0.009, 0.018, {0, 0, 0.14}, "", kCol);
}

void BuildBlackBook(AssetWriter& w) {
  // 2.9 cm thick (x) x 11.0 cm (y) x 13.4 cm tall, standing upright; cream page edges at +y.
  const Vec3 e{0.029, 0.110, 0.134};
  w.Material("cover", {0.04, 0.04, 0.045, 1}, 0.3, 0.3);
  w.Material("pages", {0.93, 0.9, 0.8, 1}, 0.1, 0.1);
  w.Material("title", {0.85, 0.7, 0.2, 1}, 0.4, 0.4);
  w.BoxInertial({0, 0, 0.5 * e[2]}, 0.25, e);
  w.Box({0.5 * e[0], 0.5 * e[1], 0.5 * e[2]}, {0, 0, 0.5 * e[2]}, "cover");
  w.Box({0.5 * e[0] - 0.002, 0.0008, 0.5 * e[2] - 0.003}, {0, 0.5 * e[1] - 0.0002, 0.5 * e[2]},
        "pages", kVis);
  w.Box({0.5 * e[0] - 0.004, 0.0006, 0.012}, {0, -0.5 * e[1] - 0.0001, 0.09}, "title", kVis);
}

}  // namespace foresight::sim::assets
