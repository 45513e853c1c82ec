#pragma once
// Labelled image sets in the RoboCup SPL Datasets CSV format: one object per line,
// `filename,label,x_min,y_min,x_max,y_max[,...]`, label 0 = robot, image paths relative to
// the CSV file; an optional header line; an image whose lines hold no robot is a negative.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cuefusion::vision {

/// One image of a CSV set and its robot boxes (pixels, inclusive corners made a cv::Rect).
struct CsvImage {
  std::filesystem::path file;
  std::vector<cv::Rect> robots;
};

/// Reads a CSV set (images in first-appearance order). Throws cuefusion::Error naming the
/// file and line for a malformed line, and the file for a missing CSV.
std::vector<CsvImage> readLabelledCsv(const std::filesystem::path& csv);

/// Loads an image of the set as BGR; throws cuefusion::Error naming it when unreadable.
cv::Mat loadCsvImage(const CsvImage& image);

}  // namespace cuefusion::vision
