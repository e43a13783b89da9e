#pragma once
// The vector overlay: anti-aliased lines and polylines (width in px), filled
// polygons with alpha, markers, arcs and annular sectors, each given in pixel
// coordinates or in 3D camera coordinates (perspective-projected, clipped at
// the near plane and optionally depth-tested against meshes). Everything is
// tessellated on the CPU; buffers keep their capacity between frames (clear()
// does not free). Three kinds of primitive, drawn in the order items were added:
// triangles (fills, joined strokes), straight segments as single wide-line
// primitives, and rings (circle markers) whose coverage is the analytic distance
// to the circle. A tile-binning rasteriser (lavapipe) shades every 4x4 block a
// primitive touches: a thin quad's two triangles both touch nearly every block
// along its diagonal, a wide line is one primitive, and a ring of 120 joined
// quads is many more blocks and set-ups than one small polygon.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "engine/camera.hpp"

namespace ts::gfx {

struct OverlayVertex {
  glm::vec3 position;  // px, px, NDC depth (0 for pixel-space items)
  glm::vec4 color;     // straight alpha, 0..1
  // Anti-aliasing coordinates (px): x distance across the stroke from its centre
  // line, y half width, z distance along the stroke from its midpoint, w half length.
  glm::vec4 edge;
};

// A straight stroke with square caps: one line primitive (two vertices) whose
// coverage the fragment shader computes from the pixel's position, so the
// rasterised footprint only has to contain every pixel of non-zero coverage.
struct OverlayLineVertex {
  glm::vec3 position;  // px, px, NDC depth: an end of the stroke's centre line, extended by its caps + AA
  glm::vec4 color;     // straight alpha, 0..1
  // Centre c of the stroke (x, y) and its unit normal n (z, w): for a pixel p (px),
  // across = n·(p - c), along = (n.y, -n.x)·(p - c).
  glm::vec4 frame;
  glm::vec2 extent;  // half width, half length including the caps (px)
};

// Half a pixel of anti-aliasing ramp beyond a stroke's edge: coverage clamp(hw - |d| + 0.5)
// is zero there, so primitives end at half width + kAaReachPx.
inline constexpr float kAaReachPx = 0.5f;

enum class OverlayPrimitive {
  Triangles,  // OverlayVertex triangles, edge = across/along coordinates
  Lines,      // OverlayLineVertex pairs, drawn lineWidthPx wide
  Rings,      // OverlayVertex triangles, edge = offset from the centre (x, y), radius, half width
};

struct OverlayBatch {
  std::uint32_t firstVertex = 0;  // into vertices() or, for Lines, lineVertices()
  std::uint32_t vertexCount = 0;
  bool depthTest = false;
  OverlayPrimitive primitive = OverlayPrimitive::Triangles;
  float lineWidthPx = 0.0f;  // Lines: the rasterised width, 2 * (half width + kAaReachPx)
};

struct TextItem {
  std::string text;      // UTF-8
  glm::vec2 baseline{};  // px, start of the baseline
  float sizePx = 16.0f;
  glm::vec4 color{1.0f};
};

enum class MarkerShape { Plus, Cross, Circle };

class Overlay {
 public:
  // The camera projects camera-space items; set it before adding them.
  void setCamera(const Intrinsics& camera) { camera_ = camera; }
  void clear();

  // Pixel space.
  void polyline(std::span<const glm::dvec2> points, bool closed, float widthPx, const glm::vec4& color);
  void polygon(std::span<const glm::dvec2> points, const glm::vec4& color);
  void marker(const glm::dvec2& at, MarkerShape shape, float sizePx, float widthPx, const glm::vec4& color);
  // Angles in degrees, 0 = +x (right), 90 = +y (down): clockwise on screen.
  void arc(const glm::dvec2& centre, double radius, double startDeg, double endDeg, float widthPx,
           const glm::vec4& color);
  void sector(const glm::dvec2& centre, double innerRadius, double outerRadius, double startDeg,
              double endDeg, const glm::vec4& color);
  void text(const std::string& utf8, const glm::vec2& baseline, float sizePx, const glm::vec4& color);

  // Camera space (mm); clipped at the near plane.
  void polyline3D(std::span<const glm::dvec3> points, bool closed, float widthPx, const glm::vec4& color,
                  bool depthTest);
  void polygon3D(std::span<const glm::dvec3> points, const glm::vec4& color, bool depthTest);
  void marker3D(const glm::dvec3& at, MarkerShape shape, float sizePx, float widthPx, const glm::vec4& color,
                bool depthTest);

  const std::vector<OverlayVertex>& vertices() const { return vertices_; }
  const std::vector<OverlayLineVertex>& lineVertices() const { return lineVertices_; }
  const std::vector<OverlayBatch>& batches() const { return batches_; }
  const std::vector<TextItem>& texts() const { return texts_; }

 private:
  struct P {  // projected point: pixel position and NDC depth
    glm::dvec2 px;
    double depth;
  };
  void beginItem(bool depthTest);
  // The current batch, or a new one when the primitive kind or line width changes.
  OverlayBatch& batchFor(OverlayPrimitive primitive, float lineWidthPx = 0.0f);
  void segment(const P& a, const P& b, float halfWidth, const glm::vec4& color);
  void ring(const P& centre, double radius, float halfWidth, const glm::vec4& color);
  void strokePath(const std::vector<P>& pts, bool closed, float widthPx, const glm::vec4& color);
  void fillPath(const std::vector<P>& pts, const glm::vec4& color);
  void markerAt(const P& at, MarkerShape shape, float sizePx, float widthPx, const glm::vec4& color);
  P project(const glm::dvec3& p) const;

  Intrinsics camera_;
  std::vector<OverlayVertex> vertices_;
  std::vector<OverlayLineVertex> lineVertices_;
  std::vector<OverlayBatch> batches_;
  bool depthTest_ = false;  // of the item being added
  std::vector<TextItem> texts_;
  struct Join {
    bool ok = false;
    glm::dvec2 offset{0.0};  // from the vertex to the left/right miter corner (px)
  };
  std::vector<P> scratch_, path_;
  std::vector<Join> joins_;
  std::vector<glm::dvec3> clip_;
  std::vector<std::uint32_t> ear_;
};

}  // namespace ts::gfx
