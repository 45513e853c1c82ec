#pragma once
// Grouping of one frame's measurements from different schemes (paper §3.3): two measurements
// are grouped only when their difference is within the expected errors, and each group is
// fused into one estimate with Eq. 3 (weights inversely proportional to the expected errors).

#include <vector>

#include "Modules/Modeling/Tracking/SchemeMeasurement.h"

namespace cuefusion {

/// How strictly measurements must agree to be grouped.
struct GroupingOptions {
  /// Two measurements agree when |difference| <= gate * (expected error a + expected error b).
  double gate = 1.0;
};

/// Whether a and b (from different schemes) may describe the same obstacle.
bool compatible(const SchemeMeasurement& a, const SchemeMeasurement& b,
                const GroupingOptions& options);

/// Groups measurements: at most one per scheme per group, all members pairwise compatible;
/// the closest pairs (relative to their expected errors) are joined first. Returns indices
/// into `measurements`; every measurement is in exactly one group. Deterministic.
std::vector<std::vector<int>> groupMeasurements(const std::vector<SchemeMeasurement>& measurements,
                                                const GroupingOptions& options);

/// Eq. 3: d = sum_i w_d,i d_i, theta = sum_i w_theta,i theta_i with w ~ 1 / error^exponent,
/// normalised (exponent 1: the paper's "inversely proportional to the predicted error"; 2:
/// inverse variance, the minimum-variance combination). US contributes its distance only; a
/// US-only group keeps the cone axis.
FusedMeasurement fuseGroup(const std::vector<SchemeMeasurement>& measurements,
                           const std::vector<int>& group, double weight_exponent = 1.0);

}  // namespace cuefusion
