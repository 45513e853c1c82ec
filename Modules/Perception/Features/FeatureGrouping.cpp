#include "Modules/Perception/Features/FeatureGrouping.h"

#include <algorithm>
#include <numeric>

namespace cuefusion::features {

namespace {
int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}  // namespace

std::vector<FeatureGroup> groupObstacleFeatures(const std::vector<cv::KeyPoint>& keypoints,
                                                const std::vector<FeatureLabel>& labels,
                                                const GroupingParameters& parameters) {
  std::vector<int> members;
  for (std::size_t i = 0; i < keypoints.size() && i < labels.size(); ++i)
    if (labels[i] == FeatureLabel::obstacle) members.push_back(static_cast<int>(i));
  const int n = static_cast<int>(members.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  // Quadratic in the obstacle-labelled features only, which are few per frame.
  for (int i = 0; i < n; ++i) {
    const cv::KeyPoint& p = keypoints[members[i]];
    for (int j = i + 1; j < n; ++j) {
      const cv::KeyPoint& q = keypoints[members[j]];
      const double link =
          parameters.link_px + parameters.link_factor * 0.5 * std::max(p.size, q.size);
      const double dx = p.pt.x - q.pt.x;
      const double dy = p.pt.y - q.pt.y;
      if (dx * dx + dy * dy <= link * link) parent[findRoot(parent, i)] = findRoot(parent, j);
    }
  }
  std::vector<int> group_of(n, -1);
  std::vector<FeatureGroup> groups;
  for (int i = 0; i < n; ++i) {
    const int root = findRoot(parent, i);
    if (group_of[root] < 0) {
      group_of[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[root]].members.push_back(members[i]);
  }
  for (FeatureGroup& group : groups) {
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const int k : group.members) {
      const cv::KeyPoint& p = keypoints[k];
      const double r = parameters.extent_factor * 0.5 * p.size;
      x0 = std::min(x0, p.pt.x - r);
      y0 = std::min(y0, p.pt.y - r);
      x1 = std::max(x1, p.pt.x + r);
      y1 = std::max(y1, p.pt.y + r);
    }
    group.box = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const FeatureGroup& a, const FeatureGroup& b) {
    return a.members.size() > b.members.size();
  });
  return groups;
}

int obstacleMatchesIn(const std::vector<cv::KeyPoint>& keypoints,
                      const std::vector<FeatureLabel>& labels, const cv::Rect2d& window) {
  int count = 0;
  for (std::size_t i = 0; i < keypoints.size() && i < labels.size(); ++i)
    if (labels[i] == FeatureLabel::obstacle &&
        window.contains(cv::Point2d(keypoints[i].pt.x, keypoints[i].pt.y)))
      ++count;
  return count;
}

}  // namespace cuefusion::features
