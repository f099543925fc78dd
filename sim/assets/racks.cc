// wine_rack and desk_caddy fixtures.
#include "sim/assets/builders.h"

namespace foresight::sim::assets {

namespace {
constexpr GeomRole kVis = GeomRole::kVisual;
constexpr GeomRole kSolid = GeomRole::kSolid;
}  // namespace

void BuildWineRack(AssetWriter& w) {
  // 26.9 x 25.4 x 33 cm wooden stand. The bottle stands in a cup whose floor is the centre of
  // top_region (spec: half-size (0.101, 0.022, 0.0025) at (0, -0.080, 0.217), tilted about -62
  // deg about x). Standing the bottle upright there puts its root origin at the site centre,
  // which passes LIBERO's On test whether the site rotation or its transpose is applied, and is
  // far easier to reach for a gripper than a sloped cradle. Sloped bars carry the rack look.
  w.Material("wood", {0.45, 0.27, 0.14, 1}, 0.2, 0.2);
  w.Material("dark", {0.3, 0.17, 0.08, 1}, 0.2, 0.2);
  const double hx = 0.1345, hy = 0.127, cup_y = -0.080, shelf_z = 0.217;
  w.Box({hx, hy, 0.0075}, {0, 0, 0.0075}, "wood");  // base board
  for (double x : {-0.12, 0.12}) {                  // side frames: front and back posts
    w.Box({0.012, 0.012, 0.1575}, {x, cup_y, 0.1725}, "wood");
    w.Box({0.012, 0.012, 0.1575}, {x, 0.105, 0.1725}, "wood");
    w.Box({0.012, 0.105, 0.01}, {x, 0.0125, 0.32}, "wood");
  }
  // Shelf carrying the cup, and the sloped cradle bars behind it.
  w.Box({0.108, 0.04, 0.006}, {0, cup_y, shelf_z - 0.006}, "wood");
  // Funnel cup (inner radius 2.6 cm at the floor around the 2.15 cm bottle, 3.8 cm at the top)
  // that centres a bottle lowered roughly above it, and an upper collar limiting its lean.
  w.OpenBody("holder", {0, cup_y, 0});
  w.CollisionRing(10, {0.030, shelf_z}, {0.042, shelf_z + 0.035}, 0.004, 0.0, kSolid, "dark");
  w.CollisionRing(8, {0.040, 0.295}, {0.040, 0.31}, 0.004, 0.0, kSolid, "dark");
  for (double x : {-0.078, 0.078}) w.Box({0.032, 0.008, 0.006}, {x, 0, 0.3025}, "dark");
  w.CloseBody();
  const Quat slope = QuatX(-62.0 * M_PI / 180.0);
  for (double z : {0.09, 0.16}) {
    w.Box({0.108, 0.09, 0.006}, {0, 0.03, z}, "dark", kSolid, QuatX(-0.49));
  }
  w.RegionSite("top_region", {0.101, 0.022, 0.0025}, {0, cup_y, shelf_z}, slope);
}

void BuildDeskCaddy(AssetWriter& w) {
  // 15.1 x 43.4 x 16.7 cm organiser: left/right bins at the ends, the middle split into a
  // front (-x, low) and a back (+x, tall, raised floor) compartment. Regions from spec 1.5.
  w.Material("body", {0.62, 0.45, 0.3, 1}, 0.2, 0.2);
  w.Material("inner", {0.5, 0.35, 0.22, 1}, 0.2, 0.2);
  const double hx = 0.0755, hy = 0.217, t = 0.003;
  w.Box({hx, hy, t}, {0, 0, t}, "body");                                            // base
  w.Box({t, hy, 0.05}, {-hx + t, 0, 0.056}, "body");                                // front wall
  w.Box({t, hy, 0.0805}, {hx - t, 0, 0.0865}, "body");                              // back wall
  for (double y : {-hy + t, hy - t}) w.Box({hx, t, 0.067}, {0, y, 0.073}, "body");  // ends
  for (double y : {-0.080, 0.080}) w.Box({hx - 2 * t, t, 0.067}, {0, y, 0.073}, "inner");
  w.Box({t, 0.077, 0.0805}, {0.003, 0, 0.0865}, "inner");     // middle divider
  w.Box({0.033, 0.077, 0.010}, {0.0375, 0, 0.016}, "inner");  // raised floor
  w.RegionSite("right_contain_region", {0.062, 0.062, 0.060}, {0, -0.143, 0.066});
  w.RegionSite("left_contain_region", {0.062, 0.062, 0.060}, {0, 0.146, 0.066});
  w.RegionSite("back_contain_region", {0.028, 0.062, 0.060}, {0.034, -0.001, 0.086});
  w.RegionSite("front_contain_region", {0.028, 0.036, 0.062}, {-0.031, -0.001, 0.041});
}

}  // namespace foresight::sim::assets
