#include "common/scene/tangents.h"

#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace cglab {

namespace {

// A triangle (in space or in uv) whose angle at its first corner has a sine below this has no reliable
// shape in float32: epsilon is 1.2e-7, and each of its coordinates was rounded.
constexpr double kSliver = 1e-6;
constexpr uint32_t kNone = ~0u;

// What one triangle says about the frame at its corners.
struct TriangleFrame {
  bool degenerate = true;
  glm::dvec3 tangent{0.0};  // unit dP/du
  float sign = -1.0f;       // w: B = dP/dv = w * cross(T, N)
};

// A corner group becomes one output vertex: equal position, normal, uv and sign.
struct Group {
  uint32_t vertex;          // an input vertex holding the group's position, normal and uv
  float sign;
  glm::dvec3 sum{0.0};      // angle-weighted unit tangents in the normal's plane
  double weight = 0;        // the sum of those angles
};

// A face corner's vertex data as exact bits (-0 read as +0), and the sign (0 where any sign will do).
using CornerKey = std::array<uint32_t, 9>;

struct CornerKeyHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = 14695981039346656037ull;  // FNV-1a over the nine words
    for (uint32_t w : k) h = (h ^ w) * 1099511628211ull;
    return size_t(h);
  }
};

void checkInput(const MeshData& m) {
  if (m.normals.size() != m.vertexCount() || m.uvs.size() != m.vertexCount())
    throw std::invalid_argument("generateTangents: the mesh needs a normal and a uv per vertex");
  if (m.indices.size() % 3 != 0) throw std::invalid_argument("generateTangents: indices must form triangles");
  for (uint32_t v : m.indices)
    if (v >= m.vertexCount()) throw std::invalid_argument("generateTangents: index beyond the vertices");
}

// Every frame at a corner is built against the unit normal; a zero or broken normal still gets one, so the
// tangent stays finite.
glm::dvec3 unitNormal(const glm::vec3& n) {
  const double len = glm::length(glm::dvec3(n));
  return len > 0 && std::isfinite(len) ? glm::dvec3(n) / len : glm::dvec3(0, 0, 1);
}

// True when the parallelogram spanned by a and b, of area `area`, is a sliver or has a zero edge (NaN too).
template <class V>
bool thin(double area, const V& a, const V& b) {
  return !(area > kSliver * glm::length(a) * glm::length(b));
}

// Solves dP = T·du + B·dv on the two edges leaving corner 0:
//   e1 = du1·T + dv1·B,  e2 = du2·T + dv2·B
//   =>  T = (dv2·e1 − dv1·e2) / det,  B = (du1·e2 − du2·e1) / det,  det = du1·dv2 − du2·dv1.
TriangleFrame triangleFrame(const MeshData& m, const uint32_t* v) {
  const glm::dvec3 p0 = m.positions[v[0]];
  const glm::dvec3 e1 = glm::dvec3(m.positions[v[1]]) - p0, e2 = glm::dvec3(m.positions[v[2]]) - p0;
  const glm::dvec2 uv0 = m.uvs[v[0]];
  const glm::dvec2 d1 = glm::dvec2(m.uvs[v[1]]) - uv0, d2 = glm::dvec2(m.uvs[v[2]]) - uv0;
  const double det = d1.x * d2.y - d2.x * d1.y;
  if (thin(glm::length(glm::cross(e1, e2)), e1, e2) || thin(std::abs(det), d1, d2)) return {};
  const glm::dvec3 t = (d2.y * e1 - d1.y * e2) / det, b = (d1.x * e2 - d2.x * e1) / det;
  // Where T×B points with the normals, (T, B, N) is right-handed, B = cross(N, T) = −cross(T, N): w = −1.
  // The vertex normals decide, not the winding; for a consistently wound mesh this is MikkTSpace's sign
  // of the uv area (T×B = e1×e2 / det), negated for our B = w·cross(T, N).
  const glm::dvec3 n = unitNormal(m.normals[v[0]]) + unitNormal(m.normals[v[1]]) + unitNormal(m.normals[v[2]]);
  return {false, glm::normalize(t), glm::dot(glm::cross(t, b), n) < 0 ? 1.0f : -1.0f};
}

// The angle at corner k, between the two edges leaving it; atan2 stays accurate for thin and wide corners.
double cornerAngle(const MeshData& m, const uint32_t* v, int k) {
  const glm::dvec3 p = m.positions[v[k]];
  const glm::dvec3 a = glm::dvec3(m.positions[v[(k + 1) % 3]]) - p, b = glm::dvec3(m.positions[v[(k + 2) % 3]]) - p;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

CornerKey cornerKey(const MeshData& m, uint32_t v, float sign) {
  const auto bits = [](float x) { return std::bit_cast<uint32_t>(x + 0.0f); };  // −0 + 0 = +0
  const glm::vec3 p = m.positions[v], n = m.normals[v];
  const glm::vec2 uv = m.uvs[v];
  return {bits(p.x), bits(p.y), bits(p.z), bits(n.x), bits(n.y), bits(n.z), bits(uv.x), bits(uv.y), bits(sign)};
}

// MikkTSpace's average: at each corner, the triangle's tangent projected onto the plane of the corner's
// normal (Gram-Schmidt) and normalized, weighted by the corner's angle, so the result does not depend on
// how the surface around the vertex is cut into triangles.
void accumulate(Group& g, const MeshData& m, const uint32_t* v, int k, const glm::dvec3& tangent) {
  const glm::dvec3 n = unitNormal(m.normals[v[k]]);
  const glm::dvec3 inPlane = tangent - n * glm::dot(n, tangent);
  const double len = glm::length(inPlane);  // sine of the angle between tangent and normal
  if (!(len > kSliver)) return;             // the triangle stands on edge to this normal
  const double angle = cornerAngle(m, v, k);
  g.sum += angle * inPlane / len;
  g.weight += angle;
}

// A unit vector perpendicular to n, always the same one: the axis least aligned with n, Gram-Schmidt.
glm::dvec3 anyPerpendicular(const glm::dvec3& n) {
  const glm::dvec3 a = glm::abs(n);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  return glm::normalize(axis - n * glm::dot(n, axis));
}

// The group's tangent: the sum brought back exactly into the normal's plane and normalized; where nothing
// was averaged (only degenerate triangles) or the tangents cancel (a cone's tip), any fixed perpendicular.
glm::vec4 groupTangent(const Group& g, const MeshData& m) {
  const glm::dvec3 n = unitNormal(m.normals[g.vertex]);
  const glm::dvec3 t = g.sum - n * glm::dot(n, g.sum);
  const double len = glm::length(t);
  return {len > kSliver * g.weight ? t / len : anyPerpendicular(n), g.sign};
}

// Assigns every face corner to a group. Corners of proper triangles group by (position, normal, uv, sign)
// and add their triangle's tangent. A degenerate triangle's corner has no sign of its own: it joins the
// first group at its (position, normal, uv), inheriting its neighbours' tangent, or founds one with w = −1.
class CornerGrouping {
 public:
  explicit CornerGrouping(const MeshData& m) : m_(m), cornerGroup_(m.indices.size(), kNone) {
    std::vector<TriangleFrame> frames(m.triangleCount());
    for (size_t t = 0; t < frames.size(); ++t) frames[t] = triangleFrame(m, &m.indices[3 * t]);
    groupProperCorners(frames);
    joinDegenerateCorners(frames);
  }
  const std::vector<Group>& groups() const { return groups_; }
  uint32_t groupOf(size_t corner) const { return cornerGroup_[corner]; }

 private:
  void groupProperCorners(const std::vector<TriangleFrame>& frames) {
    for (size_t c = 0; c < m_.indices.size(); ++c) {
      const TriangleFrame& f = frames[c / 3];
      if (f.degenerate) continue;
      cornerGroup_[c] = groupFor(m_.indices[c], f.sign);
      accumulate(groups_[cornerGroup_[c]], m_, &m_.indices[c - c % 3], int(c % 3), f.tangent);
    }
  }

  void joinDegenerateCorners(const std::vector<TriangleFrame>& frames) {
    for (size_t c = 0; c < m_.indices.size(); ++c) {
      if (!frames[c / 3].degenerate) continue;
      const auto neighbour = anySign_.find(cornerKey(m_, m_.indices[c], 0.0f));
      cornerGroup_[c] = neighbour != anySign_.end() ? neighbour->second : groupFor(m_.indices[c], -1.0f);
    }
  }

  uint32_t groupFor(uint32_t vertex, float sign) {
    const auto [it, added] = bySign_.try_emplace(cornerKey(m_, vertex, sign), uint32_t(groups_.size()));
    if (added) {
      groups_.push_back({vertex, sign});
      anySign_.try_emplace(cornerKey(m_, vertex, 0.0f), it->second);
    }
    return it->second;
  }

  const MeshData& m_;
  std::vector<Group> groups_;
  std::vector<uint32_t> cornerGroup_;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> bySign_, anySign_;
};

}  // namespace

MeshData generateTangents(const MeshData& in) {
  checkInput(in);
  const CornerGrouping grouping(in);
  MeshData out;
  out.attrs = Position | Normal | UV | Tangent;
  // Groups become vertices in the order their first corner appears, so the output is deterministic.
  std::vector<uint32_t> groupVertex(grouping.groups().size(), kNone);
  for (size_t c = 0; c < in.indices.size(); ++c) {
    const uint32_t g = grouping.groupOf(c);
    if (groupVertex[g] == kNone) {
      const Group& group = grouping.groups()[g];
      groupVertex[g] = uint32_t(out.positions.size());
      out.positions.push_back(in.positions[group.vertex]);
      out.normals.push_back(in.normals[group.vertex]);
      out.uvs.push_back(in.uvs[group.vertex]);
      out.tangents.push_back(groupTangent(group, in));
    }
    out.indices.push_back(groupVertex[g]);
  }
  return out;
}

}  // namespace cglab
