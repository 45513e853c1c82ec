#pragma once
#include <cstdint>

namespace cuefusion {

/// Colour labels of the colour map (and of Sim2D's pixel-exact class masks).
enum class ColorClass : std::uint8_t {
  unknown = 0,
  field_green,
  line_white,
  ball_orange,
  robot_white,  ///< NAO body (white/grey)
  robot_red,    ///< red team parts
  robot_blue,   ///< blue team parts
  goal_white,
  background,  ///< walls, furniture, people, anything off the field
  count
};

}  // namespace cuefusion
