#include "sim/assets/lathe.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace foresight::sim::assets {
namespace {

TEST(Lathe, ClosedCylinderHasCylinderVolume) {
  // Rectangle profile from the axis: a solid cylinder r=0.05, h=0.1.
  const TriMesh m = Lathe({{0, 0}, {0.05, 0}, {0.05, 0.1}, {0, 0.1}}, 64);
  const double exact = M_PI * 0.05 * 0.05 * 0.1;
  EXPECT_NEAR(SignedVolume(m), exact, 0.01 * exact);
  // Two poles + 2 rings of 64.
  EXPECT_EQ(m.vertices.size(), 3u * (2 + 2 * 64));
  for (int f : m.faces) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, static_cast<int>(m.vertices.size() / 3));
  }
}

TEST(Lathe, OrientsOutwardWhicheverWayTheProfileRuns) {
  const TriMesh a = Lathe({{0, 0}, {0.05, 0}, {0.05, 0.1}, {0, 0.1}}, 16);
  const TriMesh b = Lathe({{0, 0.1}, {0.05, 0.1}, {0.05, 0}, {0, 0}}, 16);
  EXPECT_GT(SignedVolume(a), 0);
  EXPECT_NEAR(SignedVolume(a), SignedVolume(b), 1e-12);
}

TEST(Lathe, ShellVolumeAndEllipticScale) {
  // Tube between r 0.04 and 0.05, height 0.1 (no poles).
  const TriMesh tube = Lathe({{0.04, 0}, {0.05, 0}, {0.05, 0.1}, {0.04, 0.1}}, 128);
  const double exact = M_PI * (0.05 * 0.05 - 0.04 * 0.04) * 0.1;
  EXPECT_NEAR(SignedVolume(tube), exact, 0.01 * exact);
  const TriMesh squashed = Lathe({{0.04, 0}, {0.05, 0}, {0.05, 0.1}, {0.04, 0.1}}, 128, 0.5);
  EXPECT_NEAR(SignedVolume(squashed), 0.5 * SignedVolume(tube), 1e-9);
}

TEST(Lathe, RejectsBadProfiles) {
  EXPECT_THROW(Lathe({{0, 0}, {0.05, 0}}, 16), Error);
  EXPECT_THROW(Lathe({{0, 0}, {-0.05, 0}, {0, 0.1}}, 16), Error);
  EXPECT_THROW(Lathe({{0, 0}, {0.05, 0}, {0, 0.1}}, 2), Error);
  EXPECT_THROW(Lathe({{0, 0}, {0, 0.05}, {0, 0.1}}, 16), Error);  // all on the axis
}

TEST(Lathe, MeshElementIsInlineMjcf) {
  const std::string xml = MeshElement("a/b", Lathe({{0, 0}, {0.05, 0}, {0, 0.1}}, 3));
  EXPECT_EQ(xml.rfind("<mesh name=\"a/b\" vertex=\"", 0), 0u) << xml;
  EXPECT_NE(xml.find("face=\""), std::string::npos);
}

}  // namespace
}  // namespace foresight::sim::assets
