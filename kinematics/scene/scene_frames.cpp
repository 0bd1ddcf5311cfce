#include "kinematics/scene/scene_frames.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/joints/planar_spherical_free.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readFrames(const YAML::Node& root, std::vector<FrameDescription>& out, const YamlReader& r) {
  const YAML::Node node = root[kFramesKey];
  if (!node) return;
  if (!node.IsSequence()) r.fail(node, "frames must be a list of frames");
  for (const auto& f : node) {
    r.checkKeys(f, {"name", "label", "parent", "position", "rotation", "joint", kFrameDynamicsKey},
                "frame");
    out.push_back({});
    FrameDescription& d = out.back();
    d.at = yamlLocation(f);
    d.name = r.name(r.require(f, "name", "frame"), "frame name");
  }
  std::size_t k = 0;
  for (const auto& f : node) {
    FrameDescription& d = out[k++];
    const std::string& frame = d.name.text;
    d.parent = r.optionalName(f["parent"], "frame parent");
    d.label = r.optionalLabel(f["label"], "frame label");
    d.position = r.optionalVec3(f["position"], "frame '" + frame + "' position");
    if (f["rotation"]) d.rotation = r.rotation(f["rotation"], "frame '" + frame + "' rotation");
    d.joint = readJoint(f, frame, r);
    readFrameInertia(f, d, r);
  }
}

void buildFrames(const std::vector<FrameDescription>& frames, BuildContext& b) {
  Model& m = b.scene.model;
  Frame inertial;
  inertial.name = "I";
  inertial.label = "I";
  m.frames.push_back(inertial);
  // Frames may be listed in any order: each is placed after its parent (a cycle is an error).
  const std::vector<FrameDescription>& pending = frames;
  const std::size_t n = pending.size();
  // Every name a parent may refer to, with the frame that brings it (intermediate frames come
  // with the frame whose joint adds them); n stands for I.
  std::unordered_map<std::string, std::size_t> owner{{"I", n}};
  std::set<std::string> names{"I"};
  for (std::size_t k = 0; k < n; ++k) {
    const FrameDescription& f = pending[k];
    if (!names.insert(f.name.text).second)
      b.fail(f.name.at, "duplicate frame name '" + f.name.text + "'");
    owner[f.name.text] = k;
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (const std::string& inter :
         intermediateFrameNames(pending[k].name.text, pending[k].joint)) {
      if (!names.insert(inter).second)
        b.fail(pending[k].joint.at, "joint of frame '" + pending[k].name.text +
                                        "' adds the intermediate frame '" + inter +
                                        "', which is also the name of a declared frame; rename "
                                        "that frame");
      owner[inter] = k;
    }
  }
  // The placement order is that of repeated scans in file order that place every frame whose
  // parent is placed: scan(f) = scan(parent), plus one when the parent comes later in the file.
  // Computed along the parent chains in linear time; unknown parents fail in the first scan,
  // frames not reachable from I (a cycle) after all others.
  constexpr long kUnknownParent = 1, kUnreached = std::numeric_limits<long>::max();
  std::vector<std::size_t> parent(n, n);
  std::vector<bool> unknown(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (!pending[k].parent) continue;
    const auto it = owner.find(pending[k].parent->text);
    if (it == owner.end()) {
      unknown[k] = true;
    } else {
      parent[k] = it->second;
    }
  }
  std::vector<long> scan(n, 0);  // 0: not yet known
  std::vector<bool> on_walk(n, false);
  std::vector<std::size_t> walk;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t cur = k;
    walk.clear();
    while (scan[cur] == 0 && !on_walk[cur] && !unknown[cur] && parent[cur] != n) {
      on_walk[cur] = true;
      walk.push_back(cur);
      cur = parent[cur];
    }
    if (scan[cur] == 0) {
      if (unknown[cur]) {
        scan[cur] = kUnknownParent;  // fails when reached, in the first scan
      } else if (parent[cur] == n) {
        scan[cur] = 1;
      } else {
        scan[cur] = kUnreached;  // on a cycle
      }
    }
    for (auto w = walk.rbegin(); w != walk.rend(); ++w) {
      if (*w == cur && scan[cur] != 0) continue;
      const long ps = unknown[parent[*w]] ? kUnreached : scan[parent[*w]];
      scan[*w] = ps == kUnreached ? kUnreached : ps + (parent[*w] > *w ? 1 : 0);
    }
    for (const std::size_t w : walk) on_walk[w] = false;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t lhs, std::size_t rhs) { return scan[lhs] < scan[rhs]; });
  std::unordered_map<std::string, int> frame_index{{"I", 0}};
  for (const std::size_t k : order) {
    const FrameDescription& f = pending[k];
    if (unknown[k]) {
      const std::string& parent_name = f.parent->text;
      std::vector<std::string> all;
      for (const auto& nm : names)
        if (nm != f.name.text) all.push_back(nm);
      b.fail(f.parent->at, "frame '" + f.name.text + "' has parent '" + parent_name +
                               "', which is not a frame" + didYouMean(parent_name, all));
    }
    if (scan[k] == kUnreached) {
      std::string cycle;
      std::size_t first = n;
      for (std::size_t u = 0; u < n; ++u) {
        if (scan[u] != kUnreached) continue;
        if (first == n) first = u;
        cycle += (cycle.empty() ? "'" : ", '") + pending[u].name.text + "'";
      }
      b.fail(pending[first].parent->at, "frames " + cycle + " form a cycle of parents");
    }
    const int parent_frame = frame_index.at(f.parent ? f.parent->text : "I");
    Frame frame;
    frame.name = f.name.text;
    frame.label = f.label ? f.label->text : frame.name;
    frame.parent_frame = parent_frame;
    const Eigen::Vector3d r = f.position
                                  ? b.vec3(*f.position, "frame '" + frame.name + "' position")
                                  : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R = f.rotation
                                  ? b.rotation(*f.rotation, "frame '" + frame.name + "' rotation")
                                  : Eigen::Matrix3d::Identity();
    const std::size_t before = m.frames.size();
    addJoint(f.joint, frame, m.frames[parent_frame].node, R, r, b);
    for (std::size_t i = before; i < m.frames.size(); ++i) frame_index[m.frames[i].name] = int(i);
    frame_index[frame.name] = int(m.frames.size());
    m.frames.push_back(frame);
  }
}

}  // namespace kinviz
