// The overlay's single-primitive shapes: straight strokes as wide lines and
// circle markers as rings with analytic coverage (see overlay.hpp for why a
// tile-binning rasteriser wants few, compact primitives).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/overlay.hpp"

namespace ts::gfx {
namespace {
// A ring whose hole (inner edge of its AA ramp) is at least this radius is drawn as an
// annulus strip; a smaller hole leaves no whole 4x4 block uncovered, so one square is cheaper.
constexpr double kRingHoleMinPx = 8.0;
// Outer chord length of the annulus strip (px): few triangles, each inside a 16x16 block or two.
constexpr double kRingChordPx = 16.0;
constexpr int kRingMinSides = 8;
constexpr int kRingMaxSides = 256;
}  // namespace

OverlayBatch& Overlay::batchFor(OverlayPrimitive primitive, float lineWidthPx) {
  const bool lines = primitive == OverlayPrimitive::Lines;
  if (batches_.empty() || batches_.back().depthTest != depthTest_ || batches_.back().primitive != primitive ||
      (lines && batches_.back().lineWidthPx != lineWidthPx)) {
    const auto first = static_cast<std::uint32_t>(lines ? lineVertices_.size() : vertices_.size());
    batches_.push_back({first, 0, depthTest_, primitive, lines ? lineWidthPx : 0.0f});
  }
  return batches_.back();
}

void Overlay::segment(const P& a, const P& b, float halfWidth, const glm::vec4& color) {
  glm::dvec2 d = b.px - a.px;
  const double len = glm::length(d);
  d = len > 1e-9 ? d / len : glm::dvec2(1.0, 0.0);
  const glm::dvec2 n(-d.y, d.x);
  // Square caps (half length + half width) and a one-pixel AA ramp centred on each edge
  // (coverage hw - |d| + 0.5): the line ends where coverage reaches 0, half a pixel out,
  // and is as wide.
  const double hw = halfWidth, ext = hw + kAaReachPx;
  const glm::dvec2 centre = 0.5 * (a.px + b.px);
  const glm::vec4 frame{glm::vec2(centre), glm::vec2(n)};
  const glm::vec2 extent(static_cast<float>(hw), static_cast<float>(0.5 * len + hw));
  OverlayBatch& batch = batchFor(OverlayPrimitive::Lines, 2.0f * (halfWidth + kAaReachPx));
  lineVertices_.push_back(
      {glm::vec3(glm::vec2(a.px - d * ext), static_cast<float>(a.depth)), color, frame, extent});
  lineVertices_.push_back(
      {glm::vec3(glm::vec2(b.px + d * ext), static_cast<float>(b.depth)), color, frame, extent});
  batch.vertexCount += 2;
}

void Overlay::ring(const P& centre, double radius, float halfWidth, const glm::vec4& color) {
  const double reach = halfWidth + kAaReachPx;
  const double outer = radius + reach, inner = radius - reach;
  const auto z = static_cast<float>(centre.depth);
  const glm::vec4 shape(0.0f, 0.0f, static_cast<float>(radius), halfWidth);
  OverlayBatch& batch = batchFor(OverlayPrimitive::Rings);
  // Each vertex carries its offset from the centre; the shader's coverage is
  // clamp(hw - |length(offset) - radius| + 0.5), exact for any enclosing polygon.
  auto emit = [&](const glm::dvec2& offset) {
    glm::vec4 e = shape;
    e.x = static_cast<float>(offset.x);
    e.y = static_cast<float>(offset.y);
    vertices_.push_back({glm::vec3(glm::vec2(centre.px + offset), z), color, e});
  };
  if (inner < kRingHoleMinPx) {
    const glm::dvec2 c00(-outer, -outer), c10(outer, -outer), c11(outer, outer), c01(-outer, outer);
    for (const auto& o : {c00, c10, c11, c00, c11, c01}) emit(o);
    batch.vertexCount += 6;
    return;
  }
  // Annulus strip: outer vertices on the circumscribed polygon of the outer circle, inner
  // vertices on the inner circle (their chords lie inside it), so the strip holds every
  // pixel of non-zero coverage.
  const int sides = std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi * outer / kRingChordPx)),
                               kRingMinSides, kRingMaxSides);
  const double outerVertex = outer / std::cos(std::numbers::pi / sides);
  for (int i = 0; i < sides; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / sides, a1 = 2.0 * std::numbers::pi * (i + 1) / sides;
    const glm::dvec2 u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
    const glm::dvec2 i0 = inner * u0, i1 = inner * u1, o0 = outerVertex * u0, o1 = outerVertex * u1;
    for (const auto& o : {i0, i1, o1, i0, o1, o0}) emit(o);
  }
  batch.vertexCount += static_cast<std::uint32_t>(sides) * 6;
}

}  // namespace ts::gfx
