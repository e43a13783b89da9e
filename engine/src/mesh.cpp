#include "engine/mesh.hpp"

#include <cmath>
#include <numbers>

namespace ts::gfx {
namespace {
void addQuad(MeshData& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n, glm::vec4 col) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (const auto& p : {a, b, c, d}) m.vertices.push_back({p, n, col});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}
}  // namespace

MeshData makeBox(const glm::vec3& size, const glm::vec4& color) {
  MeshData m;
  const glm::vec3 h = size * 0.5f;
  // Each face: four corners counter-clockwise seen from outside.
  addQuad(m, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z}, {h.x, h.y, h.z}, {h.x, -h.y, h.z}, {1, 0, 0}, color);
  addQuad(m, {-h.x, -h.y, h.z}, {-h.x, h.y, h.z}, {-h.x, h.y, -h.z}, {-h.x, -h.y, -h.z}, {-1, 0, 0}, color);
  addQuad(m, {-h.x, h.y, -h.z}, {-h.x, h.y, h.z}, {h.x, h.y, h.z}, {h.x, h.y, -h.z}, {0, 1, 0}, color);
  addQuad(m, {-h.x, -h.y, h.z}, {-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, -h.y, h.z}, {0, -1, 0}, color);
  addQuad(m, {-h.x, -h.y, h.z}, {h.x, -h.y, h.z}, {h.x, h.y, h.z}, {-h.x, h.y, h.z}, {0, 0, 1}, color);
  addQuad(m, {h.x, -h.y, -h.z}, {-h.x, -h.y, -h.z}, {-h.x, h.y, -h.z}, {h.x, h.y, -h.z}, {0, 0, -1}, color);
  return m;
}

MeshData makeSphere(float radius, const glm::vec4& color, int slices, int stacks) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i) {
    const float th = pi * static_cast<float>(i) / static_cast<float>(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float ph = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      const glm::vec3 n{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      m.vertices.push_back({n * radius, n, color});
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      const std::uint32_t a = i * row + j, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

MeshData makeCylinder(float radius, float length, const glm::vec4& color, int slices) {
  MeshData m;
  const float pi = std::numbers::pi_v<float>;
  const float hz = length * 0.5f;
  for (int j = 0; j <= slices; ++j) {
    const float ph = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
    const glm::vec3 n{std::cos(ph), std::sin(ph), 0.0f};
    m.vertices.push_back({glm::vec3(n.x * radius, n.y * radius, -hz), n, color});
    m.vertices.push_back({glm::vec3(n.x * radius, n.y * radius, hz), n, color});
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
    const std::uint32_t a = 2 * j;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (const float side : {-1.0f, 1.0f}) {
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    const glm::vec3 n{0, 0, side};
    m.vertices.push_back({glm::vec3(0, 0, side * hz), n, color});
    for (int j = 0; j <= slices; ++j) {
      const float ph = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      m.vertices.push_back({glm::vec3(std::cos(ph) * radius, std::sin(ph) * radius, side * hz), n, color});
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      if (side > 0) {
        m.indices.insert(m.indices.end(), {centre, centre + 1 + j, centre + 2 + j});
      } else {
        m.indices.insert(m.indices.end(), {centre, centre + 2 + j, centre + 1 + j});
      }
    }
  }
  return m;
}

}  // namespace ts::gfx
