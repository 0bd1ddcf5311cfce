#include "render/finish/labels/label_vanishing_vector.hpp"

namespace kinviz::render {

bool vectorTooShortToLabel(const Arrow& arrow, const ScreenArrow& screen, float scale,
                           bool unlabelled_before) {
  switch (arrow.quantity) {
    case Quantity::Velocity:
    case Quantity::Acceleration:
    case Quantity::AngularVelocity:
    case Quantity::AngularAcceleration:
      break;
    default:
      return false;  // positions, frame axes and others keep their labels
  }
  const float length = screen.visible ? screen.length : 0.0f;
  return length < (unlabelled_before ? kRelabelledVectorPx : kUnlabelledVectorPx) * scale;
}

}  // namespace kinviz::render
