#include "app/eval/eval_terms.hpp"

#include <cstdio>
#include <vector>

#include "app/cli/args.hpp"
#include "app/eval/eval_text.hpp"
#include "kinematics/motion/did_you_mean.hpp"

namespace kinviz {

namespace {

constexpr double kDegree = 180.0 / 3.14159265358979323846;
constexpr std::size_t kLabel = 32;  // the terms' label column

}  // namespace

TermsRequest termsRequest(const Model& model, const std::string& name) {
  TermsRequest r;
  r.on = true;
  r.point = model.pointIndex(name);
  if (r.point >= 0) {
    r.frame = model.points[std::size_t(r.point)].frame;
    return r;
  }
  r.frame = model.frameIndex(name);
  if (r.frame >= 0) return r;
  std::vector<std::string> names;
  for (const Point& p : model.points) names.push_back(p.name);
  for (const Frame& f : model.frames) names.push_back(f.name);
  throw UsageError("option --relative-to: '" + name +
                   "' is neither a point nor a frame of the scene, expected one of its points or "
                   "frames" +
                   didYouMean(name, names));
}

TermsBase termsBase(const Model& model, const Data& data, const TermsRequest& request, int point) {
  TermsBase b;
  if (request.frame < 0) {
    b.frame = model.points[std::size_t(point)].frame;
    return b;
  }
  b.frame = request.frame;
  if (request.point >= 0) b.A_r_AB = pointInFrame(model, data, request.point);
  return b;
}

bool termsShown(const Model& model, const TermsRequest& request, int point) {
  return request.frame == 0 || model.points[std::size_t(point)].frame != 0;
}

std::string termsBaseName(const Model& model, const TermsRequest& request, int) {
  return request.point >= 0 ? model.points[std::size_t(request.point)].name : "origin";
}

void appendEvalTermsText(std::ostream& os, const Model& m, const Data& data,
                         const TermsRequest& request, int in, const TextStyle& style) {
  if (!request.on) return;
  const Eigen::Matrix3d R_FI = frameState(m, data, in).R_IN.transpose();
  const double ang = style.degrees ? kDegree : 1.0;
  const std::string deg = style.degrees ? "deg" : "rad";
  const std::string& F = m.frames[std::size_t(in)].name;
  const auto row = [&](const std::string& label, const Eigen::Vector3d& I_v) {
    os << "    " << textLabel(label, kLabel - 4) << textVec(R_FI * I_v) << "\n";
  };
  if (!m.points.empty()) {
    os << "\nterms of the point velocities and accelerations (in " << F << ")\n"
       << "  v_Q = v_B + omega x r_BQ + v_rel\n"
       << "  a_Q = a_B + alpha x r_BQ + omega x (omega x r_BQ) + 2 omega x v_rel + a_rel\n"
       << "  (omega, alpha of the body; v_rel, a_rel as seen in the body; the first three\n"
       << "  acceleration terms are the transport acceleration)\n";
  }
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    if (!termsShown(m, request, int(i))) continue;
    const TermsBase base = termsBase(m, data, request, int(i));
    const PointTerms t = pointTerms(m, data, base, int(i));
    os << "  " << m.points[i].name << ": body " << m.frames[std::size_t(base.frame)].name
       << ", base point B = " << termsBaseName(m, request, int(i))
       << (t.relative_computed ? "" : " (v_rel, a_rel as the remainders of the totals)") << "\n";
    row("r_BQ", t.r);
    row("omega (" + deg + "/s)", ang * t.omega);
    row("alpha (" + deg + "/s^2)", ang * t.alpha);
    row("v_B", t.v_base);
    row("+ omega x r_BQ", t.omega_x_r);
    row("+ v_rel", t.v_rel);
    row("= v_Q", t.v);
    row("a_B", t.a_base);
    row("+ alpha x r_BQ", t.alpha_x_r);
    row("+ omega x (omega x r_BQ)", t.centripetal);
    row("(= transport)", t.transport());
    row("+ 2 omega x v_rel", t.coriolis);
    row("+ a_rel", t.a_rel);
    row("= a_Q", t.a);
  }
  for (const EulerJoint& j : eulerJoints(m)) {
    const JointEulerRates e = jointEulerRates(m, data, j);
    std::string names;
    for (int k = 0; k < 3; ++k)
      names += (k ? " " : "") + m.coordinates[std::size_t(j.coordinates[std::size_t(k)])].name;
    const std::string& B = m.frames[std::size_t(j.frame)].name;
    os << "\neuler rates of " << B << ": omega = E(q) q' relative to "
       << m.frames[std::size_t(m.frames[std::size_t(j.frame)].parent_frame)].name << " (columns "
       << names << ")\n";
    appendTextBlock(os, "  E in I", e.E_I, kLabel);
    appendTextBlock(os, "  E in " + B, e.E_B, kLabel);
    os << "  " << textLabel("det E", kLabel - 2) << textNumber(e.det) << "\n";
    if (e.invertible) {
      appendTextBlock(os, "  E^-1 in I", e.E_I_inverse, kLabel);
      appendTextBlock(os, "  E^-1 in " + B, e.E_B_inverse, kLabel);
    } else {
      os << "  " << textLabel("E^-1", kLabel - 2) << "none (gimbal lock: det E = 0)\n";
    }
    os << "  " << textLabel("E q' in I (" + deg + "/s)", kLabel - 2) << textVec(ang * e.I_omega_rel)
       << "\n"
       << "  " << textLabel("E q' in " + B + " (" + deg + "/s)", kLabel - 2)
       << textVec(ang * e.B_omega_rel) << "\n";
  }
  if (m.hasInertia() && m.loops.empty()) {
    DynamicsData scratch(m);
    const DynamicsTerms d = dynamicsTerms(m, data, scratch);
    os << "\nequations of motion: tau = M(q) q'' + C(q, q') q' + G(q) + D q'\n";
    appendTextBlock(os, "  M(q)", d.M, kLabel);
    char head[96];
    std::snprintf(head, sizeof head, "%12s %12s %12s %12s %12s", "M q''", "C q'", "G(q)", "D q'",
                  "tau");
    os << "  " << textLabel("", kLabel - 2) << " " << head << "\n";
    for (std::size_t k = 0; k < m.coordinates.size(); ++k) {
      const auto K = Eigen::Index(k);
      os << "  " << textLabel(m.coordinates[k].name, kLabel - 2) << " " << textNumber(d.M_qdd(K))
         << " " << textNumber(d.C_qd(K)) << " " << textNumber(d.G(K)) << " "
         << textNumber(d.D_qd(K)) << " " << textNumber(d.tau(K)) << "\n";
    }
  }
}

}  // namespace kinviz
