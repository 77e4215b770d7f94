#include "common/scene/tangents.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace cglab {

namespace {

constexpr int kNone = -1;

// MikkTSpace's test for "zero": a magnitude at or below the smallest normal float.
bool notZero(double x) { return std::abs(x) > FLT_MIN; }
bool notZero(const glm::dvec3& v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }
glm::dvec3 normalizedIfNotZero(const glm::dvec3& v) { return notZero(v) ? glm::normalize(v) : v; }

// A vertex's data as exact bits (−0 read as +0, as == compares), for welding equal corners.
template <size_t N>
using Bits = std::array<uint32_t, N>;

template <size_t N>
struct BitsHash {
  size_t operator()(const Bits<N>& k) const {
    uint64_t h = 14695981039346656037ull;  // FNV-1a over the words
    for (uint32_t w : k) h = (h ^ w) * 1099511628211ull;
    return size_t(h);
  }
};

uint32_t bits(float x) {  // −0 + 0 = +0
  const float positiveZero = x + 0.0f;
  uint32_t b;
  std::memcpy(&b, &positiveZero, sizeof b);  // std::bit_cast, which Emscripten 3.1.6's libc++ lacks
  return b;
}

Bits<8> vertexBits(const MeshData& m, uint32_t v) {
  const glm::vec3 p = m.positions[v], n = m.normals[v];
  const glm::vec2 uv = m.uvs[v];
  return {bits(p.x), bits(p.y), bits(p.z), bits(n.x), bits(n.y), bits(n.z), bits(uv.x), bits(uv.y)};
}

void checkInput(const MeshData& m, const std::vector<uint32_t>& faceSizes, bool needAttributes) {
  if (needAttributes && (m.normals.size() != m.vertexCount() || m.uvs.size() != m.vertexCount()))
    throw std::invalid_argument("generateTangents: the mesh needs a normal and a uv per vertex");
  size_t corners = 0;
  for (uint32_t size : faceSizes) {
    if (size < 3) throw std::invalid_argument("generateTangents: a face needs at least 3 corners");
    corners += size;
  }
  if (corners != m.indices.size()) throw std::invalid_argument("generateTangents: the face sizes do not add up");
  for (uint32_t v : m.indices)
    if (v >= m.vertexCount()) throw std::invalid_argument("generateTangents: index beyond the vertices");
}

// MikkTSpace cuts a quad along its shorter uv diagonal, so the cut does not depend on which corner the
// face starts at; on a tie the shorter diagonal in space, on a tie again 0-2. In float, as it compares.
bool quadCutAlong02(const MeshData& m, const uint32_t* v) {
  const auto dist2 = [](glm::vec3 a, glm::vec3 b) { return glm::dot(b - a, b - a); };
  if (m.uvs.size() == m.vertexCount()) {
    const auto uv = [&](int k) { return glm::vec3(m.uvs[v[k]], 1.0f); };
    const float d02 = dist2(uv(0), uv(2)), d13 = dist2(uv(1), uv(3));
    if (d02 != d13) return d02 < d13;
  }
  return !(dist2(m.positions[v[1]], m.positions[v[3]]) < dist2(m.positions[v[0]], m.positions[v[2]]));
}

// Corner offsets, within a face, of the triangles that face is drawn and averaged with.
using TriangleCorners = std::array<uint32_t, 3>;

std::vector<TriangleCorners> cutFace(const MeshData& m, const uint32_t* v, uint32_t size) {
  if (size == 4) {
    if (quadCutAlong02(m, v)) return {{0, 1, 2}, {0, 2, 3}};
    return {{0, 1, 3}, {1, 2, 3}};
  }
  std::vector<TriangleCorners> fan;
  for (uint32_t k = 1; k + 1 < size; ++k) fan.push_back({0, k, k + 1});
  return fan;
}

// One triangle as MikkTSpace sees it.
struct Triangle {
  int face;                       // MikkTSpace face: a triangle, a quad (two halves), or one triangle of a fan
  std::array<uint32_t, 3> slot;   // where each corner's tangent is kept: one slot a face corner
  std::array<uint32_t, 3> vert;   // each corner's welded vertex: equal position, normal and uv are one
  bool degenerate = false;        // two corners at one position: no shape at all
  bool quadOneDegenerate = false; // a half of a quad whose other half is degenerate
  bool groupWithAny = true;       // no usable uv parametrisation: averages nothing, joins a neighbour
  bool orientPreserving = false;  // the uv area is positive: w = +1
  glm::dvec3 tangent{0.0};        // unit dP/du
  std::array<int, 3> neighbour{kNone, kNone, kNone};  // across edge k, from corner k to k + 1
  std::array<int, 3> group{kNone, kNone, kNone};      // the vertex group of each corner
};

// The tangent kept for a face corner. Unreached corners keep MikkTSpace's initial value, T = +x, w = −1.
struct Space {
  glm::dvec3 tangent{1, 0, 0};
  bool orientPreserving = false;
  int count = 0;  // a quad corner on the cut gets one from each half: they are averaged
};

// A vertex group: the triangles around one welded vertex that are connected through shared edges and
// agree on the uv orientation. Its corners share one tangent.
struct Group {
  uint32_t vert;
  bool orientPreserving;
  std::vector<std::pair<int, int>> corners;  // (triangle, corner)
};

class MikkTSpace {
 public:
  MikkTSpace(const MeshData& m, const std::vector<uint32_t>& faceSizes) : m_(m) {
    makeTriangles(faceSizes);
    weld();
    for (Triangle& t : tris_) t.degenerate = hasCoincidentCorners(t);
    markQuadsWithOneDegenerateHalf();
    for (Triangle& t : tris_)
      if (!t.degenerate) good_.push_back(&t - tris_.data());
    for (int t : good_) initFrame(tris_[t]);
    forceQuadOrientation();
    findNeighbours();
    buildGroups();
    for (const Group& g : groups_) assignGroupTangent(g);
    copyToDegenerateTriangles();
  }

  TangentMesh output() const {
    TangentMesh out;
    MeshData& o = out.mesh;
    o.attrs = Position | Normal | UV | Tangent;
    out.cornerVertex.assign(m_.indices.size(), ~0u);
    std::unordered_map<Bits<12>, uint32_t, BitsHash<12>> vertexOf;
    for (const Triangle& t : tris_)
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = m_.indices[slotCorner_[t.slot[k]]];
        const Space& s = spaces_[t.slot[k]];
        const glm::vec4 tangent(glm::vec3(s.tangent), s.orientPreserving ? 1.0f : -1.0f);
        const Bits<8> data = vertexBits(m_, v);
        const Bits<12> key = {data[0], data[1], data[2], data[3], data[4], data[5], data[6], data[7],
                              bits(tangent.x), bits(tangent.y), bits(tangent.z), bits(tangent.w)};
        const auto [it, added] = vertexOf.try_emplace(key, uint32_t(o.positions.size()));
        if (added) {
          o.positions.push_back(m_.positions[v]);
          o.normals.push_back(m_.normals[v]);
          o.uvs.push_back(m_.uvs[v]);
          o.tangents.push_back(tangent);
        }
        o.indices.push_back(it->second);
        uint32_t& first = out.cornerVertex[slotCorner_[t.slot[k]]];
        if (first == ~0u) first = it->second;
      }
    return out;
  }

 private:
  glm::dvec3 position(const Triangle& t, int k) const { return m_.positions[m_.indices[slotCorner_[t.slot[k]]]]; }
  // MikkTSpace takes the normals as unit vectors; a zero or broken one still gives a finite frame.
  glm::dvec3 normal(const Triangle& t, int k) const {
    const glm::dvec3 n = m_.normals[m_.indices[slotCorner_[t.slot[k]]]];
    const double len = glm::length(n);
    return len > 0 && std::isfinite(len) ? n / len : glm::dvec3(0, 0, 1);
  }

  // Triangles and quads keep a slot per face corner; each triangle of a larger polygon's fan is a face of
  // its own, with slots of its own.
  void makeTriangles(const std::vector<uint32_t>& faceSizes) {
    uint32_t first = 0;
    for (uint32_t size : faceSizes) {
      const std::vector<TriangleCorners> cut = cutFace(m_, &m_.indices[first], size);
      if (size <= 4) {
        const uint32_t faceSlot = uint32_t(slotCorner_.size());
        for (uint32_t k = 0; k < size; ++k) slotCorner_.push_back(first + k);
        for (const TriangleCorners& c : cut)
          tris_.push_back(triangle(int(quadFirstSlot_.size()), {faceSlot + c[0], faceSlot + c[1], faceSlot + c[2]}));
        quadFirstSlot_.push_back(size == 4 ? int(faceSlot) : kNone);
      } else {
        for (const TriangleCorners& c : cut) {
          const uint32_t s = uint32_t(slotCorner_.size());
          for (uint32_t k : c) slotCorner_.push_back(first + k);
          tris_.push_back(triangle(int(quadFirstSlot_.size()), {s, s + 1, s + 2}));
          quadFirstSlot_.push_back(kNone);
        }
      }
      first += size;
    }
    spaces_.assign(slotCorner_.size(), Space{});
  }

  static Triangle triangle(int face, const std::array<uint32_t, 3>& slot) {
    Triangle t;
    t.face = face;
    t.slot = slot;
    return t;
  }

  void weld() {
    std::unordered_map<Bits<8>, uint32_t, BitsHash<8>> weldOf;
    for (Triangle& t : tris_)
      for (int k = 0; k < 3; ++k)
        t.vert[k] = weldOf.try_emplace(vertexBits(m_, m_.indices[slotCorner_[t.slot[k]]]), uint32_t(weldOf.size()))
                        .first->second;
  }

  // MikkTSpace's degenerate triangle: two corners at exactly the same position (collinear ones are not).
  bool hasCoincidentCorners(const Triangle& t) const {
    const auto p = [&](int k) { return m_.positions[m_.indices[slotCorner_[t.slot[k]]]]; };
    return p(0) == p(1) || p(0) == p(2) || p(1) == p(2);
  }

  bool sameQuad(size_t a, size_t b) const {
    return b < tris_.size() && tris_[a].face == tris_[b].face && quadFirstSlot_[tris_[a].face] != kNone;
  }

  void markQuadsWithOneDegenerateHalf() {
    for (size_t t = 0; t + 1 < tris_.size(); ++t)
      if (sameQuad(t, t + 1) && tris_[t].degenerate != tris_[t + 1].degenerate)
        tris_[t].quadOneDegenerate = tris_[t + 1].quadOneDegenerate = true;
  }

  // The triangle's dP/du. Its uv area, in float as MikkTSpace computes it, decides the orientation and
  // whether the parametrisation is usable at all (area and both derivative magnitudes above FLT_MIN).
  void initFrame(Triangle& t) const {
    const glm::vec3 p0 = m_.positions[m_.indices[slotCorner_[t.slot[0]]]];
    const glm::vec3 d1 = glm::vec3(position(t, 1)) - p0, d2 = glm::vec3(position(t, 2)) - p0;
    const auto uv = [&](int k) { return m_.uvs[m_.indices[slotCorner_[t.slot[k]]]]; };
    const float t21x = uv(1).x - uv(0).x, t21y = uv(1).y - uv(0).y;
    const float t31x = uv(2).x - uv(0).x, t31y = uv(2).y - uv(0).y;
    const float area = t21x * t31y - t21y * t31x;  // twice the signed uv area
    t.orientPreserving = area > 0;
    // e1 = du1·T + dv1·B and e2 = du2·T + dv2·B give area·T = dv2·e1 − dv1·e2, area·B = du1·e2 − du2·e1
    const glm::vec3 os = t31y * d1 - t21y * d2, ot = -t31x * d1 + t21x * d2;
    if (notZero(area) && notZero(glm::length(os) / std::abs(area)) && notZero(glm::length(ot) / std::abs(area)))
      t.groupWithAny = false;
    const glm::dvec3 os64 = double(t31y) * glm::dvec3(d1) - double(t21y) * glm::dvec3(d2);
    if (notZero(os64)) t.tangent = (area > 0 ? 1.0 : -1.0) * glm::normalize(os64);
  }

  // The two halves of a quad get one orientation: the half with the larger uv area decides, unless the
  // second half has no usable uvs.
  void forceQuadOrientation() {
    for (size_t i = 0; i + 1 < good_.size(); ++i) {
      Triangle &a = tris_[good_[i]], &b = tris_[good_[i + 1]];
      if (!sameQuad(good_[i], good_[i + 1])) continue;
      if (a.orientPreserving != b.orientPreserving) {
        const bool firstDecides = b.groupWithAny || uvArea(a) >= uvArea(b);
        (firstDecides ? b : a).orientPreserving = (firstDecides ? a : b).orientPreserving;
      }
      ++i;
    }
  }

  float uvArea(const Triangle& t) const {
    const auto uv = [&](int k) { return m_.uvs[m_.indices[slotCorner_[t.slot[k]]]]; };
    const glm::vec2 a = uv(1) - uv(0), b = uv(2) - uv(0);
    return std::abs(a.x * b.y - a.y * b.x);
  }

  // Two triangles are neighbours across an edge when they run along it in opposite directions (a
  // consistently wound surface). Where more than two triangles share an edge, each triangle in order is
  // paired with the first later one that runs the other way and is still unpaired.
  void findNeighbours() {
    struct EdgeUse {
      int tri, edge;
      bool forward;  // from the smaller welded vertex to the larger
    };
    std::unordered_map<uint64_t, std::vector<EdgeUse>> uses;
    for (int t : good_)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = tris_[t].vert[k], b = tris_[t].vert[(k + 1) % 3];
        uses[uint64_t(std::min(a, b)) << 32 | std::max(a, b)].push_back({t, k, a < b});
      }
    for (auto& [edge, list] : uses)
      for (size_t i = 0; i < list.size(); ++i) {
        int& mine = tris_[list[i].tri].neighbour[list[i].edge];
        for (size_t j = i + 1; j < list.size() && mine == kNone; ++j) {
          int& theirs = tris_[list[j].tri].neighbour[list[j].edge];
          if (list[j].forward != list[i].forward && theirs == kNone) mine = list[j].tri, theirs = list[i].tri;
        }
      }
  }

  int cornerOf(const Triangle& t, uint32_t vert) const {
    for (int k = 0; k < 3; ++k)
      if (t.vert[k] == vert) return k;
    return kNone;
  }

  // Groups grow from each corner of a usable triangle not yet grouped, in triangle order, across the two
  // edges at the group's vertex into neighbours of the same orientation. A triangle without usable uvs
  // takes the orientation of the first group that reaches it (the one order dependence MikkTSpace has).
  void buildGroups() {
    for (int f : good_)
      for (int k = 0; k < 3; ++k) {
        if (tris_[f].groupWithAny || tris_[f].group[k] != kNone) continue;
        const int g = int(groups_.size());
        groups_.push_back({tris_[f].vert[k], tris_[f].orientPreserving, {}});
        std::vector<int> pending = {f};
        while (!pending.empty()) {
          const int t = pending.back();
          pending.pop_back();
          Triangle& tri = tris_[t];
          const int c = cornerOf(tri, groups_[g].vert);
          if (c == kNone || tri.group[c] != kNone) continue;
          if (tri.groupWithAny && tri.group == std::array<int, 3>{kNone, kNone, kNone})
            tri.orientPreserving = groups_[g].orientPreserving;
          if (tri.orientPreserving != groups_[g].orientPreserving) continue;
          tri.group[c] = g;
          groups_[g].corners.push_back({t, c});
          for (int n : {tri.neighbour[c], tri.neighbour[(c + 2) % 3]})
            if (n != kNone) pending.push_back(n);
        }
      }
  }

  // MikkTSpace's average at a vertex: each usable triangle's tangent projected onto the plane of the vertex
  // normal, weighted by the triangle's angle at the vertex measured between its two edges projected onto
  // that same plane; the sum normalized.
  void assignGroupTangent(const Group& g) {
    glm::dvec3 sum(0.0);
    for (auto [t, c] : g.corners) {
      const Triangle& tri = tris_[t];
      if (tri.groupWithAny) continue;
      const glm::dvec3 n = normal(tri, c);
      const auto inPlane = [&](const glm::dvec3& v) { return normalizedIfNotZero(v - glm::dot(n, v) * n); };
      const glm::dvec3 p = position(tri, c);
      const glm::dvec3 e1 = inPlane(position(tri, (c + 2) % 3) - p), e2 = inPlane(position(tri, (c + 1) % 3) - p);
      sum += std::acos(std::clamp(glm::dot(e1, e2), -1.0, 1.0)) * inPlane(tri.tangent);
    }
    const glm::dvec3 n = normal(tris_[g.corners[0].first], g.corners[0].second);
    // Where the tangents cancel (MikkTSpace leaves T = 0 there) any fixed perpendicular keeps the frame finite.
    const glm::dvec3 tangent = notZero(sum) ? glm::normalize(sum) : anyPerpendicular(n);
    for (auto [t, c] : g.corners) store(tris_[t].slot[c], tangent, g.orientPreserving);
  }

  // A unit vector perpendicular to n, always the same one: the axis least aligned with n, Gram-Schmidt.
  static glm::dvec3 anyPerpendicular(const glm::dvec3& n) {
    const glm::dvec3 a = glm::abs(n);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    return glm::normalize(axis - n * glm::dot(n, axis));
  }

  void store(uint32_t slot, const glm::dvec3& tangent, bool orientPreserving) {
    Space& s = spaces_[slot];
    if (s.count == 1 && s.tangent != tangent) s.tangent = normalizedIfNotZero(s.tangent + tangent);
    else if (s.count == 0) s.tangent = tangent;
    s.orientPreserving = orientPreserving;
    s.count++;
  }

  // A degenerate triangle's corner copies the space of the first usable corner with the same welded vertex;
  // the missing corner of a quad whose other half is degenerate copies the corner at its position.
  void copyToDegenerateTriangles() {
    std::unordered_map<uint32_t, uint32_t> firstSlot;
    for (int t : good_)
      for (int k = 0; k < 3; ++k) firstSlot.try_emplace(tris_[t].vert[k], tris_[t].slot[k]);
    for (const Triangle& t : tris_) {
      if (!t.degenerate || t.quadOneDegenerate) continue;
      for (int k = 0; k < 3; ++k)
        if (const auto it = firstSlot.find(t.vert[k]); it != firstSlot.end()) spaces_[t.slot[k]] = spaces_[it->second];
    }
    for (int g : good_) {
      const Triangle& t = tris_[g];
      if (!t.quadOneDegenerate) continue;
      const uint32_t quad = uint32_t(quadFirstSlot_[t.face]);
      uint32_t missing = quad;
      while (std::find(t.slot.begin(), t.slot.end(), missing) != t.slot.end()) ++missing;
      const glm::vec3 at = m_.positions[m_.indices[slotCorner_[missing]]];
      for (int k = 0; k < 3; ++k)
        if (glm::vec3(position(t, k)) == at) {
          spaces_[missing] = spaces_[t.slot[k]];
          break;
        }
    }
  }

  const MeshData& m_;
  std::vector<uint32_t> slotCorner_;  // the input corner (position in m_.indices) of each slot
  std::vector<int> quadFirstSlot_;    // a face's first slot where it is a quad
  std::vector<Triangle> tris_;
  std::vector<int> good_;             // the triangles that are not degenerate, in order
  std::vector<Group> groups_;
  std::vector<Space> spaces_;
};

}  // namespace

TangentMesh generateTangents(const MeshData& in, const std::vector<uint32_t>& faceSizes) {
  checkInput(in, faceSizes, true);
  return MikkTSpace(in, faceSizes).output();
}

MeshData generateTangents(const MeshData& in) {
  if (in.indices.size() % 3 != 0) throw std::invalid_argument("generateTangents: indices must form triangles");
  return generateTangents(in, std::vector<uint32_t>(in.triangleCount(), 3)).mesh;
}

std::vector<uint32_t> triangulateFaces(const MeshData& in, const std::vector<uint32_t>& faceSizes) {
  checkInput(in, faceSizes, false);
  std::vector<uint32_t> triangles;
  uint32_t first = 0;
  for (uint32_t size : faceSizes) {
    for (const TriangleCorners& c : cutFace(in, &in.indices[first], size))
      triangles.insert(triangles.end(), {first + c[0], first + c[1], first + c[2]});
    first += size;
  }
  return triangles;
}

}  // namespace cglab
