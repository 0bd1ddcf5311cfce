#include "kinematics/multibody/model.hpp"

#include <algorithm>

namespace kinviz {

namespace {

template <typename T>
int indexByName(const std::vector<T>& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return it == items.end() ? -1 : int(it - items.begin());
}

}  // namespace

int Model::frameIndex(std::string_view name) const {
  return indexByName(frames, name);
}
int Model::pointIndex(std::string_view name) const {
  return indexByName(points, name);
}
int Model::coordinateIndex(std::string_view name) const {
  return indexByName(coordinates, name);
}

int Model::solvedCount() const {
  return int(std::count_if(coordinates.begin(), coordinates.end(),
                           [](const Coordinate& c) { return c.kind == MotionKind::Solved; }));
}

int Model::loopEquationCount() const {
  int n = 0;
  for (const LoopConstraint& loop : loops) n += int(loop.components.size());
  return n;
}

int Model::degreesOfFreedom() const {
  int free = 0;
  for (const Coordinate& c : coordinates)
    if (c.kind != MotionKind::Linked) ++free;
  return free - loopEquationCount();
}

bool Model::hasInertia() const {
  return std::any_of(nodes.begin(), nodes.end(),
                     [](const Node& n) { return n.inertia.mass() > 0.0; });
}

std::optional<MobileBase::Signal> MobileBase::signalByName(Kind kind, std::string_view name) {
  if (name == "x") return X;
  if (name == "y") return Y;
  if (name == "theta") return Theta;
  if (kind == Kind::DiffDrive) {
    if (name == "left_wheel") return WheelA;
    if (name == "right_wheel") return WheelB;
  } else if (kind == Kind::Ackermann) {
    if (name == "rear_left_wheel") return WheelA;
    if (name == "rear_right_wheel") return WheelB;
    if (name == "front_left_wheel") return WheelC;
    if (name == "front_right_wheel") return WheelD;
    if (name == "steer") return Steer;
    if (name == "steer_left") return SteerLeft;
    if (name == "steer_right") return SteerRight;
  } else {
    if (name == "rear_wheel") return WheelA;
    if (name == "front_wheel") return WheelB;
    if (name == "steer") return Steer;
  }
  return std::nullopt;
}

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Planar:
      return "planar";
    case JointType::Spherical:
      return "spherical";
    case JointType::Free:
      return "free";
    case JointType::Rolling:
      return "rolling";
    case JointType::RollingOnCircle:
      return "rolling_on_circle";
    case JointType::DiffDrive:
      return "diff_drive";
    case JointType::Bicycle:
      return "bicycle";
    case JointType::Ackermann:
      return "ackermann";
    case JointType::Intermediate:
      return "intermediate";
  }
  return "fixed";
}

}  // namespace kinviz
