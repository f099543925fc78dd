#include "sim/assets/asset_library.h"

#include <cmath>
#include <functional>

#include "core/error.h"
#include "sim/assets/builders.h"

namespace foresight::sim {

namespace {

using assets::AssetWriter;

struct Row {
  AssetInfo info;
  void (*build)(AssetWriter&);
};

// One row per category. Sizes follow libero-spec.md section 1.6 (full extents); the radius
// encloses the footprint about the origin (handles included), heights are the top above the
// origin. Regions are the site-backed regions of section 1.5.
const std::vector<Row>& Registry() {
  static const std::vector<Row> rows = {
      // Containers and tableware.
      {{"akita_black_bowl", false, 0.0565, 0.051, 0, {}}, assets::BuildAkitaBlackBowl},
      {{"plate", false, 0.069, 0.019, 0, {}}, assets::BuildPlate},
      {{"glazed_rim_porcelain_ramekin", false, 0.047, 0.042, 0, {}}, assets::BuildRamekin},
      {{"porcelain_mug", false, 0.081, 0.106, 0, {}}, assets::BuildPorcelainMug},
      {{"red_coffee_mug", false, 0.080, 0.125, 0, {}}, assets::BuildRedCoffeeMug},
      {{"white_yellow_mug", false, 0.089, 0.103, 0, {}}, assets::BuildWhiteYellowMug},
      {{"basket", false, 0.119, 0.141, 0, {"contain_region"}}, assets::BuildBasket},
      {{"chefmate_8_frypan", false, 0.254, 0.058, 0, {}}, assets::BuildFrypan},
      {{"moka_pot", false, 0.082, 0.152, 0, {}}, assets::BuildMokaPot},
      // Groceries (HOPE-like boxes, cans, bottles, cartons) and other small items.
      {{"cookies", false, 0.052, 0.019, 0, {}}, assets::BuildCookies},
      {{"butter", false, 0.043, 0.017, 0, {}}, assets::BuildButter},
      {{"cream_cheese", false, 0.058, 0.022, 0, {}}, assets::BuildCreamCheese},
      {{"chocolate_pudding", false, 0.047, 0.027, 0, {}}, assets::BuildChocolatePudding},
      {{"alphabet_soup", false, 0.031, 0.076, 0, {}}, assets::BuildAlphabetSoup},
      {{"tomato_sauce", false, 0.031, 0.076, 0, {}}, assets::BuildTomatoSauce},
      {{"bbq_sauce", false, 0.028, 0.130, 0, {}}, assets::BuildBbqSauce},
      {{"ketchup", false, 0.034, 0.146, 0, {}}, assets::BuildKetchup},
      {{"salad_dressing", false, 0.032, 0.146, 0, {}}, assets::BuildSaladDressing},
      {{"milk", false, 0.038, 0.131, 0, {}}, assets::BuildMilk},
      {{"orange_juice", false, 0.038, 0.131, 0, {}}, assets::BuildOrangeJuice},
      {{"wine_bottle", false, 0.0215, 0.158, 0, {}}, assets::BuildWineBottle},
      {{"black_book", false, 0.058, 0.134, 0, {}}, assets::BuildBlackBook},
      // Fixtures.
      {{"wooden_cabinet",
        true,
        0.17,
        0.2205,
        0,
        {"top_side", "top_region", "middle_region", "bottom_region"}},
       assets::BuildWoodenCabinet},
      {{"white_cabinet",
        true,
        0.17,
        0.2205,
        0,
        {"top_side", "top_region", "middle_region", "bottom_region"}},
       assets::BuildWhiteCabinet},
      {{"flat_stove", true, 0.258, 0.07, 0, {"cook_region"}}, assets::BuildFlatStove},
      {{"microwave", true, 0.21, 0.202, 0, {"heating_region", "top_side"}}, assets::BuildMicrowave},
      {{"wine_rack", true, 0.185, 0.33, 0, {"top_region"}}, assets::BuildWineRack},
      {{"desk_caddy",
        true,
        0.23,
        0.167,
        0,
        {"front_contain_region", "back_contain_region", "left_contain_region",
         "right_contain_region"}},
       assets::BuildDeskCaddy},
  };
  return rows;
}

const Row* FindRow(const std::string& category) {
  for (const Row& row : Registry()) {
    if (row.info.category == category) return &row;
  }
  return nullptr;
}

std::string KnownList() {
  std::string out;
  for (const Row& row : Registry()) out += (out.empty() ? "" : ", ") + row.info.category;
  return out;
}

const Row& GetRow(const std::string& category) {
  const Row* row = FindRow(category);
  FS_CHECK(row != nullptr, "unknown asset category '", category, "'; known: ", KnownList());
  return *row;
}

}  // namespace

bool HasCategory(const std::string& category) { return FindRow(category) != nullptr; }

const AssetInfo& GetAssetInfo(const std::string& category) { return GetRow(category).info; }

std::vector<std::string> AssetCategories() {
  std::vector<std::string> out;
  for (const Row& row : Registry()) out.push_back(row.info.category);
  return out;
}

XmlFragment BuildAsset(const std::string& category, const std::string& instance,
                       const AssetPose& pose) {
  const Row& row = GetRow(category);
  for (double v : pose.pos) {
    FS_CHECK(std::isfinite(v), "asset '", instance, "': non-finite position");
  }
  FS_CHECK(std::isfinite(pose.yaw_rad), "asset '", instance, "': non-finite yaw");
  AssetWriter w(instance, !row.info.fixture);
  w.OpenBody("", {pose.pos[0], pose.pos[1], pose.pos[2]}, assets::QuatZ(pose.yaw_rad));
  if (!row.info.fixture) w.FreeJoint();
  row.build(w);
  w.CloseBody();
  return w.Finish();
}

}  // namespace foresight::sim
