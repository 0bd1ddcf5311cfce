#pragma once
// The terms of the formulas `kinviz eval --terms` prints (docs/eval-json.md, "terms"):
//   points        v_Q = v_B + omega x r_BQ + v_rel and
//                 a_Q = a_B + alpha x r_BQ + omega x (omega x r_BQ) + 2 omega x v_rel + a_rel
//                 relative to a base body and point (each point's own frame and its origin by
//                 default, or --relative-to FRAME|POINT; kinematics/algorithm/point_terms.hpp)
//   euler_rates   E(q) of every Euler or Tait-Bryan joint in I and in B, its inverse where it
//                 exists (kinematics/algorithm/euler_rates.hpp)
//   dynamics      M(q), M qdd, C(q, qd) qd, G(q), D qd and tau of a scene with inertia and no
//                 loops (kinematics/dynamics/dynamics_terms.hpp)
// One walk, walkEvalTerms, feeds the JSON tree of quantities.cpp; appendEvalTermsText writes
// the same numbers as text.

#include <Eigen/Core>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/eval/eval_text.hpp"
#include "kinematics/algorithm/euler_rates.hpp"
#include "kinematics/algorithm/point_terms.hpp"
#include "kinematics/dynamics/dynamics_terms.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// What `--terms` / `--relative-to` ask for.
struct TermsRequest {
  bool on = false;
  int frame = -1;  ///< base body for every point; -1: each point's own frame
  int point = -1;  ///< base point (fixed to `frame`); -1: the base body's origin
};

/// --relative-to NAME: a point of the scene (its frame the body) or a frame (its origin);
/// throws UsageError (option --relative-to) with a suggestion otherwise.
TermsRequest termsRequest(const Model& model, const std::string& name);

/// The base of one point's decomposition at the evaluated instant (a base point located on a
/// rolling joint's carrier, its contact point, moves over the base body).
TermsBase termsBase(const Model& model, const Data& data, const TermsRequest& request, int point);

/// Whether a point has terms: every point not fixed to I (fixed to I, it has no motion to
/// split), and every point when the base body is I itself.
bool termsShown(const Model& model, const TermsRequest& request, int point);

/// The name of the base point ("origin" of the body without one).
std::string termsBaseName(const Model& model, const TermsRequest& request, int point);

/// Appends the "terms" object to the walk of quantities.cpp (its Sink interface). R_FI turns
/// the points' terms into the frame of expression; E is given in I and in B. `scratch`: the
/// dynamics working memory when the model has inertia.
template <typename Sink>
void walkEvalTerms(const Model& m, const Data& data, const TermsRequest& request,
                   const Eigen::Matrix3d& R_FI, DynamicsData* scratch, Sink& sink) {
  if (!request.on) return;
  sink.begin("terms", false);
  bool any_point = false;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    any_point = any_point || termsShown(m, request, int(i));
  if (any_point) {
    sink.begin("points", false);
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      if (!termsShown(m, request, int(i))) continue;
      const TermsBase base = termsBase(m, data, request, int(i));
      const PointTerms t = pointTerms(m, data, base, int(i));
      sink.begin(m.points[i].name, false);
      sink.text("body", m.frames[std::size_t(base.frame)].name);
      sink.text("base", termsBaseName(m, request, int(i)));
      sink.boolean("relative_computed", t.relative_computed);
      sink.vec("r", R_FI * t.r, "m");
      sink.vec("omega", R_FI * t.omega, "rad/s");
      sink.vec("alpha", R_FI * t.alpha, "rad/s²");
      sink.begin("velocity", true);
      sink.vec("base", R_FI * t.v_base, "m/s");
      sink.vec("omega_x_r", R_FI * t.omega_x_r, "m/s");
      sink.vec("relative", R_FI * t.v_rel, "m/s");
      sink.vec("total", R_FI * t.v, "m/s");
      sink.end();
      sink.begin("acceleration", true);
      sink.vec("base", R_FI * t.a_base, "m/s²");
      sink.vec("alpha_x_r", R_FI * t.alpha_x_r, "m/s²");
      sink.vec("centripetal", R_FI * t.centripetal, "m/s²");
      sink.vec("transport", R_FI * t.transport(), "m/s²");
      sink.vec("coriolis", R_FI * t.coriolis, "m/s²");
      sink.vec("relative", R_FI * t.a_rel, "m/s²");
      sink.vec("total", R_FI * t.a, "m/s²");
      sink.end();
      sink.end();
    }
    sink.end();
  }
  const std::vector<EulerJoint> joints = eulerJoints(m);
  if (!joints.empty()) {
    sink.begin("euler_rates", false);
    for (const EulerJoint& j : joints) {
      const JointEulerRates e = jointEulerRates(m, data, j);
      sink.begin(m.frames[std::size_t(j.frame)].name, false);
      sink.begin("angles", true);
      for (int k = 0; k < 3; ++k)
        sink.number(m.coordinates[std::size_t(j.coordinates[std::size_t(k)])].name, e.qd(k),
                    "rad/s");
      sink.end();
      sink.matrix("E_I", e.E_I);
      sink.matrix("E_B", e.E_B);
      sink.number("det", e.det, "");
      sink.boolean("invertible", e.invertible);
      sink.matrix("E_I_inverse", e.E_I_inverse);
      sink.matrix("E_B_inverse", e.E_B_inverse);
      sink.vec("omega_rel_I", e.I_omega_rel, "rad/s");
      sink.vec("omega_rel_B", e.B_omega_rel, "rad/s");
      sink.end();
    }
    sink.end();
  }
  if (scratch && m.loops.empty()) {
    const DynamicsTerms d = dynamicsTerms(m, data, *scratch);
    sink.begin("dynamics", false);
    sink.matrix("M", d.M);
    const auto perCoordinate = [&](const char* key, const Eigen::VectorXd& x) {
      sink.begin(key, true);
      for (std::size_t k = 0; k < m.coordinates.size(); ++k) {
        std::string unit;
        for (const Node& n : m.nodes)
          if (n.coordinate == int(k) && n.joint != AxisJoint::Fixed)
            unit = n.joint == AxisJoint::Revolute ? "N m" : "N";
        sink.number(m.coordinates[k].name, x(Eigen::Index(k)), unit);
      }
      sink.end();
    };
    perCoordinate("M_qdd", d.M_qdd);
    perCoordinate("C_qd", d.C_qd);
    perCoordinate("G", d.G);
    perCoordinate("D_qd", d.D_qd);
    perCoordinate("tau", d.tau);
    sink.end();
  }
  sink.end();
}

/// The text of the terms (nothing unless request.on). `in`: the frame of expression.
void appendEvalTermsText(std::ostream& os, const Model& m, const Data& data,
                         const TermsRequest& request, int in, const TextStyle& style);

}  // namespace kinviz
