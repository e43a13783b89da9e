#include <gtest/gtest.h>

#include <cmath>

#include "engine/overlay.hpp"

namespace {

using ts::gfx::Overlay;

// Area covered by the interior triangles (edge.y huge) of the overlay's vertices.
double interiorArea(const Overlay& o) {
  double area = 0.0;
  const auto& v = o.vertices();
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    if (v[i].edge.y < 1000.0f || v[i].edge.x != 0.0f || v[i + 1].edge.y < 1000.0f) continue;
    const glm::vec2 a(v[i].position), b(v[i + 1].position), c(v[i + 2].position);
    area += 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  }
  return area;
}

TEST(Overlay, ConcavePolygonIsTriangulatedExactly) {
  Overlay o;
  // An L shape (area 3 * 100 px²) in both windings.
  const std::vector<glm::dvec2> l{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  o.polygon(l, glm::vec4(1));
  EXPECT_NEAR(interiorArea(o), 300.0, 1e-6);
  o.clear();
  std::vector<glm::dvec2> rev(l.rbegin(), l.rend());
  o.polygon(rev, glm::vec4(1));
  EXPECT_NEAR(interiorArea(o), 300.0, 1e-6);
}

TEST(Overlay, SectorCoversTheAnnulusArea) {
  Overlay o;
  o.sector({100, 100}, 20, 40, 0, 90, glm::vec4(1));
  const double exact = 0.25 * M_PI * (40.0 * 40.0 - 20.0 * 20.0);
  EXPECT_NEAR(interiorArea(o), exact, exact * 0.002);
}

TEST(Overlay, CameraSpaceLineIsClippedAtTheNearPlane) {
  Overlay o;
  ts::gfx::Intrinsics k;
  k.nearMm = 5.0;
  o.setCamera(k);
  const std::vector<glm::dvec3> pts{{0, 0, -10}, {10, 0, 50}};
  o.polyline3D(pts, false, 2.0f, glm::vec4(1), false);
  ASSERT_FALSE(o.lineVertices().empty());
  for (const auto& v : o.lineVertices()) {
    EXPECT_TRUE(std::isfinite(v.position.x));
    EXPECT_GE(v.position.z, -1e-4f);  // NDC depth at or beyond the near plane
  }
  o.clear();
  const std::vector<glm::dvec3> behind{{0, 0, -10}, {10, 0, -50}};
  o.polyline3D(behind, false, 2.0f, glm::vec4(1), true);
  EXPECT_TRUE(o.lineVertices().empty());
  EXPECT_TRUE(o.vertices().empty());
}

TEST(Overlay, BatchesFollowDepthTestChanges) {
  Overlay o;
  ts::gfx::Intrinsics k;
  o.setCamera(k);
  const std::vector<glm::dvec2> p{{0, 0}, {10, 10}};
  o.polyline(p, false, 1, glm::vec4(1));
  o.marker3D({0, 0, 100}, ts::gfx::MarkerShape::Plus, 5, 1, glm::vec4(1), true);
  o.polyline(p, false, 1, glm::vec4(1));
  ASSERT_EQ(o.batches().size(), 3u);
  EXPECT_FALSE(o.batches()[0].depthTest);
  EXPECT_TRUE(o.batches()[1].depthTest);
  EXPECT_EQ(o.batches()[2].firstVertex, o.batches()[0].vertexCount + o.batches()[1].vertexCount);
}

}  // namespace
