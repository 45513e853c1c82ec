#pragma once
#include "Framework/Representation.h"

namespace cuefusion {

/// The game controller's state as the robot sees it.
struct GameState {
  enum class State { initial, ready, set, playing, finished };
  State state = State::playing;
  bool penalized = false;
  int team_number = 0;
  int player_number = 1;
};

CUEFUSION_REPRESENTATION(GameState);

}  // namespace cuefusion
