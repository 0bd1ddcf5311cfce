#include "render/solids/unit_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace kinviz::render {
namespace {

float chordError(float radius_px, int segments) {
  return radius_px * (1.0f - std::cos(std::numbers::pi_v<float> / float(segments)));
}

TEST(RoundDetail, PicksTheCoarsestLevelWithinTheTolerance) {
  for (float r = 0.5f; r < 3000.0f; r *= 1.1f) {
    const int k = roundDetail(r);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, int(kRoundSegments.size()));
    if (k + 1 < int(kRoundSegments.size())) {
      EXPECT_LE(chordError(r, kRoundSegments[std::size_t(k)]), 0.2f) << "radius " << r;
    }
    if (k > 0) {
      EXPECT_GT(chordError(r, kRoundSegments[std::size_t(k - 1)]), 0.2f) << "radius " << r;
    }
    EXPECT_LE(k, roundDetail(r * 1.1f));  // never coarser for a larger solid
  }
  // Seen in the examples: a 17-22 px link end needs 24 segments, a 150 px disc 96.
  EXPECT_EQ(kRoundSegments[std::size_t(roundDetail(20.0f))], 24);
  EXPECT_EQ(kRoundSegments[std::size_t(roundDetail(150.0f))], 96);
  EXPECT_EQ(roundDetail(1e6f), int(kRoundSegments.size()) - 1);
  EXPECT_EQ(roundDetail(std::numeric_limits<float>::quiet_NaN()), int(kRoundSegments.size()) - 1);
  EXPECT_LT(roundDetail(20.0f, 1.0f), roundDetail(20.0f, 0.1f));
}

TEST(UnitMeshes, RoundMeshesHaveTheirSegmentsAndUnitRadius) {
  for (const int n : kRoundSegments) {
    const UnitMesh cylinder = unitCylinder(n), sphere = unitSphere(n / 2, n), cone = unitCone(n);
    EXPECT_EQ(cylinder.indices.size(), std::size_t(3 * (2 * n + 2 * n)))
        << n << " segments: side quads and two fan caps";
    EXPECT_EQ(sphere.indices.size(), std::size_t(3 * 2 * n * (n / 2)));
    for (const MeshVertex& v : sphere.vertices) {
      EXPECT_NEAR(std::hypot(v.position[0], v.position[1], v.position[2]), 1.0f, 1e-5f);
    }
    for (const MeshVertex& v : cylinder.vertices) {
      const float r = std::hypot(v.position[0], v.position[1]);
      EXPECT_TRUE(std::abs(r - 1.0f) < 1e-5f || r == 0.0f) << r;  // rim, or a cap's centre
      EXPECT_NEAR(std::abs(v.position[2]), 0.5f, 1e-6f);
    }
    EXPECT_FALSE(cone.indices.empty());
  }
}

}  // namespace
}  // namespace kinviz::render
