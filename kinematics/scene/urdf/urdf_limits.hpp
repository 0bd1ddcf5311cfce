#pragma once
// A URDF joint's <limit lower upper> against the motion a scene gives it (docs/urdf.md,
// "Limits"): a motion that leaves [lower, upper] is a warning, not an error. The picture of a
// motion beyond a limit is still exact kinematics, and a lecture may show on purpose what the
// limit forbids (a joint turned past its stop, a URDF whose limits are placeholders); the
// warning says where and when, so that an unintended motion is not missed. Checked at every
// animation frame of the time span (and its end) for motions of t (expressions, keyframes and
// the mimic joints that follow them); simulated motions are not checked.

namespace kinviz {

struct UrdfRobot;
struct BuildContext;

/// Adds one "file:line:col: warning: ..." to b.scene.notes for each joint of `robot` whose
/// motion leaves its limits, at the first such time.
void checkUrdfLimits(const UrdfRobot& robot, BuildContext& b);

}  // namespace kinviz
