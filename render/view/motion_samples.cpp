#include "render/view/motion_samples.hpp"

#include <algorithm>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "render/view/motion_traces.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

MotionSamples sampleMotion(const kinviz::Scene& scene, const ViewOptions& options) {
  MotionSamples ms;
  const Model& m = scene.model;
  Data data(m);
  const DisplaySpec& show = scene.show;
  const int n = std::max(2, options.trace_samples);
  for (int k = 0; k < n; ++k)
    ms.times.push_back(m.start_time + (m.end_time - m.start_time) * double(k) / double(n - 1));
  TraceSampling trace_sampling;  // refined after the bounds (motion_traces.cpp)
  std::vector<std::vector<Eigen::Vector3d>> centrode_fixed(show.centrodes.size()),
      centrode_moving(show.centrodes.size());
  std::vector<std::vector<bool>> centrode_valid(show.centrodes.size());

  ms.bounds.setEmpty();
  for (std::size_t k = 0; k < ms.times.size(); ++k) {
    evaluate(m, data, ms.times[k]);
    ms.coordinate_ranges.resize(data.q.size());
    for (std::size_t i = 0; i < data.q.size(); ++i) {
      auto& [lo, hi] = ms.coordinate_ranges[i];
      lo = k == 0 ? data.q[i].v : std::min(lo, data.q[i].v);
      hi = k == 0 ? data.q[i].v : std::max(hi, data.q[i].v);
    }
    trace_sampling.times.push_back(ms.times[k]);
    trace_sampling.states.push_back(tracedStates(scene, data));
    for (std::size_t i = 0; i < show.centrodes.size(); ++i) {
      const auto [frame, rel] = show.centrodes[i];
      const NodeState ref = frameState(m, data, rel), body = frameState(m, data, frame);
      const Icr icr = relativeIcr(ref, body);
      centrode_valid[i].push_back(!icr.at_infinity && !icr.at_rest);
      centrode_fixed[i].push_back(ref.R_IN.transpose() * (icr.I_r_OC - ref.I_r_ON));
      centrode_moving[i].push_back(body.R_IN.transpose() * (icr.I_r_OC - body.I_r_ON));
    }
    if (k % 8 == 0 || k + 1 == ms.times.size()) ms.instants.push_back(data);
    if (k % 4 != 0 && k + 1 != ms.times.size()) continue;  // bounds: every 4th sample
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
      if (f == 0 && !show.frames.empty() && show.frames[0] != 0) continue;
      ms.bounds.extend(frameState(m, data, int(f)).I_r_ON);
      ms.places.push_back(f3(frameState(m, data, int(f)).I_r_ON));
    }
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      ms.bounds.extend(pointState(m, data, int(p)).I_r_OP);
      ms.places.push_back(f3(pointState(m, data, int(p)).I_r_OP));
    }
    for (const BodySpec& b : scene.bodies) {
      const NodeState s = frameState(m, data, b.frame);
      if (b.shape == BodyShape::Link) {
        const Eigen::Vector3d from = s.I_r_ON + s.R_IN * (b.offset + b.R * b.from);
        const Eigen::Vector3d to = s.I_r_ON + s.R_IN * (b.offset + b.R * b.to);
        ms.bounds.extend(from);
        ms.bounds.extend(to);
        for (int u = 0; u <= 4; ++u) ms.body_places.push_back(f3(from + (to - from) * (u / 4.0)));
      } else if (b.shape == BodyShape::Mesh && b.mesh) {
        // Its bounding box's corners, placed.
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d local{(c & 1 ? b.mesh->hi : b.mesh->lo).x(),
                                      (c & 2 ? b.mesh->hi : b.mesh->lo).y(),
                                      (c & 4 ? b.mesh->hi : b.mesh->lo).z()};
          ms.bounds.extend(Eigen::Vector3d(s.I_r_ON + s.R_IN * (b.offset + b.R * local)));
        }
        const Eigen::Vector3d mid = 0.5 * (b.mesh->lo + b.mesh->hi).cast<double>();
        ms.body_places.push_back(f3(s.I_r_ON + s.R_IN * (b.offset + b.R * mid)));
      } else {
        const double r =
            b.shape == BodyShape::Box ? 0.5 * b.size.norm() : std::max(b.size.x(), b.size.z());
        const Eigen::Vector3d c = s.I_r_ON + s.R_IN * b.offset;
        ms.body_places.push_back(f3(c));
        ms.bounds.extend(c + Eigen::Vector3d::Constant(r));
        ms.bounds.extend(c - Eigen::Vector3d::Constant(r));
      }
    }
  }
  if (ms.bounds.isEmpty()) ms.bounds.extend(Eigen::Vector3d::Zero());
  ms.characteristic = std::max(ms.bounds.diagonal().norm(), 0.5);
  storeRefinedTraces(scene, std::move(trace_sampling), ms);
  // Velocity arrow heads belong in the picture too (so nothing is clipped), unless the camera
  // fits the mechanism alone (camera fit: mechanism).
  const bool arrows = !show.scale_in_pixels && scene.camera.fit_arrows;
  for (std::size_t k = 0; k < ms.times.size() && arrows; k += 8) {
    evaluate(m, data, ms.times[k]);
    for (int p : show.velocity) {
      const PointState s = pointState(m, data, p);
      ms.bounds.extend(s.I_r_OP + s.I_v_P * show.velocity_scale * options.velocity_scale);
      ms.places.push_back(
          f3(s.I_r_OP + 0.5 * s.I_v_P * show.velocity_scale * options.velocity_scale));
      ms.places.push_back(f3(s.I_r_OP + s.I_v_P * show.velocity_scale * options.velocity_scale));
    }
  }

  // Centrodes: break where the ICR is at infinity or jumps far outside the mechanism.
  const double far = 4.0 * ms.characteristic;
  const Eigen::Vector3d centre = ms.bounds.center();
  ms.centrodes.resize(show.centrodes.size());
  for (std::size_t i = 0; i < show.centrodes.size(); ++i) {
    std::vector<Eigen::Vector3f> fixed_piece;
    std::vector<Eigen::Vector3d> moving_piece;
    for (std::size_t k = 0; k < ms.times.size(); ++k) {
      const bool ok = centrode_valid[i][k] && (centrode_fixed[i][k] - centre).norm() < far;
      if (ok) {
        fixed_piece.push_back(f3(centrode_fixed[i][k]));
        moving_piece.push_back(centrode_moving[i][k]);
      }
      if ((!ok || k + 1 == ms.times.size()) && fixed_piece.size() > 1) {
        ms.centrodes[i].fixed.push_back(fixed_piece);
        ms.centrodes[i].moving.push_back(moving_piece);
      }
      if (!ok) {
        fixed_piece.clear();
        moving_piece.clear();
      }
    }
  }
  return ms;
}

}  // namespace kinviz::render
