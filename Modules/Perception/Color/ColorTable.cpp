#include "Modules/Perception/Color/ColorTable.h"

#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "Framework/Error.h"

namespace cuefusion {
namespace {
constexpr const char* kMagic = "cuefusion-color-map";
constexpr int kVersion = 1;
}  // namespace

void ColorTable::classifyYuv(const cv::Mat& yuv, cv::Mat& labels) const {
  CV_Assert(yuv.type() == CV_8UC3);
  labels.create(yuv.rows, yuv.cols, CV_8U);
  for (int r = 0; r < yuv.rows; ++r) {
    const auto* in = yuv.ptr<cv::Vec3b>(r);
    auto* out = labels.ptr<std::uint8_t>(r);
    for (int c = 0; c < yuv.cols; ++c)
      out[c] = static_cast<std::uint8_t>(classify(in[c][0], in[c][1], in[c][2]));
  }
}

void ColorTable::classifyBgr(const cv::Mat& bgr, cv::Mat& labels) const {
  cv::Mat yuv;
  cv::cvtColor(bgr, yuv, cv::COLOR_BGR2YUV);
  classifyYuv(yuv, labels);
}

int ColorTable::labelledCells() const {
  int n = 0;
  for (ColorClass c : cells_) n += c != ColorClass::unknown ? 1 : 0;
  return n;
}

std::array<int, static_cast<std::size_t>(ColorClass::count)> ColorTable::cellsPerClass() const {
  std::array<int, static_cast<std::size_t>(ColorClass::count)> counts{};
  for (ColorClass c : cells_) ++counts[static_cast<std::size_t>(c)];
  return counts;
}

void ColorTable::save(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(file.string() + ": cannot write the colour map");
  out << kMagic << " " << kVersion << " " << kBitsPerChannel << "\n";
  out.write(reinterpret_cast<const char*>(cells_.data()), static_cast<std::streamsize>(kCellCount));
  if (!out) throw Error(file.string() + ": write failed");
}

ColorTable ColorTable::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error(file.string() + ": cannot open the colour map (run `cuefusion learn vision`)");
  std::string header;
  std::getline(in, header);
  std::istringstream fields(header);
  std::string magic;
  int version = 0;
  int bits = 0;
  fields >> magic >> version >> bits;
  if (magic != kMagic || version != kVersion || bits != kBitsPerChannel)
    throw Error(file.string() + ":1: not a colour map of this version (header '" + header +
                "', expected '" + kMagic + " " + std::to_string(kVersion) + " " +
                std::to_string(kBitsPerChannel) + "')");
  ColorTable table;
  in.read(reinterpret_cast<char*>(table.cells_.data()), static_cast<std::streamsize>(kCellCount));
  if (in.gcount() != kCellCount)
    throw Error(file.string() + ": truncated colour map (" + std::to_string(in.gcount()) + " of " +
                std::to_string(kCellCount) + " cells)");
  for (int i = 0; i < kCellCount; ++i) {
    if (static_cast<int>(table.cells_[static_cast<std::size_t>(i)]) >=
        static_cast<int>(ColorClass::count))
      throw Error(file.string() + ": cell " + std::to_string(i) + " holds invalid class " +
                  std::to_string(static_cast<int>(table.cells_[static_cast<std::size_t>(i)])));
  }
  return table;
}

}  // namespace cuefusion
