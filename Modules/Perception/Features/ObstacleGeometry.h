#pragma once
#include <optional>

#include "Modules/Perception/Features/BoxCalibration.h"
#include "Modules/Perception/Features/DescriptorDatabase.h"
#include "Modules/Perception/Features/FeatureGrouping.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ImageObstacle.h"

namespace cuefusion::features {

/// How an obstacle group is turned into a distance and a bearing.
struct LocationParameters {
  double obstacle_height_m = 0.58;  ///< NAO height
  /// A voted box whose two distances (ground point of its bottom, known height against its
  /// height) differ by more than this factor is implausible: not reported (counted).
  double max_distance_disagreement = 1.8;
  double max_distance_m = 8.0;  ///< farther distances are implausible (VM works to ~4 m)
  /// Groups whose members carry no votes are not located (counted implausible): their
  /// calibrated box is a guess from a part of unknown position. FERN has no votes: false.
  bool require_votes = true;
  template <class V>
  void visit(V& v) {
    v("obstacle_height_m", obstacle_height_m);
    v("max_distance_disagreement", max_distance_disagreement);
    v("max_distance_m", max_distance_m);
    v("require_votes", require_votes);
  }
};

/// Why a group got no location.
enum class LocationFailure { none, no_camera, degenerate, implausible };

/// The percept entry of an obstacle group. With a voted box (group.votes > 0, see
/// FeatureVote): the box the members vote for; distance = geometric mean of the ground-plane
/// distance of its bottom centre (the feet; camera matrix known) and the distance from the
/// known obstacle height against its height — both must agree within
/// max_distance_disagreement. Without votes: the calibrated group box and the height distance
/// only. Bearing of the box centre; score = obstacle matches; the box is clipped to the image.
/// Nothing (and why, if asked) if the camera matrix is invalid, the box degenerate or the
/// location implausible.
std::optional<ImageObstacle> locateObstacle(const FeatureGroup& group,
                                            const BoxCalibration& calibration,
                                            const CameraMatrix& camera, const CameraInfo& info,
                                            const LocationParameters& parameters,
                                            LocationFailure* failure = nullptr);

/// The location parameters of a database's decision: `location` with its
/// max_distance_disagreement tightened to the rule's (when the rule has one) and votes required.
LocationParameters decisionLocation(const MatchRule& rule, LocationParameters location = {});

/// The decision's geometric check (MatchRule::max_distance_disagreement): with the rule's
/// limit, the group's voted box can be located (locateObstacle succeeds). True when the rule
/// has no limit.
bool plausibleGroup(const FeatureGroup& group, const MatchRule& rule, const CameraMatrix& camera,
                    const CameraInfo& info);

}  // namespace cuefusion::features
