#include "render/solids/sphere_gradient.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

namespace kinviz::render {
namespace {

// The gradient's shape in the sphere's own frame (radius 1, u along the light on screen, w
// across): the focus at (focus, 0), the circle about (centre, 0) of radius `radius`, and u
// scaled by `scale` (pattern u = frame u / scale).
using GradientShape = std::array<double, 4>;  // focus, centre, radius, scale

constexpr int kBins = 48;              // of t, for the fit's measure of a shape
constexpr int kRampBins = 96;          // of t, for the stops
constexpr int kIterations = 240;       // of Nelder-Mead
constexpr std::size_t kSamples = 200;  // at most, for the fit

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// t of the gradient `s` at the frame point (u, w); -1 for a shape that is not one (the focus
// outside the circle, a scale that is not positive).
double parameterOf(const GradientShape& s, double u, double w) {
  const double qu = u / s[3] - s[0], qw = w;
  const double e = s[1] - s[0];
  const double a = e * e - s[2] * s[2];  // < 0: the focus inside the circle
  const double de = qu * e, dd = qu * qu + qw * qw;
  const double disc = de * de - a * dd;
  return std::clamp((de - std::sqrt(std::max(disc, 0.0))) / a, 0.0, 1.0);
}

bool valid(const GradientShape& s) {
  return s[2] > 0.05 && s[2] < 20.0 && s[3] > 0.2 && s[3] < 5.0 &&
         std::abs(s[1] - s[0]) < 0.98 * s[2];
}

struct FramePoint {
  double u, w, shade;
};

// How far a shape is from a function of t at the points: the RMS difference of their shades
// from the mean of the points of about the same t, plus half the widest spread there
// (so that no part of the disc is given up for the rest).
double spread(const GradientShape& s, const std::vector<FramePoint>& points) {
  if (!valid(s)) return 1e9;
  std::array<double, kBins> lo, hi, sum, sq, count;
  lo.fill(1e9);
  hi.fill(-1e9);
  sum.fill(0);
  sq.fill(0);
  count.fill(0);
  for (const FramePoint& p : points) {
    const auto k = std::size_t(std::min(kBins - 1, int(parameterOf(s, p.u, p.w) * kBins)));
    lo[k] = std::min(lo[k], p.shade);
    hi[k] = std::max(hi[k], p.shade);
    sum[k] += p.shade;
    sq[k] += p.shade * p.shade;
    count[k] += 1;
  }
  double worst = 0, squares = 0;
  for (std::size_t k = 0; k < std::size_t(kBins); ++k) {
    if (count[k] == 0) continue;
    worst = std::max(worst, hi[k] - lo[k]);
    squares += std::max(0.0, sq[k] - sum[k] * sum[k] / count[k]);
  }
  return std::sqrt(squares / double(std::max<std::size_t>(points.size(), 1))) + 0.5 * worst;
}

GradientShape nelderMead(GradientShape start, const std::vector<FramePoint>& points,
                         int iterations) {
  constexpr int n = 4;
  std::array<GradientShape, n + 1> simplex;
  std::array<double, n + 1> value;
  const GradientShape step{0.15, 0.15, 0.1, 0.05};
  for (int i = 0; i <= n; ++i) {
    simplex[std::size_t(i)] = start;
    if (i > 0) simplex[std::size_t(i)][std::size_t(i - 1)] += step[std::size_t(i - 1)];
    value[std::size_t(i)] = spread(simplex[std::size_t(i)], points);
  }
  for (int it = 0; it < iterations; ++it) {
    std::array<int, n + 1> order{0, 1, 2, 3, 4};
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return value[std::size_t(a)] < value[std::size_t(b)]; });
    std::array<GradientShape, n + 1> s;
    std::array<double, n + 1> v;
    for (int i = 0; i <= n; ++i) {
      s[std::size_t(i)] = simplex[std::size_t(order[std::size_t(i)])];
      v[std::size_t(i)] = value[std::size_t(order[std::size_t(i)])];
    }
    simplex = s;
    value = v;
    GradientShape mid{};
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k)
        mid[std::size_t(k)] += simplex[std::size_t(i)][std::size_t(k)] / n;
    const auto along = [&](double f) {
      GradientShape x;
      for (int k = 0; k < n; ++k)
        x[std::size_t(k)] =
            mid[std::size_t(k)] + f * (simplex[n][std::size_t(k)] - mid[std::size_t(k)]);
      return x;
    };
    const GradientShape reflected = along(-1.0);
    const double fr = spread(reflected, points);
    if (fr < value[0]) {
      const GradientShape expanded = along(-2.0);
      const double fe = spread(expanded, points);
      simplex[n] = fe < fr ? expanded : reflected;
      value[n] = std::min(fe, fr);
    } else if (fr < value[n - 1]) {
      simplex[n] = reflected;
      value[n] = fr;
    } else {
      const GradientShape contracted = along(0.5);
      const double fc = spread(contracted, points);
      if (fc < value[n]) {
        simplex[n] = contracted;
        value[n] = fc;
      } else {
        for (int i = 1; i <= n; ++i) {
          for (int k = 0; k < n; ++k)
            simplex[std::size_t(i)][std::size_t(k)] =
                simplex[0][std::size_t(k)] +
                0.5 * (simplex[std::size_t(i)][std::size_t(k)] - simplex[0][std::size_t(k)]);
          value[std::size_t(i)] = spread(simplex[std::size_t(i)], points);
        }
      }
    }
  }
  return simplex[std::size_t(std::min_element(value.begin(), value.end()) - value.begin())];
}

Color scaled(const Color& c, float s) {
  return {c.r * s, c.g * s, c.b * s, c.a};
}

// The shades along t as few stops: the piecewise linear function of t through kKnots knots
// (denser towards the rim, where the edge darkening bends it) nearest to the samples' shades
// in the least-squares sense; knots no sample constrains take their neighbours' line.
constexpr std::array<double, 11> kKnots{0.0, 0.15, 0.3,  0.45, 0.58, 0.7,
                                        0.8, 0.87, 0.92, 0.96, 1.0};

std::vector<std::pair<float, float>> shadeRamp(const std::vector<std::pair<double, double>>& ts) {
  constexpr int n = int(kKnots.size());
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd atb = Eigen::VectorXd::Zero(n);
  for (const auto& [t, s] : ts) {
    int k = 0;
    while (k + 2 < n && t > kKnots[std::size_t(k + 1)]) ++k;
    const double f =
        (t - kKnots[std::size_t(k)]) / (kKnots[std::size_t(k + 1)] - kKnots[std::size_t(k)]);
    const double w0 = 1 - f, w1 = f;
    ata(k, k) += w0 * w0;
    ata(k, k + 1) += w0 * w1;
    ata(k + 1, k) += w0 * w1;
    ata(k + 1, k + 1) += w1 * w1;
    atb(k) += w0 * s;
    atb(k + 1) += w1 * s;
  }
  // A little smoothness (second differences) keeps knots without samples on their neighbours'
  // line; far below the samples' weight where there are any.
  const double smooth = 1e-6 * double(std::max<std::size_t>(ts.size(), 1));
  for (int k = 1; k + 1 < n; ++k) {
    const int idx[3] = {k - 1, k, k + 1};
    const double c[3] = {1, -2, 1};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ata(idx[i], idx[j]) += smooth * c[i] * c[j];
  }
  const Eigen::VectorXd x = ata.ldlt().solve(atb);
  std::vector<std::pair<float, float>> out;
  for (int k = 0; k < n; ++k) out.emplace_back(float(kKnots[std::size_t(k)]), float(x(k)));
  return out;
}

}  // namespace

float RadialGradient::parameter(const Eigen::Vector2f& px) const {
  const Eigen::Vector2f q = linear.inverse() * (px - offset);
  const Eigen::Vector2f d = q - focus, e = centre - focus;
  const float a = e.squaredNorm() - radius * radius;
  const float de = d.dot(e);
  const float disc = de * de - a * d.squaredNorm();
  if (!(a < 0.0f)) return 0.0f;
  return std::clamp((de - std::sqrt(std::max(disc, 0.0f))) / a, 0.0f, 1.0f);
}

Color RadialGradient::colourAt(const Eigen::Vector2f& px) const {
  if (stops.empty()) return {};
  const float t = parameter(px);
  if (t <= stops.front().offset) return stops.front().color;
  for (std::size_t i = 1; i < stops.size(); ++i) {
    const GradientStop& a = stops[i - 1];
    const GradientStop& b = stops[i];
    if (t <= b.offset) {
      const float f = b.offset > a.offset ? (t - a.offset) / (b.offset - a.offset) : 1.0f;
      return {a.color.r + f * (b.color.r - a.color.r), a.color.g + f * (b.color.g - a.color.g),
              a.color.b + f * (b.color.b - a.color.b), a.color.a + f * (b.color.a - a.color.a)};
    }
  }
  return stops.back().color;
}

float sphereShade(const ScreenSphere& sphere, const Eigen::Vector2f& px) {
  Eigen::Vector2f q = (px - sphere.centre) / sphere.radius;
  if (q.squaredNorm() > 1.0f) q.normalize();
  const float nz = std::sqrt(std::max(0.0f, 1.0f - q.squaredNorm()));
  const Eigen::Vector3f n(q.x(), -q.y(), nz);  // view coordinates: y up
  const float ambient = std::clamp(sphere.ambient, 0.0f, 1.0f);
  float shade = ambient + (1.0f - ambient) * std::max(n.dot(sphere.light), 0.0f);
  if (sphere.edge_darkening) shade *= 0.75f + 0.25f * smoothstep(0.0f, 0.5f, nz);
  return shade;
}

RadialGradient sphereGradient(const ScreenSphere& sphere,
                              const std::vector<Eigen::Vector2f>& samples, float* max_error,
                              const RadialGradient* near) {
  // The frame: u along the light on screen (x right, y down), w across.
  Eigen::Vector2f u_dir(sphere.light.x(), -sphere.light.y());
  const float lateral = u_dir.norm();
  u_dir = lateral > 1e-4f ? Eigen::Vector2f(u_dir / lateral) : Eigen::Vector2f(1, 0);
  const Eigen::Vector2f w_dir(-u_dir.y(), u_dir.x());
  std::vector<FramePoint> points;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / kSamples);
  for (std::size_t i = 0; i < samples.size(); i += stride) {
    const Eigen::Vector2f d = (samples[i] - sphere.centre) / sphere.radius;
    points.push_back({d.dot(u_dir), d.dot(w_dir), sphereShade(sphere, samples[i])});
  }
  // Start: the focus beyond the highlight, the circle a little larger than the disc (what the
  // fit finds for the usual light), twice (a restart from the best shape with a fresh simplex
  // gets Nelder-Mead out of a collapsed one); or once from the shape of a sphere nearby.
  GradientShape shape;
  if (near && near->linear.col(1).norm() > 0.0f) {
    const float scale = near->linear.col(0).norm() / near->linear.col(1).norm();
    shape = nelderMead({near->focus.x(), near->centre.x(), near->radius, scale}, points,
                       kIterations / 2);
  } else {
    shape = nelderMead({std::min(2.0 * lateral, 0.9), 0.0, 1.15, 0.94}, points, kIterations);
    shape = nelderMead(shape, points, kIterations);
  }

  RadialGradient g;
  g.focus = Eigen::Vector2f(float(shape[0]), 0.0f);
  g.centre = Eigen::Vector2f(float(shape[1]), 0.0f);
  g.radius = float(shape[2]);
  g.linear.col(0) = sphere.radius * float(shape[3]) * u_dir;
  g.linear.col(1) = sphere.radius * w_dir;
  g.offset = sphere.centre;
  std::vector<std::pair<double, double>> ts;  // (t, shade) at every sample
  ts.reserve(samples.size());
  for (const Eigen::Vector2f& p : samples)
    ts.emplace_back(double(g.parameter(p)), double(sphereShade(sphere, p)));
  for (const auto& [t, s] : shadeRamp(ts)) g.stops.push_back({t, scaled(sphere.color, s)});
  if (max_error) {
    float worst = 0;
    for (const Eigen::Vector2f& p : samples) {
      const Color want = scaled(sphere.color, sphereShade(sphere, p));
      const Color got = g.colourAt(p);
      worst = std::max(
          {worst, std::abs(want.r - got.r), std::abs(want.g - got.g), std::abs(want.b - got.b)});
    }
    *max_error = worst;
  }
  return g;
}

}  // namespace kinviz::render
