#include "Modules/Perception/Features/DescriptorDatabase.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "Framework/Error.h"
#include "Modules/Perception/Features/BinaryIo.h"
#include "Modules/Perception/Features/FeatureSet.h"

namespace cuefusion::features {

namespace {
constexpr char kMagic[] = "CFDESCDB";
// 2: match rule and votes; 3: rule.vote_tolerance; 4: rule.max_distance_disagreement
constexpr std::uint32_t kVersion = 4;
constexpr int kBlockRows = 256;  // query rows per batchDistance call (bounds memory)
}  // namespace

FeatureLabel labelOf(const NearestPair& nearest, const MatchRule& rule) {
  if (!(nearest.obstacle_distance < rule.ratio * nearest.background_distance))
    return FeatureLabel::background;
  if (rule.max_distance > 0.0 && nearest.obstacle_distance > rule.max_distance)
    return FeatureLabel::background;
  return FeatureLabel::obstacle;
}

void DescriptorDatabase::reindex() {
  for (int c = 0; c < 2; ++c) {
    class_rows_[c].release();
    class_index_[c].clear();
  }
  for (int i = 0; i < size(); ++i) {
    const int c = labels_[static_cast<std::size_t>(i)] == FeatureLabel::obstacle ? 1 : 0;
    class_rows_[c].push_back(descriptors_.row(i));
    class_index_[c].push_back(i);
  }
}

void DescriptorDatabase::add(const cv::Mat& descriptors, FeatureLabel label,
                             const std::vector<FeatureVote>* votes) {
  if (descriptors.empty()) return;
  if (votes && votes->size() != static_cast<std::size_t>(descriptors.rows))
    throw Error("DescriptorDatabase::add: " + std::to_string(votes->size()) + " votes for " +
                std::to_string(descriptors.rows) + " descriptors");
  if (descriptors.cols != kSiftDescriptorLength || descriptors.type() != CV_32F)
    throw Error("DescriptorDatabase::add: expected CV_32F rows of 128, got " +
                std::to_string(descriptors.cols) + " columns of type " +
                std::to_string(descriptors.type()));
  descriptors_.push_back(descriptors);
  labels_.insert(labels_.end(), static_cast<std::size_t>(descriptors.rows), label);
  if (votes)
    votes_.insert(votes_.end(), votes->begin(), votes->end());
  else
    votes_.insert(votes_.end(), static_cast<std::size_t>(descriptors.rows), FeatureVote{});
  // Append to the per-class index (a full reindex per add would be quadratic in training).
  const int c = label == FeatureLabel::obstacle ? 1 : 0;
  const int first = descriptors_.rows - descriptors.rows;
  class_rows_[c].push_back(descriptors);
  for (int i = 0; i < descriptors.rows; ++i) class_index_[c].push_back(first + i);
}

int DescriptorDatabase::count(FeatureLabel label) const {
  return static_cast<int>(std::count(labels_.begin(), labels_.end(), label));
}

void DescriptorDatabase::nearest(const cv::Mat& queries, std::vector<NearestPair>& out) const {
  const int n = queries.rows;
  out.assign(static_cast<std::size_t>(n), NearestPair{});
  if (n == 0 || empty() || queries.cols != kSiftDescriptorLength || queries.type() != CV_32F)
    return;
  cv::Mat dist, index;
  for (int c = 0; c < 2; ++c) {
    if (class_rows_[c].empty()) continue;
    for (int begin = 0; begin < n; begin += kBlockRows) {
      const int end = std::min(n, begin + kBlockRows);
      cv::batchDistance(queries.rowRange(begin, end), class_rows_[c], dist, CV_32F, index,
                        cv::NORM_L2, 1);
      for (int i = begin; i < end; ++i) {
        const int k = index.at<int>(i - begin, 0);
        if (k < 0) continue;
        NearestPair& p = out[static_cast<std::size_t>(i)];
        if (c == 1) {
          p.obstacle_distance = dist.at<float>(i - begin, 0);
          p.obstacle_row = class_index_[1][static_cast<std::size_t>(k)];
        } else {
          p.background_distance = dist.at<float>(i - begin, 0);
        }
      }
    }
  }
}

void DescriptorDatabase::classify(const cv::Mat& queries, std::vector<FeatureLabel>& labels,
                                  std::vector<float>* distances) const {
  std::vector<NearestPair> pairs;
  nearest(queries, pairs);
  labels.resize(pairs.size());
  if (distances) distances->resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    labels[i] = labelOf(pairs[i], rule);
    if (distances)
      (*distances)[i] = std::min(pairs[i].obstacle_distance, pairs[i].background_distance);
  }
}

int DescriptorDatabase::removeNearDuplicates(double ratio) {
  if (empty()) return 0;
  std::vector<std::uint8_t> keep(labels_.size(), 1);
  for (const FeatureLabel label : {FeatureLabel::obstacle, FeatureLabel::background}) {
    std::vector<int> members;
    for (int i = 0; i < size(); ++i)
      if (labels_[i] == label) members.push_back(i);
    const int m = static_cast<int>(members.size());
    if (m < 2) continue;
    cv::Mat set(m, kSiftDescriptorLength, CV_32F);
    for (int i = 0; i < m; ++i) descriptors_.row(members[i]).copyTo(set.row(i));
    // Nearest and second-nearest other member of each member, in blocks of the full matrix.
    std::vector<int> nearest(m, -1);
    std::vector<float> d1(m, std::numeric_limits<float>::infinity());
    std::vector<float> d2(m, std::numeric_limits<float>::infinity());
    cv::Mat dist;
    for (int begin = 0; begin < m; begin += kBlockRows) {
      const int end = std::min(m, begin + kBlockRows);
      cv::batchDistance(set.rowRange(begin, end), set, dist, CV_32F, cv::noArray(), cv::NORM_L2);
      for (int i = begin; i < end; ++i) {
        const float* row = dist.ptr<float>(i - begin);
        for (int j = 0; j < m; ++j) {
          if (j == i) continue;
          if (row[j] < d1[i]) {
            d2[i] = d1[i];
            d1[i] = row[j];
            nearest[i] = j;
          } else if (row[j] < d2[i]) {
            d2[i] = row[j];
          }
        }
      }
    }
    std::vector<std::uint8_t> kept(m, 1);
    for (int i = 0; i < m; ++i) {
      const int j = nearest[i];
      if (j < 0) continue;
      const bool duplicate = d1[i] == 0.f || (std::isfinite(d2[i]) && d1[i] <= ratio * d2[i]);
      // A pair keeps its earlier member (the later one is dropped when its turn comes).
      if (duplicate && j < i && kept[j]) kept[i] = 0;
    }
    for (int i = 0; i < m; ++i) keep[members[i]] = kept[i];
  }
  cv::Mat descriptors;
  std::vector<FeatureLabel> labels;
  std::vector<FeatureVote> votes;
  int removed = 0;
  for (int i = 0; i < size(); ++i) {
    if (!keep[i]) {
      ++removed;
      continue;
    }
    descriptors.push_back(descriptors_.row(i));
    labels.push_back(labels_[i]);
    votes.push_back(votes_[static_cast<std::size_t>(i)]);
  }
  descriptors_ = descriptors;
  labels_ = std::move(labels);
  votes_ = std::move(votes);
  reindex();
  return removed;
}

void DescriptorDatabase::save(const std::filesystem::path& file) const {
  ByteWriter out;
  out.putBytes(reinterpret_cast<const std::uint8_t*>(kMagic), sizeof(kMagic) - 1);
  out.put(kVersion);
  out.put(static_cast<std::uint32_t>(kSiftDescriptorLength));
  out.put(static_cast<std::uint32_t>(size()));
  out.put(static_cast<std::int32_t>(match_threshold));
  out.put(calibration.height_ratio);
  out.put(calibration.width_ratio);
  out.put(calibration.center_x_offset);
  out.put(calibration.bottom_offset);
  out.put(static_cast<std::int32_t>(calibration.samples));
  out.put(rule.ratio);
  out.put(rule.max_distance);
  out.put(rule.vote_tolerance);
  out.put(rule.max_distance_disagreement);
  out.putString(kind);
  out.putString(extractor_yaml);
  for (int i = 0; i < size(); ++i) {
    out.put(static_cast<std::uint8_t>(labels_[i]));
    const float* row = descriptors_.ptr<float>(i);
    for (int k = 0; k < kSiftDescriptorLength; ++k)
      out.put(cv::saturate_cast<std::uint8_t>(row[k]));
    const FeatureVote& v = votes_[static_cast<std::size_t>(i)];
    out.put(v.dx);
    out.put(v.dy);
    out.put(v.height);
    out.put(v.width);
  }
  out.writeWithChecksum(file.string());
}

DescriptorDatabase DescriptorDatabase::load(const std::filesystem::path& file) {
  ByteReader in(file.string(), std::string(kMagic, sizeof(kMagic) - 1));
  const auto version = in.get<std::uint32_t>("version");
  if (version < 2 || version > kVersion)
    throw in.error("version " + std::to_string(version) + ", expected 2 to " +
                   std::to_string(kVersion));
  const auto dims = in.get<std::uint32_t>("descriptor length");
  if (dims != static_cast<std::uint32_t>(kSiftDescriptorLength))
    throw in.error("descriptor length " + std::to_string(dims) + ", expected 128");
  const auto count = in.get<std::uint32_t>("descriptor count");
  DescriptorDatabase db;
  db.match_threshold = in.get<std::int32_t>("match_threshold");
  db.calibration.height_ratio = in.get<double>("calibration");
  db.calibration.width_ratio = in.get<double>("calibration");
  db.calibration.center_x_offset = in.get<double>("calibration");
  db.calibration.bottom_offset = in.get<double>("calibration");
  db.calibration.samples = in.get<std::int32_t>("calibration");
  db.rule.ratio = in.get<double>("match rule");
  db.rule.max_distance = in.get<double>("match rule");
  if (version >= 3) db.rule.vote_tolerance = in.get<double>("match rule");
  if (version >= 4) db.rule.max_distance_disagreement = in.get<double>("match rule");
  if (!(db.rule.ratio > 0.0) || !std::isfinite(db.rule.max_distance) ||
      !(db.rule.vote_tolerance >= 0.0) ||
      !(db.rule.max_distance_disagreement == 0.0 || db.rule.max_distance_disagreement >= 1.0))
    throw in.error("match rule ratio " + std::to_string(db.rule.ratio) + ", max distance " +
                   std::to_string(db.rule.max_distance) + ", vote tolerance " +
                   std::to_string(db.rule.vote_tolerance) + ", max distance disagreement " +
                   std::to_string(db.rule.max_distance_disagreement));
  db.kind = in.getString("kind");
  db.extractor_yaml = in.getString("extractor parameters");
  if (db.match_threshold < 1)
    throw in.error("match_threshold " + std::to_string(db.match_threshold) + " < 1");
  const std::size_t record = 1 + kSiftDescriptorLength + 4 * sizeof(float);
  const std::uint8_t* data = in.getBytes(static_cast<std::size_t>(count) * record, "descriptors");
  in.expectEnd();
  db.descriptors_.create(static_cast<int>(count), kSiftDescriptorLength, CV_32F);
  db.labels_.resize(count);
  db.votes_.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint8_t* r = data + i * record;
    if (r[0] > 1)
      throw in.error("descriptor " + std::to_string(i) + " has label " + std::to_string(r[0]));
    db.labels_[i] = static_cast<FeatureLabel>(r[0]);
    float* row = db.descriptors_.ptr<float>(static_cast<int>(i));
    for (int k = 0; k < kSiftDescriptorLength; ++k) row[k] = r[1 + k];
    FeatureVote& v = db.votes_[i];
    std::memcpy(&v.dx, r + 1 + kSiftDescriptorLength, sizeof(float));
    std::memcpy(&v.dy, r + 1 + kSiftDescriptorLength + sizeof(float), sizeof(float));
    std::memcpy(&v.height, r + 1 + kSiftDescriptorLength + 2 * sizeof(float), sizeof(float));
    std::memcpy(&v.width, r + 1 + kSiftDescriptorLength + 3 * sizeof(float), sizeof(float));
  }
  db.reindex();
  return db;
}

}  // namespace cuefusion::features
