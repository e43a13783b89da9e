#include "engine/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ts::gfx {
namespace {
constexpr double kInteriorHalfWidth = 1.0e4;  // "inside a fill": full coverage
constexpr double kAaReach = kAaReachPx;       // joined strokes' quads end where coverage reaches 0

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool neg = d1 < 0 || d2 < 0 || d3<0, pos = d1> 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

int arcSteps(double startDeg, double endDeg, double radius) {
  const double span = std::abs(endDeg - startDeg);
  // About one segment per 3 degrees, finer for large radii (chord error < 0.1 px).
  const double byError = span * std::numbers::pi / 180.0 /
                         (2.0 * std::acos(std::max(0.0, 1.0 - 0.1 / std::max(radius, 0.2))) + 1e-9);
  return std::clamp(static_cast<int>(std::ceil(std::max(span / 3.0, byError))), 2, 2048);
}
}  // namespace

void Overlay::clear() {
  vertices_.clear();
  lineVertices_.clear();
  batches_.clear();
  texts_.clear();
}

void Overlay::beginItem(bool depthTest) { depthTest_ = depthTest; }

Overlay::P Overlay::project(const glm::dvec3& p) const {
  return {projectToPixel(camera_, p), ndcDepth(camera_, p.z)};
}

void Overlay::strokePath(const std::vector<P>& input, bool closed, float widthPx, const glm::vec4& color) {
  // Drop repeated points: they have no direction.
  path_.clear();
  for (const auto& p : input) {
    if (path_.empty() || glm::length(p.px - path_.back().px) > 1e-6) path_.push_back(p);
  }
  if (closed && path_.size() > 2 && glm::length(path_.front().px - path_.back().px) <= 1e-6) path_.pop_back();
  const float hw = std::max(widthPx, 0.0f) * 0.5f;
  const std::size_t n = path_.size();
  if (n == 0) return;
  if (n == 1 || (n == 2 && !closed)) {
    segment(path_.front(), path_.back(), hw, color);
    return;
  }
  closed = closed && n > 2;
  const double outer = hw + kAaReach, ext = hw + kAaReach, big = kInteriorHalfWidth;
  // Miter joins: neighbouring segments share their corner vertices, so a
  // translucent stroke is blended once at every join. Joins sharper than the
  // miter limit fall back to overlapping square caps.
  joins_.assign(n, Join{});
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i == n - 1)) continue;
    const glm::dvec2 d0 = glm::normalize(path_[i].px - path_[(i + n - 1) % n].px);
    const glm::dvec2 d1 = glm::normalize(path_[(i + 1) % n].px - path_[i].px);
    const glm::dvec2 n0(-d0.y, d0.x), n1(-d1.y, d1.x);
    const glm::dvec2 sum = n0 + n1;
    if (glm::length(sum) < 1e-9) continue;
    const glm::dvec2 m = glm::normalize(sum);
    const double c = glm::dot(m, n0);
    if (c < 0.35) continue;  // miter limit (about 140 degrees of turn)
    joins_[i] = Join{true, m * (outer / c)};
  }
  const std::size_t segs = closed ? n : n - 1;
  OverlayBatch& batch = batchFor(OverlayPrimitive::Triangles);
  for (std::size_t s = 0; s < segs; ++s) {
    const std::size_t ia = s, ib = (s + 1) % n;
    const P& a = path_[ia];
    const P& b = path_[ib];
    const glm::dvec2 dv = b.px - a.px;
    const double len = glm::length(dv);
    const glm::dvec2 d = dv / len, nn(-d.y, d.x);
    const bool ja = joins_[ia].ok, jb = joins_[ib].ok;
    const glm::dvec2 aL = ja ? a.px - joins_[ia].offset : a.px - d * ext - nn * outer;
    const glm::dvec2 aR = ja ? a.px + joins_[ia].offset : a.px - d * ext + nn * outer;
    const glm::dvec2 bL = jb ? b.px - joins_[ib].offset : b.px + d * ext - nn * outer;
    const glm::dvec2 bR = jb ? b.px + joins_[ib].offset : b.px + d * ext + nn * outer;
    // Along-the-stroke coverage: square caps (AA) only at unjoined ends.
    double w = 0.0;
    auto along = [&](const glm::dvec2& p) {
      const double t = glm::dot(p - a.px, d);
      if (!ja && !jb) return t - 0.5 * len;
      if (!ja) return t + hw - big;
      if (!jb) return t - len - hw + big;
      return 0.0;
    };
    w = (!ja && !jb) ? 0.5 * len + hw : big;
    auto v = [&](const glm::dvec2& p, double depth, double side) {
      vertices_.push_back({glm::vec3(glm::vec2(p), static_cast<float>(depth)), color,
                           glm::vec4(static_cast<float>(side * outer), hw, static_cast<float>(along(p)),
                                     static_cast<float>(w))});
    };
    v(aL, a.depth, -1);
    v(bL, b.depth, -1);
    v(bR, b.depth, 1);
    v(aL, a.depth, -1);
    v(bR, b.depth, 1);
    v(aR, a.depth, 1);
    batch.vertexCount += 6;
  }
}

void Overlay::fillPath(const std::vector<P>& pts, const glm::vec4& color) {
  const std::size_t n = pts.size();
  if (n < 3) return;
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = pts[i].px;
    const auto& q = pts[(i + 1) % n].px;
    area += p.x * q.y - q.x * p.y;
  }
  if (std::abs(area) < 1e-12) return;
  OverlayBatch& batch = batchFor(OverlayPrimitive::Triangles);
  const double orient = area > 0 ? 1.0 : -1.0;
  auto emit = [&](const P& p, glm::vec4 edge) {
    vertices_.push_back({glm::vec3(glm::vec2(p.px), static_cast<float>(p.depth)), color, edge});
  };
  const glm::vec4 inside(0.0f, static_cast<float>(kInteriorHalfWidth), 0.0f,
                         static_cast<float>(kInteriorHalfWidth));
  // Ear clipping (handles concave simple polygons); falls back to a fan if degenerate.
  ear_.clear();
  for (std::uint32_t i = 0; i < n; ++i) ear_.push_back(i);
  std::uint32_t emitted = 0;
  while (ear_.size() > 3) {
    bool found = false;
    for (std::size_t i = 0; i < ear_.size(); ++i) {
      const auto ia = ear_[(i + ear_.size() - 1) % ear_.size()], ib = ear_[i],
                 ic = ear_[(i + 1) % ear_.size()];
      const auto &a = pts[ia].px, &b = pts[ib].px, &c = pts[ic].px;
      if (cross(a, b, c) * orient <= 0) continue;
      bool empty = true;
      for (const auto j : ear_) {
        if (j == ia || j == ib || j == ic) continue;
        if (inTriangle(pts[j].px, a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      emit(pts[ia], inside);
      emit(pts[ib], inside);
      emit(pts[ic], inside);
      emitted += 3;
      ear_.erase(ear_.begin() + static_cast<std::ptrdiff_t>(i));
      found = true;
      break;
    }
    if (!found) break;
  }
  for (std::size_t i = 1; i + 1 < ear_.size(); ++i) {
    emit(pts[ear_[0]], inside);
    emit(pts[ear_[i]], inside);
    emit(pts[ear_[i + 1]], inside);
    emitted += 3;
  }
  // Anti-aliased fringe: one pixel outward from every edge, coverage 1 -> 0.
  for (std::size_t i = 0; i < n; ++i) {
    const P& a = pts[i];
    const P& b = pts[(i + 1) % n];
    glm::dvec2 d = b.px - a.px;
    const double len = glm::length(d);
    if (len < 1e-9) continue;
    d /= len;
    const glm::dvec2 out = glm::dvec2(d.y, -d.x) * orient;  // outward for either winding (y down)
    const P a1{a.px + out, a.depth}, b1{b.px + out, b.depth};
    const glm::vec4 e0(0.0f, 0.5f, 0.0f, static_cast<float>(kInteriorHalfWidth)),
        e1(1.0f, 0.5f, 0.0f, static_cast<float>(kInteriorHalfWidth));
    emit(a, e0);
    emit(b, e0);
    emit(b1, e1);
    emit(a, e0);
    emit(b1, e1);
    emit(a1, e1);
    emitted += 6;
  }
  batch.vertexCount += emitted;
}

void Overlay::markerAt(const P& at, MarkerShape shape, float sizePx, float widthPx, const glm::vec4& color) {
  const double h = sizePx * 0.5;
  const float hw = widthPx * 0.5f;
  switch (shape) {
    case MarkerShape::Plus:
      segment({at.px + glm::dvec2(-h, 0), at.depth}, {at.px + glm::dvec2(h, 0), at.depth}, hw, color);
      segment({at.px + glm::dvec2(0, -h), at.depth}, {at.px + glm::dvec2(0, h), at.depth}, hw, color);
      break;
    case MarkerShape::Cross:
      segment({at.px + glm::dvec2(-h, -h), at.depth}, {at.px + glm::dvec2(h, h), at.depth}, hw, color);
      segment({at.px + glm::dvec2(-h, h), at.depth}, {at.px + glm::dvec2(h, -h), at.depth}, hw, color);
      break;
    case MarkerShape::Circle:
      ring(at, h, hw, color);
      break;
  }
}

void Overlay::polyline(std::span<const glm::dvec2> points, bool closed, float widthPx,
                       const glm::vec4& color) {
  beginItem(false);
  scratch_.clear();
  for (const auto& p : points) scratch_.push_back({p, 0.0});
  strokePath(scratch_, closed, widthPx, color);
}

void Overlay::polygon(std::span<const glm::dvec2> points, const glm::vec4& color) {
  beginItem(false);
  scratch_.clear();
  for (const auto& p : points) scratch_.push_back({p, 0.0});
  fillPath(scratch_, color);
}

void Overlay::marker(const glm::dvec2& at, MarkerShape shape, float sizePx, float widthPx,
                     const glm::vec4& color) {
  beginItem(false);
  markerAt({at, 0.0}, shape, sizePx, widthPx, color);
}

void Overlay::arc(const glm::dvec2& centre, double radius, double startDeg, double endDeg, float widthPx,
                  const glm::vec4& color) {
  beginItem(false);
  scratch_.clear();
  const int steps = arcSteps(startDeg, endDeg, radius);
  const bool full = std::abs(endDeg - startDeg) >= 360.0 - 1e-9;
  const int count = full ? steps : steps + 1;
  for (int i = 0; i < count; ++i) {
    const double a = glm::radians(startDeg + (endDeg - startDeg) * i / steps);
    scratch_.push_back({centre + radius * glm::dvec2(std::cos(a), std::sin(a)), 0.0});
  }
  strokePath(scratch_, full, widthPx, color);
}

void Overlay::sector(const glm::dvec2& centre, double innerRadius, double outerRadius, double startDeg,
                     double endDeg, const glm::vec4& color) {
  beginItem(false);
  scratch_.clear();
  const int steps = arcSteps(startDeg, endDeg, outerRadius);
  const bool full = std::abs(endDeg - startDeg) >= 360.0 - 1e-9;
  auto at = [&](double radius, int i) {
    const double a = glm::radians(startDeg + (endDeg - startDeg) * i / steps);
    return P{centre + radius * glm::dvec2(std::cos(a), std::sin(a)), 0.0};
  };
  if (full && innerRadius > 0.0) {
    OverlayBatch& batch = batchFor(OverlayPrimitive::Triangles);
    // A whole ring has no radial edges: a strip between the circles, AA fringes on both circles.
    const glm::vec4 inside(0.0f, static_cast<float>(kInteriorHalfWidth), 0.0f,
                           static_cast<float>(kInteriorHalfWidth));
    const glm::vec4 e0(0.0f, 0.5f, 0.0f, static_cast<float>(kInteriorHalfWidth));
    const glm::vec4 e1(1.0f, 0.5f, 0.0f, static_cast<float>(kInteriorHalfWidth));
    auto emit = [&](const P& p, const glm::vec4& e) {
      vertices_.push_back({glm::vec3(glm::vec2(p.px), 0.0f), color, e});
    };
    auto quad = [&](const P& a0, const P& b0, const P& b1, const P& a1, const glm::vec4& ea,
                    const glm::vec4& eb) {
      emit(a0, ea);
      emit(b0, ea);
      emit(b1, eb);
      emit(a0, ea);
      emit(b1, eb);
      emit(a1, eb);
    };
    for (int i = 0; i < steps; ++i) {
      const P o0 = at(outerRadius, i), o1 = at(outerRadius, i + 1), i0 = at(innerRadius, i),
              i1 = at(innerRadius, i + 1);
      quad(i0, i1, o1, o0, inside, inside);
      quad(o0, o1, at(outerRadius + 1.0, i + 1), at(outerRadius + 1.0, i), e0, e1);
      quad(i0, i1, at(std::max(innerRadius - 1.0, 0.0), i + 1), at(std::max(innerRadius - 1.0, 0.0), i), e0,
           e1);
    }
    batch.vertexCount += static_cast<std::uint32_t>(steps) * 18;
    return;
  }
  for (int i = 0; i <= steps; ++i) {
    if (full && i == steps) break;  // a whole disc: the circle alone
    scratch_.push_back(at(outerRadius, i));
  }
  if (!full) {
    if (innerRadius <= 0.0) {
      scratch_.push_back({centre, 0.0});
    } else {
      for (int i = steps; i >= 0; --i) scratch_.push_back(at(innerRadius, i));
    }
  }
  fillPath(scratch_, color);
}

void Overlay::text(const std::string& utf8, const glm::vec2& baseline, float sizePx, const glm::vec4& color) {
  texts_.push_back({utf8, baseline, sizePx, color});
}

void Overlay::polyline3D(std::span<const glm::dvec3> points, bool closed, float widthPx,
                         const glm::vec4& color, bool depthTest) {
  beginItem(depthTest);
  const double zn = camera_.nearMm * (1.0 + 1e-6);
  const std::size_t n = points.size();
  if (n == 1) {
    if (points[0].z >= zn) markerAt(project(points[0]), MarkerShape::Plus, 0.0f, widthPx, color);
    return;
  }
  const std::size_t segs = closed && n > 2 ? n : n - 1;
  const float hw = widthPx * 0.5f;
  for (std::size_t i = 0; i < segs; ++i) {
    glm::dvec3 a = points[i], b = points[(i + 1) % n];
    if (a.z < zn && b.z < zn) continue;
    if (a.z < zn) a = a + (b - a) * ((zn - a.z) / (b.z - a.z));
    if (b.z < zn) b = b + (a - b) * ((zn - b.z) / (a.z - b.z));
    segment(project(a), project(b), hw, color);
  }
}

void Overlay::polygon3D(std::span<const glm::dvec3> points, const glm::vec4& color, bool depthTest) {
  beginItem(depthTest);
  const double zn = camera_.nearMm * (1.0 + 1e-6);
  clip_.clear();  // Sutherland–Hodgman against z >= near
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = points[i];
    const glm::dvec3& b = points[(i + 1) % n];
    const bool ain = a.z >= zn, bin = b.z >= zn;
    if (ain) clip_.push_back(a);
    if (ain != bin) clip_.push_back(a + (b - a) * ((zn - a.z) / (b.z - a.z)));
  }
  scratch_.clear();
  for (const auto& p : clip_) scratch_.push_back(project(p));
  fillPath(scratch_, color);
}

void Overlay::marker3D(const glm::dvec3& at, MarkerShape shape, float sizePx, float widthPx,
                       const glm::vec4& color, bool depthTest) {
  beginItem(depthTest);
  if (at.z < camera_.nearMm) return;
  markerAt(project(at), shape, sizePx, widthPx, color);
}

}  // namespace ts::gfx
