#include "Modules/Perception/VisionLearning/LabelledCsv.h"

#include <charconv>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "Framework/Error.h"

namespace cuefusion::vision {
namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    fields.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  return fields;
}

bool parseNumber(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

std::vector<CsvImage> readLabelledCsv(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw Error(csv.string() + ": cannot open the label file");
  const std::filesystem::path base = csv.parent_path();
  std::vector<CsvImage> images;
  std::map<std::string, std::size_t> index;
  std::string line;
  int number = 0;
  const char* columns[] = {"filename", "label", "x_min", "y_min", "x_max", "y_max"};
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> f = splitLine(line);
    auto fail = [&](const std::string& what) {
      throw Error(csv.string() + ":" + std::to_string(number) + ": " + what + " in '" + line +
                  "' (expected filename,label,x_min,y_min,x_max,y_max)");
    };
    if (f.size() < 6) fail("only " + std::to_string(f.size()) + " columns");
    double v[5];
    bool numeric = true;
    for (int i = 0; i < 5; ++i)
      numeric = numeric && parseNumber(f[static_cast<std::size_t>(i) + 1], v[i]);
    if (!numeric) {
      if (number == 1 && images.empty()) continue;  // a header line
      for (int i = 0; i < 5; ++i)
        if (!parseNumber(f[static_cast<std::size_t>(i) + 1], v[i]))
          fail(std::string("column '") + columns[i + 1] + "' is not a number ('" +
               f[static_cast<std::size_t>(i) + 1] + "')");
    }
    if (f[0].empty()) fail("empty filename");
    if (!(v[3] > v[1]) || !(v[4] > v[2]) || v[1] < 0 || v[2] < 0)
      fail("box (" + f[2] + "," + f[3] + ")-(" + f[4] + "," + f[5] + ") is empty or negative");
    auto [it, inserted] = index.try_emplace(f[0], images.size());
    if (inserted) images.push_back({base / f[0], {}});
    if (static_cast<int>(v[0]) == 0 && v[0] == 0.0) {
      const int x0 = static_cast<int>(v[1]), y0 = static_cast<int>(v[2]);
      images[it->second].robots.emplace_back(x0, y0, static_cast<int>(v[3]) - x0 + 1,
                                             static_cast<int>(v[4]) - y0 + 1);
    }
  }
  return images;
}

cv::Mat loadCsvImage(const CsvImage& image) {
  cv::Mat bgr = cv::imread(image.file.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw Error(image.file.string() + ": cannot read the image");
  return bgr;
}

}  // namespace cuefusion::vision
