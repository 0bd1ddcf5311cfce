#include "render/solids/unit_meshes.hpp"

#include <cmath>
#include <numbers>

namespace kinviz::render {
namespace {

std::uint32_t addVertex(UnitMesh& m, float x, float y, float z, float nx, float ny, float nz) {
  m.vertices.push_back({{x, y, z}, {nx, ny, nz}});
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

void addQuad(UnitMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

// A disc of radius 1 at height z facing +z (up) or -z.
void addCap(UnitMesh& m, int segments, float z, bool up) {
  const float nz = up ? 1.0f : -1.0f;
  const std::uint32_t centre = addVertex(m, 0, 0, z, 0, 0, nz);
  const std::uint32_t first = static_cast<std::uint32_t>(m.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    addVertex(m, std::cos(a), std::sin(a), z, 0, 0, nz);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t p = first + i, q = first + (i + 1) % segments;
    if (up) {
      m.indices.insert(m.indices.end(), {centre, p, q});
    } else {
      m.indices.insert(m.indices.end(), {centre, q, p});
    }
  }
}

}  // namespace

UnitMesh unitBox() {
  UnitMesh m;
  // For each face: normal n and two in-plane axes u, v with u x v = n.
  const float faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                             {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                             {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
  for (const auto& f : faces) {
    const float* n = f;
    const float* u = f + 3;
    const float* v = f + 6;
    std::uint32_t idx[4];
    const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      float p[3];
      for (int j = 0; j < 3; ++j) p[j] = 0.5f * (n[j] + su[k] * u[j] + sv[k] * v[j]);
      idx[k] = addVertex(m, p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    addQuad(m, idx[0], idx[1], idx[2], idx[3]);
  }
  return m;
}

int roundDetail(float radius_px, float tolerance_px) {
  const int finest = int(kRoundSegments.size()) - 1;
  for (int k = 0; k < finest; ++k) {
    const float segments = float(kRoundSegments[std::size_t(k)]);
    if (radius_px * (1.0f - std::cos(std::numbers::pi_v<float> / segments)) <= tolerance_px) {
      return k;
    }
  }
  return finest;  // also for NaN
}

UnitMesh unitCylinder(int segments) {
  UnitMesh m;
  const std::uint32_t first = 0;
  for (int i = 0; i <= segments; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    const float c = std::cos(a), s = std::sin(a);
    addVertex(m, c, s, -0.5f, c, s, 0);
    addVertex(m, c, s, 0.5f, c, s, 0);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t b0 = first + 2 * i, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    addQuad(m, b0, b1, t1, t0);
  }
  addCap(m, segments, 0.5f, true);
  addCap(m, segments, -0.5f, false);
  return m;
}

UnitMesh unitSphere(int rings, int segments) {
  UnitMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float theta = std::numbers::pi_v<float> * float(r) / float(rings);  // from +z
    for (int i = 0; i <= segments; ++i) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
      const float x = std::sin(theta) * std::cos(a), y = std::sin(theta) * std::sin(a),
                  z = std::cos(theta);
      addVertex(m, x, y, z, x, y, z);
    }
  }
  const std::uint32_t row = segments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = r * row + i, b = a + 1, c = a + row, d = c + 1;
      // Ring r is above ring r + 1; counter-clockwise seen from outside.
      addQuad(m, a, c, d, b);
    }
  }
  return m;
}

UnitMesh unitCone(int segments) {
  UnitMesh m;
  const float k = 1.0f / std::sqrt(2.0f);  // normal of a cone with radius 1 and height 1
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    const float a1 = 2.0f * std::numbers::pi_v<float> * float(i + 1) / float(segments);
    const float am = 0.5f * (a0 + a1);
    const std::uint32_t p =
        addVertex(m, std::cos(a0), std::sin(a0), 0, k * std::cos(a0), k * std::sin(a0), k);
    const std::uint32_t q =
        addVertex(m, std::cos(a1), std::sin(a1), 0, k * std::cos(a1), k * std::sin(a1), k);
    const std::uint32_t apex = addVertex(m, 0, 0, 1, k * std::cos(am), k * std::sin(am), k);
    m.indices.insert(m.indices.end(), {p, q, apex});
  }
  addCap(m, segments, 0.0f, false);
  return m;
}

}  // namespace kinviz::render
