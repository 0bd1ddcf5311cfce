#include "kinematics/multibody/rolling_on_circle.hpp"

#include <sstream>

namespace kinviz {

double RollingOnCircle::centreDistance() const {
  return side == RollingSide::Outside ? circle_radius + radius : circle_radius - radius;
}

double RollingOnCircle::carrierScale() const {
  return side == RollingSide::Outside ? radius / (circle_radius + radius)
                                      : -radius / (circle_radius - radius);
}

double RollingOnCircle::spinScale() const {
  return circle_radius / centreDistance();
}

std::optional<std::string> RollingOnCircle::problem() const {
  if (!(radius > 0.0)) return std::string("radius must be greater than 0");
  if (!(circle_radius > 0.0)) return std::string("circle_radius must be greater than 0");
  if (side == RollingSide::Inside && !(radius < circle_radius)) {
    std::ostringstream os;
    os << "radius " << radius << " is not smaller than circle_radius " << circle_radius
       << ": a wheel rolling inside a circle must be smaller than it; expected radius < "
          "circle_radius (or side: outside)";
    return os.str();
  }
  return std::nullopt;
}

const char* rollingSideName(RollingSide side) {
  return side == RollingSide::Outside ? "outside" : "inside";
}

}  // namespace kinviz
