#pragma once
// Whether a frame's triad has its axis letters (x_B, y_B, z_B at the tips). A triad drawn
// small on screen (a vehicle seen in the whole of its path, the bicycle's 0.3 m axes at 14 px)
// is mostly its arrow heads; its letters, a text height beyond the tips, then crowd the origin,
// where the frame's name, its points and their velocities are labelled too, and push them off
// their items (onto leader lines). A textbook's overview figure names such a small frame by its
// name alone ({B}) and letters the axes in the close-up; so does kinviz: below kMinLetteredAxisPx
// the triad is drawn with its name only. The length is the axis's full length at the framing's
// target (not foreshortened), so the choice holds for a whole render (the framing is steady):
// letters do not come and go. Frames sharing an origin all along keep theirs (an Euler
// sequence's frames are told apart by them alone); a vehicle's frame that starts at the
// inertial origin does not get them for that first instant. No GL.

#include <cstddef>
#include <vector>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz::render {

/// Axes shorter than this on screen (pixels at scale 1) are not lettered: about two arrow heads
/// and a half (the letters are 16 px text).
inline constexpr float kMinLetteredAxisPx = 24.0f;

/// Whether a triad with axes `axis_px` long on screen (pixels at scale 1) gets its axis letters;
/// shared_origin: another shown frame has the same origin all along (then always).
inline bool letteredAxes(float axis_px, bool shared_origin) {
  return shared_origin || axis_px >= kMinLetteredAxisPx;
}

/// Whether the origin of frames[k] is within `tolerance` of an earlier entry's origin at every
/// one of `instants` (true when there are none).
bool originSharedThroughout(const kinviz::Model& model, const std::vector<kinviz::Data>& instants,
                            const std::vector<int>& frames, std::size_t k, double tolerance);

}  // namespace kinviz::render
