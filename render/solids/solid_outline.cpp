#include "render/solids/solid_outline.hpp"

#include <cmath>

namespace kinviz::render {

namespace {

// Below this luminance difference an outline does not stand out from the background.
constexpr float kMinContrast = 0.18f;

}  // namespace

float luminance(const Color& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

Color solidOutlineColor(const Color& body, const Color& background) {
  const Color dark{body.r * 0.3f, body.g * 0.3f, body.b * 0.3f, body.a};
  const float bg = luminance(background);
  const bool dark_slide = bg < 0.5f;
  const bool body_stands_out = luminance(body) - bg > kMinContrast;
  if (!dark_slide || body_stands_out || std::abs(luminance(dark) - bg) > kMinContrast) return dark;
  // A light tint of the body's colour: 60% of the way to white.
  constexpr float t = 0.6f;
  return {body.r + t * (1.0f - body.r), body.g + t * (1.0f - body.g), body.b + t * (1.0f - body.b),
          body.a};
}

}  // namespace kinviz::render
