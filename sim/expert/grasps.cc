#include "sim/expert/grasps.h"

#include <cmath>
#include <map>

#include "core/error.h"

namespace foresight::sim::expert {

// Fingertip heights come from tests/assets/asset_grasp_test.cc; the grip site sits 1.1 cm
// above the fingertips.
GraspSpec GraspFor(const std::string& category) {
  static const std::map<std::string, GraspSpec> kGrasps = {
      {"alphabet_soup", {{0, 0, 0.045}, 0, true, 0}},
      {"tomato_sauce", {{0, 0, 0.045}, 0, true, 0}},
      {"cream_cheese", {{0, 0, 0.014}, 0, false, 0}},
      {"butter", {{0, 0, 0.013}, 0, false, 0}},
      {"chocolate_pudding", {{0, 0, 0.016}, 0, false, 0}},
      {"cookies", {{0, 0, 0.014}, 0, false, 0}},
      {"milk", {{0, 0, 0.094}, 0, false, 0}},
      {"orange_juice", {{0, 0, 0.094}, 0, false, 0}},
      {"ketchup", {{0, 0, 0.09}, M_PI / 2, false, 0}},
      {"salad_dressing", {{0, 0, 0.09}, M_PI / 2, false, 0}},
      {"bbq_sauce", {{0, 0, 0.08}, M_PI / 2, false, 0}},
      {"wine_bottle", {{0, 0, 0.134}, 0, true, 0}},
      {"black_book", {{0, 0, 0.10}, M_PI / 2, false, 0}},
      {"akita_black_bowl", {{0, 0, 0.036}, 0, true, 0.047}},
      {"glazed_rim_porcelain_ramekin", {{0, 0, 0.032}, 0, true, 0.042}},
      {"porcelain_mug", {{-0.045, 0, 0.08}, M_PI / 2, false, 0}},
      {"white_yellow_mug", {{-0.051, 0, 0.08}, M_PI / 2, false, 0}},
      {"red_coffee_mug", {{-0.044, 0, 0.10}, M_PI / 2, false, 0}},
      {"moka_pot", {{0, 0, 0.115}, 0, false, 0}},
  };
  auto it = kGrasps.find(category);
  FS_CHECK(it != kGrasps.end(), "scripted expert: no grasp for category '", category, "'");
  return it->second;
}

double MaxGraspSkew(const std::string& category) {
  // Box footprints (sim/assets/groceries.cc): cream cheese 10.2 x 5.3 cm, cookies 8.3 x 6.2,
  // pudding 8.0 x 4.6, butter 7.6 x 4.0; cartons 5.3 square; bottles round.
  static const std::map<std::string, double> kMaxSkew = {
      {"butter", 0.45}, {"cream_cheese", 0.15},  {"chocolate_pudding", 0.3},
      {"cookies", 0.1}, {"milk", 0.6},           {"orange_juice", 0.6},
      {"ketchup", 0.6}, {"salad_dressing", 0.6}, {"bbq_sauce", 0.6}};
  const auto it = kMaxSkew.find(category);
  return it == kMaxSkew.end() ? 0.0 : it->second;
}

double MaxGraspShift(const std::string& category) {
  // Half the long side less 2 cm: cream cheese 10.2 cm, butter 7.6, pudding 8.0.
  static const std::map<std::string, double> kMaxShift = {
      {"cream_cheese", 0.03}, {"butter", 0.018}, {"chocolate_pudding", 0.02}};
  const auto it = kMaxShift.find(category);
  return it == kMaxShift.end() ? 0.0 : it->second;
}

}  // namespace foresight::sim::expert
