// Builders for every asset category (internal to foresight_assets). Each one writes the contents
// of the already-opened root body (the freejoint, if any, is written by BuildAsset), plus any
// assets, child bodies and contact exclusions, in the object's local frame: origin at the bottom
// centre, z up.
#ifndef FORESIGHT_SIM_ASSETS_BUILDERS_H_
#define FORESIGHT_SIM_ASSETS_BUILDERS_H_

#include <cmath>

#include "sim/assets/mjcf_writer.h"

namespace foresight::sim::assets {

// containers.cc
void BuildAkitaBlackBowl(AssetWriter& w);
void BuildPlate(AssetWriter& w);
void BuildRamekin(AssetWriter& w);
void BuildPorcelainMug(AssetWriter& w);
void BuildRedCoffeeMug(AssetWriter& w);
void BuildWhiteYellowMug(AssetWriter& w);
void BuildBasket(AssetWriter& w);
void BuildFrypan(AssetWriter& w);
void BuildMokaPot(AssetWriter& w);

// groceries.cc
void BuildCookies(AssetWriter& w);
void BuildButter(AssetWriter& w);
void BuildCreamCheese(AssetWriter& w);
void BuildChocolatePudding(AssetWriter& w);
void BuildAlphabetSoup(AssetWriter& w);
void BuildTomatoSauce(AssetWriter& w);
void BuildBbqSauce(AssetWriter& w);
void BuildKetchup(AssetWriter& w);
void BuildSaladDressing(AssetWriter& w);
void BuildMilk(AssetWriter& w);
void BuildOrangeJuice(AssetWriter& w);
void BuildWineBottle(AssetWriter& w);
void BuildBlackBook(AssetWriter& w);

// cabinet.cc
void BuildWoodenCabinet(AssetWriter& w);
void BuildWhiteCabinet(AssetWriter& w);
// stove.cc
void BuildFlatStove(AssetWriter& w);
// microwave.cc
void BuildMicrowave(AssetWriter& w);
// racks.cc
void BuildWineRack(AssetWriter& w);
void BuildDeskCaddy(AssetWriter& w);

}  // namespace foresight::sim::assets

#endif  // FORESIGHT_SIM_ASSETS_BUILDERS_H_
