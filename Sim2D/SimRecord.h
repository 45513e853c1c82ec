#pragma once
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "Representations/Pose2D.h"
#include "Sim2D/World/PhysicsWorld.h"

namespace cuefusion::sim2d {

/// A robot's true pose at one time.
struct TrajectorySample {
  double time_s = 0.0;
  Pose2D pose;
};

/// What the simulator records about one robot over a run (the safety metrics).
struct RobotRecord {
  int id = 0;
  std::string team;
  double path_length_m = 0.0;
  /// Smallest distance between this robot's footprint and another robot's footprint, a box or
  /// a goal post over the run (negative: overlap); infinity when there was nothing else.
  double min_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<ContactEvent> contacts;        ///< every contact start, with time and partner
  std::vector<TrajectorySample> trajectory;  ///< one sample per cognition cycle

  /// A contact with anything but the ball is a collision.
  [[nodiscard]] static bool isCollision(const ContactEvent& c) {
    return c.partner.kind != EntityKind::ball;
  }
  /// Contact starts with anything but the ball (the collision count).
  [[nodiscard]] int collisions() const {
    return static_cast<int>(std::count_if(contacts.begin(), contacts.end(), isCollision));
  }
  /// The first collision, or nullptr when there was none.
  [[nodiscard]] const ContactEvent* firstCollision() const {
    const auto it = std::find_if(contacts.begin(), contacts.end(), isCollision);
    return it != contacts.end() ? &*it : nullptr;
  }
  [[nodiscard]] int ballContacts() const {
    return static_cast<int>(contacts.size()) - collisions();
  }
};

}  // namespace cuefusion::sim2d
