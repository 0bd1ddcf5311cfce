#include "render/draw_list/camera.hpp"

#include <cmath>

namespace kinviz::render {

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f Camera::projectionMatrix(float aspect) const {
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  const float n = near_plane, f = far_plane;
  if (projection == Projection::Orthographic) {
    const float h = half_height, w = half_height * aspect;
    p(0, 0) = 1.0f / w;
    p(1, 1) = 1.0f / h;
    p(2, 2) = -2.0f / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0f;
  } else {
    const float t = std::tan(fovy_deg * 0.5f * 3.14159265358979f / 180.0f);
    p(0, 0) = 1.0f / (aspect * t);
    p(1, 1) = 1.0f / t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0f * f * n / (f - n);
    p(3, 2) = -1.0f;
  }
  return p;
}

Eigen::Vector3f Camera::project(const Eigen::Vector3f& world, int width, int height) const {
  const Eigen::Vector4f clip =
      projectionMatrix(float(width) / float(height)) * view() * world.homogeneous();
  const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
  return {(ndc.x() * 0.5f + 0.5f) * float(width), (0.5f - ndc.y() * 0.5f) * float(height),
          ndc.z() * 0.5f + 0.5f};
}

float Camera::worldPerPixel(const Eigen::Vector3f& world, int height) const {
  if (projection == Projection::Orthographic) return 2.0f * half_height / float(height);
  const float depth = std::max((world - eye).dot((target - eye).normalized()), near_plane);
  const float t = std::tan(fovy_deg * 0.5f * 3.14159265358979f / 180.0f);
  return 2.0f * depth * t / float(height);
}

}  // namespace kinviz::render
