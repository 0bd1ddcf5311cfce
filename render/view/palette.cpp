#include "render/view/palette.hpp"

#include "render/view/view_parts.hpp"

namespace kinviz::render {

const Palette& palette(Theme theme) {
  static const Palette light = [] {
    Palette p;
    p.background = rgb(0xffffff);
    p.grid = rgb(0xe6e8ec);
    p.grid_axis = rgb(0xb9bec7);
    p.text = rgb(0x1c1e22);
    p.halo = rgb(0xffffff, 0.9f);
    p.position = rgb(0x2b2d31);
    p.velocity = rgb(0xe07b00);
    p.acceleration = rgb(0x8e44ad);
    p.angular_velocity = rgb(0x0f8b7d);
    p.relative_velocity = rgb(0x2f7fd1);
    p.trace = rgb(0x6c7a89);
    p.icr = rgb(0xc62828);
    p.fixed_centrode = rgb(0x2e7d32);
    p.moving_centrode = rgb(0x3949ab);
    p.point = rgb(0x1c1e22);
    p.pin = rgb(0x1c1e22);
    p.axis_x = rgb(0xd62d20);
    p.axis_y = rgb(0x2e9e44);
    p.axis_z = rgb(0x2a5bd7);
    return p;
  }();
  static const Palette dark = [] {
    Palette p;
    p.background = rgb(0x1d1f24);
    p.grid = rgb(0x2c2f36);
    p.grid_axis = rgb(0x4a4f59);
    p.text = rgb(0xeceff4);
    p.halo = rgb(0x1d1f24, 0.9f);
    p.position = rgb(0xe5e7eb);
    p.velocity = rgb(0xffa726);
    p.acceleration = rgb(0xce93d8);
    p.angular_velocity = rgb(0x4dd0c1);
    p.relative_velocity = rgb(0x64b5f6);
    p.trace = rgb(0x9aa5b1);
    p.icr = rgb(0xff6b6b);
    p.fixed_centrode = rgb(0x81c784);
    p.moving_centrode = rgb(0x8c9eff);
    p.point = rgb(0xeceff4);
    p.pin = rgb(0xeceff4);
    p.axis_x = rgb(0xff5a4e);
    p.axis_y = rgb(0x5fd17a);
    p.axis_z = rgb(0x6f9bff);
    return p;
  }();
  return theme == Theme::Light ? light : dark;
}

}  // namespace kinviz::render
