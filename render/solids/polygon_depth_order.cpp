#include "render/solids/polygon_depth_order.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kinviz::render {
namespace {

struct Plane {
  Eigen::Vector3d normal{0, 0, 1};
  double offset = 0;  // points p with normal . p + offset = 0
  double distance(const Eigen::Vector3f& p) const { return normal.dot(p.cast<double>()) + offset; }
};

// The plane of a polygon (Newell's method) and twice its area; area 0 for a degenerate one.
std::pair<Plane, double> planeOf(const WorldPolygon& poly) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
  const std::size_t k = poly.points.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::Vector3d a = poly.points[i].cast<double>();
    const Eigen::Vector3d b = poly.points[(i + 1) % k].cast<double>();
    n += a.cross(b);
    centre += a;
  }
  const double area = n.norm();
  Plane plane;
  if (area > 0) {
    plane.normal = n / area;
    plane.offset = -plane.normal.dot(centre / double(k));
  }
  return {plane, area};
}

enum Side { kOn = 0, kFront = 1, kBack = 2, kBoth = 3 };

struct Node {
  Plane plane;
  std::vector<WorldPolygon> here;  // in the plane
  int front = -1, back = -1;
};

// Splits a convex polygon by a plane into its front and back parts.
// Splits a convex polygon by a plane into its front and back parts. Each part keeps the
// inner-edge flags of the original edges; the edge along the cut is inner.
void split(const WorldPolygon& poly, const std::vector<double>& d, double eps, WorldPolygon& front,
           WorldPolygon& back) {
  front.tag = back.tag = poly.tag;
  front.group = back.group = poly.group;
  front.layer = back.layer = poly.layer;
  const std::size_t k = poly.points.size();
  const bool flags = poly.inner_edge.size() == k;
  enum { F, B, On };
  const auto sideOf = [&](double x) { return x > eps ? F : x < -eps ? B : On; };
  const auto push = [&](WorldPolygon& part, const Eigen::Vector3f& p, bool inner) {
    part.points.push_back(p);
    if (flags) part.inner_edge.push_back(inner);
  };
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    const Eigen::Vector3f& a = poly.points[i];
    const Eigen::Vector3f& b = poly.points[j];
    const int sa = sideOf(d[i]), sb = sideOf(d[j]);
    const bool f = flags && poly.inner_edge[i];
    // The edge leaving a point runs along the original edge while the next point is on the
    // same side, else along the cut.
    if (sa != B) push(front, a, sb != B ? f : (sa == F ? f : true));
    if (sa != F) push(back, a, sb != F ? f : (sa == B ? f : true));
    if ((sa == F && sb == B) || (sa == B && sb == F)) {
      const float t = float(d[i] / (d[i] - d[j]));
      const Eigen::Vector3f p = a + t * (b - a);
      push(front, p, sa == F ? true : f);
      push(back, p, sa == B ? true : f);
    }
  }
}

}  // namespace

std::vector<WorldPolygon> depthOrder(std::vector<WorldPolygon> polygons, const Camera& camera) {
  // Large polygons first: their planes split near the root, where a cut costs least.
  std::vector<std::pair<double, WorldPolygon>> sized;
  sized.reserve(polygons.size());
  double extent = 0;
  for (WorldPolygon& p : polygons) {
    if (p.points.size() < 3) continue;
    const double area = planeOf(p).second;
    if (!(area > 0)) continue;
    for (const Eigen::Vector3f& q : p.points) {
      extent = std::max(extent, double(q.cwiseAbs().maxCoeff()));
    }
    sized.emplace_back(area, std::move(p));
  }
  std::stable_sort(sized.begin(), sized.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  const double eps = 1e-6 * std::max(extent, 1.0);

  // Build without recursion: a work list of (node to fill, polygons for it).
  std::vector<Node> nodes;
  std::vector<std::pair<int, std::vector<WorldPolygon>>> work;
  {
    std::vector<WorldPolygon> all;
    all.reserve(sized.size());
    for (auto& [area, p] : sized) all.push_back(std::move(p));
    if (all.empty()) return {};
    nodes.emplace_back();
    work.emplace_back(0, std::move(all));
  }
  std::vector<double> d;
  while (!work.empty()) {
    auto [index, list] = std::move(work.back());
    work.pop_back();
    const std::size_t group = list.front().group;
    if (std::all_of(list.begin(), list.end(),
                    [&](const WorldPolygon& p) { return p.group == group; })) {
      // A leaf: one group, drawn by layer (the node's plane and children stay unused).
      std::stable_sort(list.begin(), list.end(), [](const WorldPolygon& a, const WorldPolygon& b) {
        return a.layer < b.layer;
      });
      nodes[std::size_t(index)].here = std::move(list);
      continue;
    }
    Node node;
    node.plane = planeOf(list.front()).first;
    std::vector<WorldPolygon> front, back;
    for (std::size_t i = 0; i < list.size(); ++i) {
      WorldPolygon& p = list[i];
      if (i == 0) {
        node.here.push_back(std::move(p));
        continue;
      }
      d.resize(p.points.size());
      int side = kOn;
      for (std::size_t k = 0; k < p.points.size(); ++k) {
        d[k] = node.plane.distance(p.points[k]);
        if (d[k] > eps) side |= kFront;
        if (d[k] < -eps) side |= kBack;
      }
      if (side == kOn) {
        node.here.push_back(std::move(p));
      } else if (side == kFront) {
        front.push_back(std::move(p));
      } else if (side == kBack) {
        back.push_back(std::move(p));
      } else {
        WorldPolygon f, b;
        split(p, d, eps, f, b);
        if (f.points.size() >= 3) front.push_back(std::move(f));
        if (b.points.size() >= 3) back.push_back(std::move(b));
      }
    }
    if (!front.empty()) {
      node.front = int(nodes.size());
      nodes.emplace_back();
      work.emplace_back(node.front, std::move(front));
    }
    if (!back.empty()) {
      node.back = int(nodes.size());
      nodes.emplace_back();
      work.emplace_back(node.back, std::move(back));
    }
    nodes[std::size_t(index)] = std::move(node);
  }

  // Walk far side, the node's plane, near side.
  const bool ortho = camera.projection == Projection::Orthographic;
  const Eigen::Vector3d eye = camera.eye.cast<double>();
  const Eigen::Vector3d towards_eye = (camera.eye - camera.target).cast<double>().normalized();
  std::vector<WorldPolygon> out;
  struct Visit {
    int node;
    bool expanded;
  };
  std::vector<Visit> stack{{0, false}};
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    Node& node = nodes[std::size_t(v.node)];
    if (v.expanded) {
      for (WorldPolygon& p : node.here) out.push_back(std::move(p));
      continue;
    }
    const double s =
        ortho ? node.plane.normal.dot(towards_eye) : node.plane.normal.dot(eye) + node.plane.offset;
    const int near = s >= 0 ? node.front : node.back;
    const int far = s >= 0 ? node.back : node.front;
    // Pushed in reverse: far first, then the node, then near.
    if (near >= 0) stack.push_back({near, false});
    stack.push_back({v.node, true});
    if (far >= 0) stack.push_back({far, false});
  }
  return out;
}

}  // namespace kinviz::render
