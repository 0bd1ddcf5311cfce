#pragma once
// How many frames an animation of a given length has, and the limits that keep that count (and
// the time of every frame) well inside int and double range (docs/limits.md).

#include <optional>

namespace kinviz {

/// Largest frame rate of `render`, `view` and the scene files' time.fps, in frames per second.
inline constexpr double kMaxFps = 1000.0;
/// Largest length of one animation in seconds (--duration, a scene's time span).
inline constexpr double kMaxDuration = 1.0e6;
/// Largest number of frames of one animation.
inline constexpr int kMaxFrames = 1'000'000;

/// floor(duration * fps) frames (at least 1; a hair of rounding, 1e-9, is forgiven so that
/// 2 s at 30 frames/s gives 60), or std::nullopt when duration or fps is not a positive finite
/// number or the count is more than kMaxFrames.
std::optional<int> animationFrameCount(double duration, double fps);

}  // namespace kinviz
