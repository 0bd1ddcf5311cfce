#include "app/cli/frame_count.hpp"

#include <algorithm>
#include <cmath>

namespace kinviz {

std::optional<int> animationFrameCount(double duration, double fps) {
  if (!(duration > 0.0) || !(fps > 0.0) || !std::isfinite(duration) || !std::isfinite(fps))
    return std::nullopt;
  const double frames = std::floor(duration * fps + 1e-9);
  // The comparison happens in double, before any conversion to int can overflow.
  if (!(frames <= double(kMaxFrames))) return std::nullopt;
  return std::max(1, int(frames));
}

}  // namespace kinviz
