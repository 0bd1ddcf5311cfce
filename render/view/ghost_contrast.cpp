#include "render/view/ghost_contrast.hpp"

#include <algorithm>
#include <cmath>

#include "render/solids/solid_polygons.hpp"

namespace kinviz::render {
namespace {

float linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

Color over(const Color& color, float alpha, const Color& background) {
  return {background.r + alpha * (color.r - background.r),
          background.g + alpha * (color.g - background.g),
          background.b + alpha * (color.b - background.b), 1.0f};
}

}  // namespace

float lightness(const Color& c) {
  const float y = 0.2126f * linear(std::clamp(c.r, 0.0f, 1.0f)) +
                  0.7152f * linear(std::clamp(c.g, 0.0f, 1.0f)) +
                  0.0722f * linear(std::clamp(c.b, 0.0f, 1.0f));
  const float f = y > 216.0f / 24389.0f ? std::cbrt(y) : (24389.0f / 27.0f * y + 16.0f) / 116.0f;
  return 116.0f * f - 16.0f;
}

float ghostOpacity(const Color& color, float alpha, const Color& background) {
  const Color white{1, 1, 1, 1};
  if (!(alpha < 1.0f) || !(alpha > 0.0f)) return alpha;
  if (background.r == white.r && background.g == white.g && background.b == white.b) return alpha;
  const float target = std::abs(lightness(over(color, alpha, white)) - lightness(white));
  const float bg = lightness(background);
  const auto contrast = [&](float k) {
    return std::abs(lightness(over(color, k, background)) - bg);
  };
  const float most = std::max(alpha, kMaxGhostOpacity);
  if (contrast(most) <= target) return most;
  // The contrast grows with the opacity (the blend moves away from the background).
  float lo = 0.0f, hi = most;
  for (int i = 0; i < 40; ++i) {
    const float mid = 0.5f * (lo + hi);
    (contrast(mid) < target ? lo : hi) = mid;
  }
  return 0.5f * (lo + hi);
}

float ghostMeshOpacity(const DrawList& list, const Mesh& mesh) {
  const Camera& cam = list.camera;
  const Eigen::Vector3f toward_eye = (cam.eye - cam.target).normalized();
  const Color lit = shadeSurface(list, mesh.color, toward_eye, mesh.pose.translation(), false);
  return ghostOpacity(lit, mesh.color.a, list.background);
}

}  // namespace kinviz::render
