// One algorithm, facet merging (solid_facet_merge.hpp), so one file of over 600 lines: its stages
// (gather a solid's facets, share their corners, grow regions, fit their fills) share corner keys.
#include "render/solids/solid_facet_merge.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

namespace kinviz::render {
namespace {

// A corner by its pixel position, rounded to 1/1024 px: facets that share an edge have the
// very same corners (projected from the same world points), so this only joins equal points.
using Key = std::pair<std::int64_t, std::int64_t>;

Key keyOf(const Eigen::Vector2f& p) {
  constexpr double q = 1024.0;
  return {std::llround(double(p.x()) * q), std::llround(double(p.y()) * q)};
}

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return std::hash<std::int64_t>()(k.first * 0x9E3779B97F4A7C15LL ^ k.second);
  }
};

// An edge without its direction.
using EdgeKey = std::pair<Key, Key>;

EdgeKey edgeKey(const Key& a, const Key& b) {
  return a < b ? EdgeKey{a, b} : EdgeKey{b, a};
}

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& e) const {
    return KeyHash()(e.first) * 31u ^ KeyHash()(e.second);
  }
};

// An edge of a region's boundary, in the direction of the facet it comes from; ia, ib number
// its corners within the region (RegionCorners).
struct BoundaryEdge {
  Key a, b;
  Eigen::Vector2f pa, pb;
  char inner = 0;
  int ia = 0, ib = 0;
};

using Boundary = std::unordered_map<EdgeKey, BoundaryEdge, EdgeKeyHash>;

float maxDiff(const Color& a, const Color& b) {
  return std::max(
      {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

Color mix(const Color& a, const Color& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}

float brightness(const Color& c) {
  return c.r + c.g + c.b;
}

// The colour a polygon is filled with at pixel x.
Color colourAt(const ShadedPolygon& p, const Eigen::Vector2f& x) {
  if (!p.gradient) return p.color;
  const Eigen::Vector2f d = p.to - p.from;
  const float len2 = d.squaredNorm();
  const float s = len2 > 0 ? std::clamp((x - p.from).dot(d) / len2, 0.0f, 1.0f) : 0.0f;
  if (p.stops.empty()) return mix(p.from_color, p.to_color, s);
  if (s <= p.stops.front().offset) return p.stops.front().color;
  for (std::size_t i = 1; i < p.stops.size(); ++i) {
    const GradientStop& a = p.stops[i - 1];
    const GradientStop& b = p.stops[i];
    if (s <= b.offset) {
      const float w = b.offset > a.offset ? (s - a.offset) / (b.offset - a.offset) : 1.0f;
      return mix(a.color, b.color, w);
    }
  }
  return p.stops.back().color;
}

float signedArea(const std::vector<Eigen::Vector2f>& p) {
  float a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2f& u = p[i];
    const Eigen::Vector2f& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5f * a;
}

// What a facet brings to a region: its corners' keys and colours, its area and how its
// brightness changes across the image.
struct Facet {
  std::vector<Key> keys;
  std::vector<Color> colours;
  float area = 0;
  Eigen::Vector2f slope{0, 0};
};

Facet facetOf(const ShadedPolygon& p) {
  Facet f;
  for (const Eigen::Vector2f& x : p.points) {
    f.keys.push_back(keyOf(x));
    f.colours.push_back(colourAt(p, x));
  }
  f.area = signedArea(p.points);
  if (p.gradient) {
    const Eigen::Vector2f d = p.to - p.from;
    const float len2 = d.squaredNorm();
    if (len2 > 0) f.slope = d / len2 * (brightness(p.to_color) - brightness(p.from_color));
  }
  return f;
}

// How a region is filled.
struct Fill {
  bool gradient = false;
  Color color;
  Eigen::Vector2f from{0, 0}, to{0, 0};
  std::vector<GradientStop> stops;  // offsets in pixels along the direction until the end
};

struct Sample {
  float t;
  Color color;
};

// The piecewise linear colour through `stops` (sorted by t) at t, constant beyond the ends.
Color along(const std::vector<Sample>& stops, float t) {
  if (t <= stops.front().t) return stops.front().color;
  if (t >= stops.back().t) return stops.back().color;
  const auto it = std::upper_bound(stops.begin(), stops.end(), t,
                                   [](float v, const Sample& s) { return v < s.t; });
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  return mix(a.color, b.color, b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0f);
}

// The fewest of `points` (sorted by t) through which the piecewise linear colour stays within
// `tol` of all of them (Douglas-Peucker).
std::vector<Sample> simplified(const std::vector<Sample>& points, float tol) {
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, points.size() - 1}};
  while (!todo.empty()) {
    const auto [lo, hi] = todo.back();
    todo.pop_back();
    float worst = tol;
    std::size_t at = lo;
    for (std::size_t k = lo + 1; k < hi; ++k) {
      const float span = points[hi].t - points[lo].t;
      const float w = span > 0 ? (points[k].t - points[lo].t) / span : 0.0f;
      const float d = maxDiff(points[k].color, mix(points[lo].color, points[hi].color, w));
      if (d > worst) worst = d, at = k;
    }
    if (at != lo) {
      keep[at] = 1;
      todo.push_back({lo, at});
      todo.push_back({at, hi});
    }
  }
  std::vector<Sample> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (keep[k]) out.push_back(points[k]);
  }
  return out;
}

// The fill of the facets `members` as one polygon, if one flat colour or one gradient along
// one direction gives each of them its colours within `tol`.
std::optional<Fill> fitFill(const std::vector<const Facet*>& members,
                            const std::vector<const ShadedPolygon*>& polygons, float tol) {
  Color lo{1e9f, 1e9f, 1e9f, 1e9f}, hi{-1e9f, -1e9f, -1e9f, -1e9f};
  for (const Facet* f : members) {
    for (const Color& c : f->colours) {
      lo = {std::min(lo.r, c.r), std::min(lo.g, c.g), std::min(lo.b, c.b), std::min(lo.a, c.a)};
      hi = {std::max(hi.r, c.r), std::max(hi.g, c.g), std::max(hi.b, c.b), std::max(hi.a, c.a)};
    }
  }
  if (hi.a - lo.a > 1e-6f) return std::nullopt;
  Fill fill;
  fill.color = mix(lo, hi, 0.5f);
  if (maxDiff(lo, hi) <= 2.0f * tol) return fill;  // one flat colour

  // The direction the colour changes in: the main axis of the facets' own slopes (weighted by
  // area), or of one plane through all corners when the facets are flat.
  Eigen::Matrix2d tensor = Eigen::Matrix2d::Zero();
  for (const Facet* f : members) {
    const Eigen::Vector2d g = f->slope.cast<double>();
    tensor += std::abs(double(f->area)) * g * g.transpose();
  }
  Eigen::Vector2d dir;
  if (tensor.trace() > 1e-12) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(tensor);
    dir = eig.eigenvectors().col(1);
  } else {
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (std::size_t m = 0; m < members.size(); ++m) {
      for (std::size_t k = 0; k < members[m]->colours.size(); ++k) {
        const Eigen::Vector2f& p = polygons[m]->points[k];
        const Eigen::Vector3d row(1.0, p.x(), p.y());
        ata += row * row.transpose();
        atb += row * double(brightness(members[m]->colours[k]));
      }
    }
    const Eigen::Vector3d x = ata.ldlt().solve(atb);
    dir = Eigen::Vector2d(x[1], x[2]);
  }
  if (!dir.allFinite() || !(dir.norm() > 0)) return std::nullopt;
  const Eigen::Vector2f u = dir.normalized().cast<float>();

  // Every corner at its place along u; corners less than a quarter pixel apart along u are one
  // point of the colour ramp, if their colours agree.
  std::vector<Sample> samples;
  for (std::size_t m = 0; m < members.size(); ++m) {
    for (std::size_t k = 0; k < members[m]->colours.size(); ++k) {
      samples.push_back({polygons[m]->points[k].dot(u), members[m]->colours[k]});
    }
  }
  std::sort(samples.begin(), samples.end(),
            [](const Sample& a, const Sample& b) { return a.t < b.t; });
  std::vector<Sample> ramp;
  for (std::size_t k = 0; k < samples.size();) {
    std::size_t e = k;
    Color clo = samples[k].color, chi = samples[k].color;
    double t = 0;
    while (e < samples.size() && samples[e].t - samples[k].t <= 0.25f) {
      const Color& c = samples[e].color;
      clo = {std::min(clo.r, c.r), std::min(clo.g, c.g), std::min(clo.b, c.b), clo.a};
      chi = {std::max(chi.r, c.r), std::max(chi.g, c.g), std::max(chi.b, c.b), chi.a};
      t += samples[e].t;
      ++e;
    }
    if (maxDiff(clo, chi) > 2.0f * tol) return std::nullopt;  // the colour changes across u too
    ramp.push_back({float(t / double(e - k)), mix(clo, chi, 0.5f)});
    k = e;
  }
  if (ramp.size() < 2) return fill;
  const std::vector<Sample> stops = simplified(ramp, 0.5f * tol);

  // Check: every corner, and every facet edge where it crosses a stop.
  for (const Sample& s : samples) {
    if (maxDiff(along(stops, s.t), s.color) > tol) return std::nullopt;
  }
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::vector<Eigen::Vector2f>& pts = polygons[m]->points;
    const std::vector<Color>& cols = members[m]->colours;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::size_t j = (i + 1) % pts.size();
      float ta = pts[i].dot(u), tb = pts[j].dot(u);
      Color ca = cols[i], cb = cols[j];
      if (tb < ta) std::swap(ta, tb), std::swap(ca, cb);
      if (!(tb - ta > 1e-4f)) continue;
      for (const Sample& s : stops) {
        if (s.t <= ta || s.t >= tb) continue;
        if (maxDiff(s.color, mix(ca, cb, (s.t - ta) / (tb - ta))) > tol) return std::nullopt;
      }
    }
  }
  fill.gradient = true;
  const float t0 = stops.front().t, t1 = stops.back().t;
  fill.from = t0 * u;
  fill.to = t1 * u;
  for (const Sample& s : stops) fill.stops.push_back({(s.t - t0) / (t1 - t0), s.color});
  return fill;
}

// The boundary of a region as one closed path of edges (in order), if it is connected (no
// hole) and its area is `area` (the sum of the facets'). Where the region touches itself at a
// corner the path passes that corner twice: any order of the edges there fills the same pixels
// (the winding number of a point depends on the edges only), so the path is an Euler circuit.
std::optional<std::vector<BoundaryEdge>> loopOf(const Boundary& boundary, float area) {
  if (boundary.empty()) return std::nullopt;
  std::unordered_map<Key, std::vector<const BoundaryEdge*>, KeyHash> from;
  from.reserve(boundary.size());
  for (const auto& [key, e] : boundary) from[e.a].push_back(&e);
  // Hierholzer's algorithm: walk unused edges; at a dead end, the walked edge joins the circuit.
  std::vector<const BoundaryEdge*> stack, circuit;
  circuit.reserve(boundary.size());
  Key at = boundary.begin()->second.a;
  while (true) {
    auto it = from.find(at);
    if (it != from.end() && !it->second.empty()) {
      const BoundaryEdge* e = it->second.back();
      it->second.pop_back();
      stack.push_back(e);
      at = e->b;
    } else if (!stack.empty()) {
      circuit.push_back(stack.back());
      stack.pop_back();
      at = circuit.back()->a;
    } else {
      break;
    }
  }
  if (circuit.size() != boundary.size()) return std::nullopt;  // more than one loop: a hole
  std::reverse(circuit.begin(), circuit.end());
  std::vector<BoundaryEdge> loop;
  loop.reserve(circuit.size());
  float twice = 0;
  for (std::size_t i = 0; i < circuit.size(); ++i) {
    const BoundaryEdge* e = circuit[i];
    if (e->b != circuit[(i + 1) % circuit.size()]->a) return std::nullopt;  // not closed
    twice += e->pa.x() * e->pb.y() - e->pb.x() * e->pa.y();
    loop.push_back(*e);
  }
  if (std::abs(0.5f * twice - area) > 1e-3f * std::abs(area) + 1e-2f) return std::nullopt;
  return loop;
}

// The corners of one region's facets numbered 0, 1, ... in the order first met.
class RegionCorners {
 public:
  int operator()(const Key& k) { return ids_.try_emplace(k, int(ids_.size())).first->second; }
  int size() const { return int(ids_.size()); }

 private:
  std::unordered_map<Key, int, KeyHash> ids_;
};

// The edge of facet `f` (polygon `p`) from corner i to the next, as a boundary edge.
BoundaryEdge facetEdge(const Facet& f, const ShadedPolygon& p, std::size_t i,
                       RegionCorners& corners) {
  const std::size_t j = (i + 1) % p.points.size();
  const char inner = i < p.inner_edge.size() ? p.inner_edge[i] : 0;
  return {f.keys[i], f.keys[j],          p.points[i],       p.points[j],
          inner,     corners(f.keys[i]), corners(f.keys[j])};
}

// Adds facet `f` (its polygon `p`) to `boundary`: its edges shared with the region leave it,
// the others join it. False when an edge runs the same way as one of the region's (the facets
// would overlap).
bool addEdges(Boundary& boundary, const Facet& f, const ShadedPolygon& p, RegionCorners& corners) {
  const std::size_t n = p.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (f.keys[i] == f.keys[j]) continue;
    const EdgeKey key = edgeKey(f.keys[i], f.keys[j]);
    const auto it = boundary.find(key);
    if (it != boundary.end()) {
      if (it->second.a == f.keys[i]) return false;
      boundary.erase(it);
    } else {
      boundary.emplace(key, facetEdge(f, p, i, corners));
    }
  }
  return true;
}

// Whether adding facet `f` (polygon `p`) to the region of `boundary` (one closed loop) leaves
// one closed loop of the area `area` (the facets' sum), without changing `boundary`: the test
// of addEdges and then loopOf on a copy, without the copy. The edges that would leave the
// boundary and those that would join it follow addEdges step by step; the rest is the
// boundary's. One loop: the edges are connected through their corners (a region's boundary
// enters every corner as often as it leaves it, so connected edges are one Euler circuit).
class GrowthTest {
 public:
  enum Result { Grows, Overlaps, NotOneLoop };

  Result operator()(const Boundary& boundary, const Facet& f, const ShadedPolygon& p, float area,
                    RegionCorners& corners) {
    removed_.clear();
    added_.clear();
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      if (f.keys[i] == f.keys[j]) continue;
      const EdgeKey key = edgeKey(f.keys[i], f.keys[j]);
      const auto mine =
          std::find_if(added_.begin(), added_.end(), [&](const auto& e) { return e.first == key; });
      if (mine != added_.end()) {
        if (mine->second.a == f.keys[i]) return Overlaps;
        added_.erase(mine);
        continue;
      }
      const auto it = boundary.find(key);
      if (it != boundary.end() &&
          std::find(removed_.begin(), removed_.end(), key) == removed_.end()) {
        if (it->second.a == f.keys[i]) return Overlaps;
        removed_.push_back(key);
      } else {
        added_.emplace_back(key, facetEdge(f, p, i, corners));
      }
    }
    if (removed_.size() == boundary.size() && added_.empty()) return NotOneLoop;  // none left
    // Connected through their corners: union-find over the region's corner numbers.
    parent_.resize(std::size_t(corners.size()));
    for (std::size_t k = 0; k < parent_.size(); ++k) parent_[k] = int(k);
    float twice = 0;
    int first = -1;
    const auto join = [&](const BoundaryEdge& e) {
      twice += e.pa.x() * e.pb.y() - e.pb.x() * e.pa.y();
      parent_[std::size_t(root(e.ia))] = root(e.ib);
      if (first < 0) first = e.ia;
    };
    for (const auto& [key, e] : boundary) {
      if (std::find(removed_.begin(), removed_.end(), key) == removed_.end()) join(e);
    }
    for (const auto& [key, e] : added_) join(e);
    const int r = root(first);
    for (const auto& [key, e] : boundary) {
      if (root(e.ia) != r && std::find(removed_.begin(), removed_.end(), key) == removed_.end())
        return NotOneLoop;  // more than one loop: a hole
    }
    for (const auto& [key, e] : added_) {
      if (root(e.ia) != r) return NotOneLoop;
    }
    return std::abs(0.5f * twice - area) > 1e-3f * std::abs(area) + 1e-2f ? NotOneLoop : Grows;
  }

 private:
  int root(int k) {
    while (parent_[std::size_t(k)] != k) {
      parent_[std::size_t(k)] = parent_[std::size_t(parent_[std::size_t(k)])];
      k = parent_[std::size_t(k)];
    }
    return k;
  }

  std::vector<EdgeKey> removed_;
  std::vector<std::pair<EdgeKey, BoundaryEdge>> added_;
  std::vector<int> parent_;
};

// The polygon of a region's boundary loop, without the corners on a straight line between
// edges of the same kind.
void setOutline(ShadedPolygon& out, const std::vector<BoundaryEdge>& loop) {
  std::vector<Eigen::Vector2f> pts;
  std::vector<char> inner;
  for (const BoundaryEdge& e : loop) {
    pts.push_back(e.pa);
    inner.push_back(e.inner);
  }
  bool removed = true;
  while (removed && pts.size() > 3) {
    removed = false;
    for (std::size_t i = 0; i < pts.size() && pts.size() > 3; ++i) {
      const std::size_t h = (i + pts.size() - 1) % pts.size();
      const std::size_t j = (i + 1) % pts.size();
      if (inner[h] != inner[i]) continue;
      const Eigen::Vector2f ac = pts[j] - pts[h];
      const float len = ac.norm();
      if (!(len > 0)) continue;
      const Eigen::Vector2f ab = pts[i] - pts[h];
      const float off = std::abs(ac.x() * ab.y() - ac.y() * ab.x()) / len;
      if (off > 1e-3f || ab.dot(ac) < 0 || ab.squaredNorm() > ac.squaredNorm()) continue;
      pts.erase(pts.begin() + std::ptrdiff_t(i));
      inner.erase(inner.begin() + std::ptrdiff_t(i));
      removed = true;
      --i;
    }
  }
  out.points = std::move(pts);
  out.inner_edge = std::move(inner);
}

// Replaces the facets [first, last) of one solid by the regions they join into.
void mergeRun(const std::vector<ShadedPolygon>& facets, std::size_t first, std::size_t last,
              float tol, std::vector<ShadedPolygon>& out) {
  const std::size_t n = last - first;
  std::vector<Facet> info;
  info.reserve(n);
  for (std::size_t k = first; k < last; ++k) info.push_back(facetOf(facets[k]));
  std::unordered_map<EdgeKey, std::vector<std::size_t>, EdgeKeyHash> by_edge;
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<Key>& keys = info[k].keys;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const Key& a = keys[i];
      const Key& b = keys[(i + 1) % keys.size()];
      if (a != b) by_edge[edgeKey(a, b)].push_back(k);
    }
  }
  std::vector<char> taken(n, 0);
  GrowthTest grows;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (taken[seed]) continue;
    const ShadedPolygon& s = facets[first + seed];
    std::vector<std::size_t> members{seed};
    std::vector<const Facet*> member_info{&info[seed]};
    std::vector<const ShadedPolygon*> member_polys{&s};
    taken[seed] = 1;
    Boundary boundary;
    RegionCorners corners;
    float area = info[seed].area;
    std::optional<Fill> fill;
    bool joined = addEdges(boundary, info[seed], s, corners);
    std::deque<std::size_t> queue;
    std::vector<char> tried(n, 0);
    const auto enqueue = [&](std::size_t k) {
      for (std::size_t i = 0; i < info[k].keys.size(); ++i) {
        const Key& a = info[k].keys[i];
        const Key& b = info[k].keys[(i + 1) % info[k].keys.size()];
        if (a == b) continue;
        for (const std::size_t m : by_edge[edgeKey(a, b)]) {
          if (!taken[m] && !tried[m]) {
            tried[m] = 1;
            queue.push_back(m);
          }
        }
      }
    };
    if (joined) enqueue(seed);
    // Facets turned down (they would have made a hole, or do not fit yet): tried again once the
    // queue is empty, as long as the region still grows.
    std::vector<std::size_t> later;
    bool grew = false;
    while (true) {
      if (queue.empty()) {
        if (!grew || later.empty()) break;
        queue.assign(later.begin(), later.end());
        later.clear();
        grew = false;
      }
      const std::size_t c = queue.front();
      queue.pop_front();
      if (taken[c]) continue;
      if (facets[first + c].radial != s.radial) continue;  // another surface of the solid
      const GrowthTest::Result r =
          grows(boundary, info[c], facets[first + c], area + info[c].area, corners);
      if (r == GrowthTest::Overlaps) continue;
      if (r == GrowthTest::NotOneLoop) {
        later.push_back(c);
        continue;
      }
      member_info.push_back(&info[c]);
      member_polys.push_back(&facets[first + c]);
      // A sphere part's faces have its one gradient: any of them join. Flat facets join a flat
      // region of the seed's colour when theirs is within the tolerance of it (no refit over
      // every member: a loaded mesh's side is thousands of flat facets).
      const ShadedPolygon& cand = facets[first + c];
      const bool flat = !s.gradient && s.stops.empty() && !cand.gradient && cand.stops.empty() &&
                        (!fill || !fill->gradient);
      std::optional<Fill> f;
      if (s.radial || (flat && maxDiff(cand.color, s.color) <= tol)) {
        f.emplace();
        f->color = s.color;
      } else if (!flat) {
        f = fitFill(member_info, member_polys, tol);
      }
      if (!f) {
        member_info.pop_back();
        member_polys.pop_back();
        tried[c] = 0;  // another facet joining later may make it fit
        continue;
      }
      grew = true;
      members.push_back(c);
      taken[c] = 1;
      addEdges(boundary, info[c], facets[first + c], corners);
      area += info[c].area;
      fill = std::move(f);
      enqueue(c);
    }
    if (members.size() == 1) {
      out.push_back(s);
      continue;
    }
    // The boundary as it was when the last facet joined: the loop that test found.
    const std::vector<BoundaryEdge> loop = *loopOf(boundary, area);
    ShadedPolygon merged;
    merged.hull = s.hull;
    merged.opaque = s.opaque;
    merged.mesh = s.mesh;
    merged.depth = std::numeric_limits<float>::infinity();
    for (const std::size_t m : members) {
      merged.depth = std::min(merged.depth, facets[first + m].depth);
    }
    setOutline(merged, loop);
    merged.color = fill->color;
    merged.radial = s.radial;
    if (fill->gradient || s.radial) {
      merged.gradient = fill->gradient;
      if (fill->gradient) {
        merged.from = fill->from;
        merged.to = fill->to;
        merged.from_color = fill->stops.front().color;
        merged.to_color = fill->stops.back().color;
        if (fill->stops.size() > 2) merged.stops = std::move(fill->stops);
      }
      // The mean colour, by area.
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      double weight = 0;
      for (const std::size_t m : members) {
        const Color& c = facets[first + m].color;
        const double w = std::abs(double(info[m].area));
        sum += w * Eigen::Vector4d(c.r, c.g, c.b, c.a);
        weight += w;
      }
      if (weight > 0) {
        sum /= weight;
        merged.color = {float(sum[0]), float(sum[1]), float(sum[2]), float(sum[3])};
      }
    }
    out.push_back(std::move(merged));
  }
}

}  // namespace

namespace {

bool sameSolid(const ShadedPolygon& a, const ShadedPolygon& b) {
  return a.mesh == b.mesh && a.hull == b.hull && a.opaque == b.opaque;
}

struct Box {
  Eigen::Vector2f lo{1e30f, 1e30f}, hi{-1e30f, -1e30f};
  void add(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool overlaps(const Box& b) const {
    return lo.x() <= b.hi.x() && b.lo.x() <= hi.x() && lo.y() <= b.hi.y() && b.lo.y() <= hi.y();
  }
};

// The pixels a polygon may touch: its corners' box grown by a pixel (the backend grows faces
// by a third of a pixel and anti-aliases their edges).
Box boxOf(const ShadedPolygon& p) {
  Box b;
  for (const Eigen::Vector2f& x : p.points) {
    b.lo = b.lo.cwiseMin(x);
    b.hi = b.hi.cwiseMax(x);
  }
  b.lo.array() -= 1.0f;
  b.hi.array() += 1.0f;
  return b;
}

// Whether two convex polygons share more than their edges (a separating axis among their
// edges' normals, with a hundredth of a pixel to spare, says they do not).
bool interiorsMeet(const ShadedPolygon& a, const ShadedPolygon& b) {
  const auto separated = [](const ShadedPolygon& p, const ShadedPolygon& q) {
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2f e = p.points[(i + 1) % n] - p.points[i];
      const Eigen::Vector2f axis(-e.y(), e.x());
      if (!(axis.squaredNorm() > 1e-12f)) continue;
      const Eigen::Vector2f u = axis.normalized();
      float p0 = 1e30f, p1 = -1e30f, q0 = 1e30f, q1 = -1e30f;
      for (const Eigen::Vector2f& x : p.points)
        p0 = std::min(p0, x.dot(u)), p1 = std::max(p1, x.dot(u));
      for (const Eigen::Vector2f& x : q.points)
        q0 = std::min(q0, x.dot(u)), q1 = std::max(q1, x.dot(u));
      if (p1 <= q0 + 0.01f || q1 <= p0 + 0.01f) return true;
    }
    return false;
  };
  return !separated(a, b) && !separated(b, a);
}

// Whether facet `k` (its pixel box `box`) overlaps one of `group` (convex polygons, from
// shadedSolids): those whose boxes meet its box, by their polygons; after `budget` polygon
// tests, as if they did.
bool overlapsGroup(const std::vector<ShadedPolygon>& facets, const std::vector<std::size_t>& group,
                   std::size_t k, const Box& box, std::size_t& budget) {
  for (const std::size_t m : group) {
    if (!boxOf(facets[m]).overlaps(box)) continue;
    if (budget == 0 || --budget == 0) return true;
    if (interiorsMeet(facets[m], facets[k])) return true;
  }
  return false;
}

// The drawing order with the facets of one solid brought together: where the depth order cuts
// solids that cross, it walks the pieces of one solid and another in turns, also where they are
// far apart on screen. A facet moves back to the last group of its solid when it overlaps
// nothing drawn since (on screen, by boxes), so the picture is the same. Groups of indices.
std::vector<std::vector<std::size_t>> gathered(const std::vector<ShadedPolygon>& facets) {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < facets.size(); ++k) {
    const Box box = boxOf(facets[k]);
    std::size_t into = groups.size();
    std::size_t budget = 2000;  // polygon tests per facet
    for (std::size_t g = groups.size(); g-- > 0;) {
      if (sameSolid(facets[groups[g].front()], facets[k]) &&
          facets[groups[g].back()].radial == facets[k].radial) {
        into = g;
        break;
      }
      if (boxes[g].overlaps(box) && overlapsGroup(facets, groups[g], k, box, budget)) break;
    }
    if (into == groups.size()) {
      groups.emplace_back();
      boxes.emplace_back();
    }
    groups[into].push_back(k);
    boxes[into].add(box);
  }
  return groups;
}

// The facets of one group with the corners of their neighbours that lie on their edges added
// to those edges (where the depth order cut a facet, its neighbour's edge runs along two
// pieces): so neighbours share whole edges.
std::vector<ShadedPolygon> withSharedCorners(const std::vector<ShadedPolygon>& facets,
                                             const std::vector<std::size_t>& group) {
  constexpr float cell = 8.0f;
  using Cell = std::pair<int, int>;
  std::map<Cell, std::vector<Eigen::Vector2f>> grid;
  std::set<Key> seen;
  const auto cellOf = [&](const Eigen::Vector2f& x) {
    return Cell{int(std::floor(x.x() / cell)), int(std::floor(x.y() / cell))};
  };
  for (const std::size_t k : group) {
    for (const Eigen::Vector2f& x : facets[k].points) {
      if (seen.insert(keyOf(x)).second) grid[cellOf(x)].push_back(x);
    }
  }
  std::vector<ShadedPolygon> out;
  out.reserve(group.size());
  for (const std::size_t k : group) {
    const ShadedPolygon& f = facets[k];
    ShadedPolygon p = f;
    p.points.clear();
    p.inner_edge.clear();
    const std::size_t n = f.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2f& a = f.points[i];
      const Eigen::Vector2f& b = f.points[(i + 1) % n];
      const char inner = i < f.inner_edge.size() ? f.inner_edge[i] : 0;
      p.points.push_back(a);
      p.inner_edge.push_back(inner);
      const Eigen::Vector2f d = b - a;
      const float len2 = d.squaredNorm();
      if (!(len2 > 1e-8f)) continue;
      std::vector<std::pair<float, Eigen::Vector2f>> on;
      const Cell c0 = cellOf(a.cwiseMin(b)), c1 = cellOf(a.cwiseMax(b));
      for (int cx = c0.first; cx <= c1.first; ++cx) {
        for (int cy = c0.second; cy <= c1.second; ++cy) {
          const auto it = grid.find({cx, cy});
          if (it == grid.end()) continue;
          for (const Eigen::Vector2f& x : it->second) {
            const float t = (x - a).dot(d) / len2;
            if (t <= 1e-4f || t >= 1 - 1e-4f) continue;
            const Eigen::Vector2f off = x - (a + t * d);
            if (off.squaredNorm() > 1e-6f) continue;  // a thousandth of a pixel
            on.emplace_back(t, x);
          }
        }
      }
      std::sort(on.begin(), on.end(),
                [](const auto& u, const auto& v) { return u.first < v.first; });
      for (const auto& [t, x] : on) {
        p.points.push_back(x);
        p.inner_edge.push_back(inner);
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::vector<ShadedPolygon> mergeSolidFacets(const std::vector<ShadedPolygon>& facets,
                                            float tolerance) {
  std::vector<ShadedPolygon> out;
  out.reserve(facets.size());
  for (const std::vector<std::size_t>& group : gathered(facets)) {
    if (group.size() == 1) {
      out.push_back(facets[group.front()]);
      continue;
    }
    const std::vector<ShadedPolygon> run = withSharedCorners(facets, group);
    mergeRun(run, 0, run.size(), tolerance, out);
  }
  return out;
}

}  // namespace kinviz::render
