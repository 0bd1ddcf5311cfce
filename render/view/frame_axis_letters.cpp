#include "render/view/frame_axis_letters.hpp"

#include "kinematics/multibody/forward_kinematics.hpp"

namespace kinviz::render {

bool originSharedThroughout(const kinviz::Model& model, const std::vector<kinviz::Data>& instants,
                            const std::vector<int>& frames, std::size_t k, double tolerance) {
  if (k >= frames.size()) return false;
  for (const kinviz::Data& d : instants) {
    const Eigen::Vector3d o = frameState(model, d, frames[k]).I_r_ON;
    bool shared = false;
    for (std::size_t j = 0; j < k && !shared; ++j)
      shared = (frameState(model, d, frames[j]).I_r_ON - o).norm() < tolerance;
    if (!shared) return false;
  }
  return true;
}

}  // namespace kinviz::render
