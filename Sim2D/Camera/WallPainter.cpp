#include "Sim2D/Camera/WallPainter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace cuefusion::sim2d {

namespace {

const char* const kWords[] = {"ROBOCUP", "EXIT",    "SPL",     "GO TEAM", "NAO",    "LAB",
                              "2010",    "WELCOME", "CAUTION", "ROOM 12", "SCORE",  "INFO",
                              "OPEN",    "AUSTIN",  "VISION",  "SAFETY",  "PLEASE", "MEETING"};

}  // namespace

WallPainter::WallPainter(int cols, int rows, double texel_m, std::uint64_t seed)
    : cols_(cols),
      rows_(rows),
      texel_m_(texel_m),
      length_m_(cols * texel_m),
      height_m_(rows * texel_m),
      rng_(seed),
      image_(rows, cols, CV_8UC3) {}

cv::Point WallPainter::px(double x_m, double z_m) const {
  return {static_cast<int>(std::lround(x_m / texel_m_)),
          static_cast<int>(std::lround((height_m_ - z_m) / texel_m_))};
}

cv::Rect WallPainter::rect(double x0, double z0, double x1, double z1) const {
  const cv::Point a = px(std::min(x0, x1), std::max(z0, z1));
  const cv::Point b = px(std::max(x0, x1), std::min(z0, z1));
  return cv::Rect(a, b) & cv::Rect(0, 0, cols_, rows_);
}

void WallPainter::fill(double x0, double z0, double x1, double z1, const cv::Scalar& color) {
  const cv::Rect r = rect(x0, z0, x1, z1);
  if (r.area() > 0) image_(r).setTo(color);
}

void WallPainter::frame(double x0, double z0, double x1, double z1, const cv::Scalar& color,
                        double width_m) {
  fill(x0, z0, x1, z0 + width_m, color);
  fill(x0, z1 - width_m, x1, z1, color);
  fill(x0, z0, x0 + width_m, z1, color);
  fill(x1 - width_m, z0, x1, z1, color);
}

double WallPainter::uniform(double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng_);
}

int WallPainter::uniformInt(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }

cv::Scalar WallPainter::randomColor(int min_level, int max_level) {
  return cv::Scalar(uniformInt(min_level, max_level), uniformInt(min_level, max_level),
                    uniformInt(min_level, max_level));
}

void WallPainter::background(const cv::Scalar& base, double noise) {
  image_.setTo(base);
  // Soft stains and uneven paint so that even bare wall is not perfectly flat.
  cv::Mat shade(std::max(2, rows_ / 40), std::max(2, cols_ / 40), CV_32F);
  std::normal_distribution<float> normal(0.0f, static_cast<float>(noise));
  for (auto it = shade.begin<float>(); it != shade.end<float>(); ++it) *it = normal(rng_);
  cv::Mat big;
  cv::resize(shade, big, image_.size(), 0, 0, cv::INTER_CUBIC);
  cv::Mat big3;
  cv::merge(std::vector<cv::Mat>{big, big, big}, big3);
  cv::Mat as_float;
  image_.convertTo(as_float, CV_32FC3);
  as_float += big3;
  as_float.convertTo(image_, CV_8UC3);
}

void WallPainter::door(double x) {
  const cv::Scalar leaf = uniformInt(0, 1) ? randomColor(60, 110) : cv::Scalar(70, 100, 140);
  fill(x - 0.06, 0.0, x + 1.06, 2.16, cv::Scalar(200, 200, 205));  // frame
  fill(x, 0.0, x + 1.0, 2.1, leaf);
  fill(x + 0.08, 0.95, x + 0.22, 1.0, cv::Scalar(200, 205, 210));                     // handle
  if (uniformInt(0, 1)) fill(x + 0.3, 1.3, x + 0.7, 1.9, cv::Scalar(215, 205, 185));  // glass
  if (uniformInt(0, 2) == 0) {
    fill(x + 0.2, 2.24, x + 0.8, 2.46, cv::Scalar(60, 150, 40));  // exit sign
    cv::putText(image_, "EXIT", px(x + 0.27, 2.28), cv::FONT_HERSHEY_SIMPLEX, 0.0055 / texel_m_,
                cv::Scalar(245, 245, 245), 2, cv::LINE_AA);
  }
}

void WallPainter::window(double x0, double x1, double z0, double z1) {
  const cv::Scalar sky(235 - uniformInt(0, 30), 215 - uniformInt(0, 30), 190 - uniformInt(0, 40));
  fill(x0, z0, x1, z1, sky);
  // Something outside: a distant roof line and a tree.
  fill(x0, z0, x1, z0 + 0.25 * (z1 - z0), cv::Scalar(120, 130, 125));
  cv::circle(image_, px(uniform(x0, x1), z0 + 0.3 * (z1 - z0)),
             static_cast<int>(0.25 * (z1 - z0) / texel_m_), cv::Scalar(50, 110, 60), cv::FILLED);
  const cv::Scalar bar(90, 90, 95);
  frame(x0, z0, x1, z1, bar, 0.05);
  const int panes = std::max(1, static_cast<int>((x1 - x0) / 0.7));
  for (int i = 1; i < panes; ++i) {
    const double x = x0 + (x1 - x0) * i / panes;
    fill(x - 0.02, z0, x + 0.02, z1, bar);
  }
  fill(x0, 0.5 * (z0 + z1) - 0.02, x1, 0.5 * (z0 + z1) + 0.02, bar);
}

void WallPainter::textLines(double x0, double z0, double x1, double z1, const cv::Scalar& color) {
  const double line_h = uniform(0.04, 0.08);
  for (double z = z1 - line_h; z > z0; z -= 1.8 * line_h) {
    double x = x0;
    while (x < x1) {
      const double word = uniform(0.05, 0.2);
      if (x + word > x1) break;
      fill(x, z, x + word, z + line_h * 0.6, color);
      x += word + 0.04;
    }
  }
}

void WallPainter::poster(double x0, double z0, double w, double h) {
  const cv::Scalar paper = randomColor(40, 250);
  fill(x0, z0, x0 + w, z0 + h, paper);
  const cv::Scalar ink = randomColor(0, 255);
  switch (uniformInt(0, 3)) {
    case 0:  // photo-like: blocks and a circle
      fill(x0 + 0.1 * w, z0 + 0.4 * h, x0 + 0.9 * w, z0 + 0.9 * h, randomColor(20, 230));
      cv::circle(image_, px(x0 + uniform(0.3, 0.7) * w, z0 + 0.65 * h),
                 static_cast<int>(0.15 * w / texel_m_), ink, cv::FILLED, cv::LINE_AA);
      textLines(x0 + 0.1 * w, z0 + 0.05 * h, x0 + 0.9 * w, z0 + 0.35 * h, cv::Scalar(30, 30, 30));
      break;
    case 1:  // stripes
      for (int i = 0; i < 6; i += 2) {
        fill(x0, z0 + h * i / 6.0, x0 + w, z0 + h * (i + 1) / 6.0, ink);
      }
      break;
    case 2:  // chart
      for (int i = 0; i < 5; ++i) {
        fill(x0 + w * (0.1 + 0.16 * i), z0 + 0.1 * h, x0 + w * (0.22 + 0.16 * i),
             z0 + h * uniform(0.2, 0.85), ink);
      }
      break;
    default:  // headline and text
    {
      // Fit the word into 90 % of the width and 30 % of the height.
      const std::string word = kWords[uniformInt(0, static_cast<int>(std::size(kWords)) - 1)];
      int baseline = 0;
      const cv::Size unit = cv::getTextSize(word, cv::FONT_HERSHEY_DUPLEX, 1.0, 2, &baseline);
      const double scale =
          std::min(0.9 * w / texel_m_ / unit.width, 0.3 * h / texel_m_ / unit.height);
      cv::putText(image_, word, px(x0 + 0.05 * w, z0 + 0.6 * h), cv::FONT_HERSHEY_DUPLEX, scale,
                  ink, 2, cv::LINE_AA);
    }
      textLines(x0 + 0.08 * w, z0 + 0.08 * h, x0 + 0.92 * w, z0 + 0.55 * h, ink * 0.5);
      break;
  }
  frame(x0, z0, x0 + w, z0 + h, cv::Scalar(40, 40, 40), 0.015);
}

void WallPainter::person(double x) {
  // A standing person seen from the front: legs, torso with arms, head.
  const double height = uniform(1.55, 1.9);
  const double s = height / 1.75;
  const cv::Scalar trousers = randomColor(20, 140);
  // Shirts in any colour, including red and blue ones that a colour detector must not take
  // for robot markers.
  const cv::Scalar shirt =
      uniformInt(0, 3) == 0 ? (uniformInt(0, 1) ? cv::Scalar(40, 40, 190) : cv::Scalar(180, 80, 30))
                            : randomColor(30, 240);
  const cv::Scalar skin(uniformInt(60, 170), uniformInt(90, 190), uniformInt(130, 225));
  fill(x - 0.16 * s, 0.0, x - 0.02 * s, 0.85 * s, trousers);
  fill(x + 0.02 * s, 0.0, x + 0.16 * s, 0.85 * s, trousers);
  fill(x - 0.2 * s, 0.0, x - 0.02 * s, 0.06 * s, cv::Scalar(30, 30, 30));  // shoes
  fill(x + 0.02 * s, 0.0, x + 0.2 * s, 0.06 * s, cv::Scalar(30, 30, 30));
  fill(x - 0.22 * s, 0.82 * s, x + 0.22 * s, 1.45 * s, shirt);
  fill(x - 0.3 * s, 0.85 * s, x - 0.22 * s, 1.42 * s, shirt);  // arms
  fill(x + 0.22 * s, 0.85 * s, x + 0.3 * s, 1.42 * s, shirt);
  fill(x - 0.3 * s, 0.75 * s, x - 0.22 * s, 0.85 * s, skin);  // hands
  fill(x + 0.22 * s, 0.75 * s, x + 0.3 * s, 0.85 * s, skin);
  fill(x - 0.05 * s, 1.45 * s, x + 0.05 * s, 1.52 * s, skin);  // neck
  cv::ellipse(image_, px(x, 1.62 * s),
              cv::Size(static_cast<int>(0.1 * s / texel_m_), static_cast<int>(0.12 * s / texel_m_)),
              0, 0, 360, skin, cv::FILLED, cv::LINE_AA);
  cv::ellipse(
      image_, px(x, 1.68 * s),
      cv::Size(static_cast<int>(0.105 * s / texel_m_), static_cast<int>(0.07 * s / texel_m_)), 0,
      180, 360, randomColor(10, 90), cv::FILLED, cv::LINE_AA);  // hair
}

void WallPainter::shelf(double x0, double w) {
  const double h = uniform(1.6, 2.1);
  const cv::Scalar wood(uniformInt(40, 90), uniformInt(70, 120), uniformInt(110, 170));
  fill(x0, 0.0, x0 + w, h, wood * 0.6);
  const int boards = uniformInt(4, 6);
  for (int i = 0; i <= boards; ++i) {
    const double z = h * i / boards;
    fill(x0, z, x0 + w, z + 0.025, wood);
    if (i == boards) break;
    double x = x0 + 0.03;
    const double top = h * (i + 1) / boards - 0.03;
    while (x < x0 + w - 0.05) {
      const double bw = uniform(0.02, 0.06);
      if (uniformInt(0, 6) == 0) {
        x += uniform(0.05, 0.2);  // a gap
        continue;
      }
      fill(x, z + 0.025, std::min(x + bw, x0 + w - 0.03),
           z + 0.025 + (top - z) * uniform(0.6, 0.95), randomColor(20, 230));
      x += bw + 0.004;
    }
  }
  frame(x0, 0.0, x0 + w, h, wood * 0.8, 0.03);
}

void WallPainter::whiteboard(double x0, double w) {
  const double z0 = 0.9;
  const double h = 1.2;
  fill(x0, z0, x0 + w, z0 + h, cv::Scalar(240, 242, 242));
  frame(x0, z0, x0 + w, z0 + h, cv::Scalar(150, 150, 155), 0.03);
  const cv::Scalar pens[] = {cv::Scalar(30, 30, 30), cv::Scalar(170, 60, 20),
                             cv::Scalar(30, 30, 170), cv::Scalar(40, 130, 40)};
  for (int stroke = 0; stroke < 8; ++stroke) {
    std::vector<cv::Point> polyline;
    double x = uniform(x0 + 0.1, x0 + w - 0.3);
    double z = uniform(z0 + 0.15, z0 + h - 0.15);
    for (int i = 0; i < 6; ++i) {
      polyline.push_back(px(x, z));
      x = std::clamp(x + uniform(-0.05, 0.2), x0 + 0.05, x0 + w - 0.05);
      z = std::clamp(z + uniform(-0.15, 0.15), z0 + 0.05, z0 + h - 0.05);
    }
    cv::polylines(image_, polyline, false, pens[uniformInt(0, 3)], 2, cv::LINE_AA);
  }
  cv::putText(image_, kWords[uniformInt(0, static_cast<int>(std::size(kWords)) - 1)],
              px(x0 + 0.1, z0 + h - 0.2), cv::FONT_HERSHEY_SIMPLEX, 0.01 * 0.6 / texel_m_,
              pens[uniformInt(0, 3)], 2, cv::LINE_AA);
}

void WallPainter::plant(double x) {
  fill(x - 0.15, 0.0, x + 0.15, 0.35, cv::Scalar(60, 80, 150));  // pot
  const cv::Scalar leaf(uniformInt(30, 60), uniformInt(110, 160), uniformInt(40, 80));
  for (int i = 0; i < 14; ++i) {
    cv::ellipse(image_, px(x + uniform(-0.3, 0.3), uniform(0.45, 1.3)),
                cv::Size(static_cast<int>(0.12 / texel_m_), static_cast<int>(0.04 / texel_m_)),
                uniform(0, 180), 0, 360, leaf * uniform(0.7, 1.2), cv::FILLED, cv::LINE_AA);
  }
}

void WallPainter::radiator(double x0, double w) {
  fill(x0, 0.15, x0 + w, 0.75, cv::Scalar(215, 218, 220));
  for (double x = x0 + 0.03; x < x0 + w - 0.02; x += 0.06) {
    fill(x, 0.17, x + 0.015, 0.73, cv::Scalar(170, 172, 175));
  }
}

void WallPainter::scoreboard(double x0, double z0) {
  fill(x0, z0, x0 + 2.0, z0 + 0.8, cv::Scalar(25, 25, 25));
  const double scale = 0.02 * 0.5 / texel_m_;
  cv::putText(image_, std::to_string(uniformInt(0, 9)) + " : " + std::to_string(uniformInt(0, 9)),
              px(x0 + 0.35, z0 + 0.2), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(40, 200, 240), 4,
              cv::LINE_AA);
  frame(x0, z0, x0 + 2.0, z0 + 0.8, cv::Scalar(130, 130, 130), 0.04);
}

void WallPainter::clock(double x, double z) {
  const int r = static_cast<int>(0.2 / texel_m_);
  cv::circle(image_, px(x, z), r, cv::Scalar(245, 245, 245), cv::FILLED, cv::LINE_AA);
  cv::circle(image_, px(x, z), r, cv::Scalar(30, 30, 30), 3, cv::LINE_AA);
  const double a = uniform(0, 6.28);
  const double b = uniform(0, 6.28);
  cv::line(image_, px(x, z), px(x + 0.15 * std::sin(a), z + 0.15 * std::cos(a)),
           cv::Scalar(20, 20, 20), 3, cv::LINE_AA);
  cv::line(image_, px(x, z), px(x + 0.1 * std::sin(b), z + 0.1 * std::cos(b)),
           cv::Scalar(20, 20, 20), 4, cv::LINE_AA);
}

cv::Mat WallPainter::hall() {
  background(cv::Scalar(uniformInt(170, 220), uniformInt(175, 220), uniformInt(170, 215)), 6.0);
  // Wall padding: panels with seams along the bottom.
  const double pad_h = uniform(1.4, 2.0);
  const cv::Scalar pad = uniformInt(0, 1) ? randomColor(60, 160) : cv::Scalar(150, 100, 50);
  fill(0, 0, length_m_, pad_h, pad);
  for (double x = uniform(0.3, 1.2); x < length_m_; x += 1.2) {
    fill(x, 0, x + 0.02, pad_h, pad * 0.6);
  }
  // A band of high windows on some walls.
  if (uniformInt(0, 2) > 0 && height_m_ > 2.8) {
    const double z0 = std::min(height_m_ - 1.0, pad_h + 0.6);
    for (double x = uniform(0.5, 1.5); x + 1.5 < length_m_; x += uniform(2.0, 3.5)) {
      window(x, x + 1.5, z0, std::min(height_m_ - 0.2, z0 + 0.9));
    }
  } else if (height_m_ > 2.8) {
    scoreboard(uniform(0.5, std::max(0.6, length_m_ - 2.5)), pad_h + 0.5);
    clock(uniform(0.5, length_m_ - 0.5), height_m_ - 0.4);
  }
  // Things along the floor: doors, banners on the padding, people.
  double x = uniform(0.2, 1.0);
  while (x < length_m_ - 1.2) {
    switch (uniformInt(0, 5)) {
      case 0:
        door(x);
        x += 1.3;
        break;
      case 1:
      case 2: {
        const double w = uniform(0.6, 1.6);
        poster(x, uniform(0.3, std::max(0.35, pad_h - 0.9)), w, uniform(0.5, 0.9));
        x += w + 0.1;
        break;
      }
      default:
        person(x + 0.3);
        x += uniform(0.5, 0.9);
        break;
    }
    x += uniform(0.1, 1.2);
  }
  return image_;
}

cv::Mat WallPainter::office() {
  background(cv::Scalar(uniformInt(200, 235), uniformInt(205, 240), uniformInt(205, 240)), 5.0);
  fill(0, 0, length_m_, 0.08, cv::Scalar(70, 70, 75));  // skirting board
  double x = uniform(0.1, 0.8);
  while (x < length_m_ - 1.0) {
    switch (uniformInt(0, 7)) {
      case 0:
        door(x);
        x += 1.2;
        break;
      case 1: {
        const double w = uniform(0.8, 1.8);
        shelf(x, std::min(w, length_m_ - x - 0.1));
        x += w;
        break;
      }
      case 2: {
        const double w = uniform(1.2, 2.0);
        whiteboard(x, std::min(w, length_m_ - x - 0.1));
        x += w;
        break;
      }
      case 3: {
        const double w = std::min(uniform(1.2, 2.4), length_m_ - x - 0.1);
        window(x, x + w, 1.0, std::min(height_m_ - 0.3, 2.4));
        radiator(x + 0.1, w - 0.2);
        x += w;
        break;
      }
      case 4: {
        const double w = uniform(0.4, 0.9);
        poster(x, uniform(1.1, 1.6), w, uniform(0.5, 1.0));
        x += w;
        break;
      }
      case 5:
        plant(x + 0.35);
        x += 0.7;
        break;
      default:
        person(x + 0.3);
        x += 0.6;
        break;
    }
    x += uniform(0.1, 0.9);
  }
  if (uniformInt(0, 1)) clock(uniform(0.5, length_m_ - 0.5), std::min(2.6, height_m_ - 0.3));
  return image_;
}

}  // namespace cuefusion::sim2d
