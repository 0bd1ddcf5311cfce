#pragma once
// The check of `show: velocity_sum` entries: v_Q = v_P + omega_F x r_PQ holds only when P and Q
// are both fixed on the frame F whose omega it uses (points of one rigid body). A point that
// moves relative to F (a point of another link, a slider on F) draws a triangle that does not
// close; that is a scene error at the entry.

#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_show.hpp"

namespace kinviz {

/// Samples a point's velocity relative to frame F, v_P - v_F - omega_F x (r_P - r_F), in
/// closed form at instants spread over the scene's time span; above a relative 1e-7 the point
/// is not fixed on F. Throws SceneError at `written[k]` (its `base` or `point`) for the first
/// entry of scene.show.velocity_sums that fails.
void checkVelocitySums(const Scene& scene, const std::vector<ShowDescription::VelocitySum>& written,
                       const std::string& source);

}  // namespace kinviz
