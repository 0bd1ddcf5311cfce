#pragma once
// The two themes of a picture and their colours, one per kind of quantity (the legend explains
// them).

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

enum class Theme { Light, Dark };

/// Colours of one theme, per kind of quantity (the legend explains them).
struct Palette {
  Color background, grid, grid_axis, text, halo;
  Color position, velocity, acceleration, angular_velocity, relative_velocity;
  Color trace, icr, fixed_centrode, moving_centrode, point, pin;
  Color axis_x, axis_y, axis_z;
};

/// The palette of a theme.
const Palette& palette(Theme theme);

}  // namespace kinviz::render
