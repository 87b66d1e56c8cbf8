#include "client/vision/red_grid_encoder.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoxcs::vision {

namespace {

// The red test of RedThresholds::Matches() with its constants folded, so the per-pixel work is a
// few integer operations and no branch the compiler cannot turn into a select. kWraps is a
// template parameter so the band test is fixed per instantiation.
struct RedTest {
  int value_min;
  int saturation_factor;  // 2 * saturation_min - 1
  int min_factor;         // 2 * hue_min - 1
  int max_factor;         // 2 * hue_max + 1

  explicit RedTest(const RedThresholds& t)
      : value_min(t.value_min),
        saturation_factor(2 * t.saturation_min - 1),
        min_factor(2 * t.hue_min - 1),
        max_factor(2 * t.hue_max + 1) {}

  template <bool kWraps>
  int Test(int b, int g, int r) const {
    const int high = g > b ? g : b;
    const int low = g < b ? g : b;
    const int v = r > high ? r : high;
    const int mn = r < low ? r : low;
    const int delta = v - mn;
    const int n_raw = v == r ? g - b : (v == g ? b - r + 2 * delta : r - g + 4 * delta);
    const int n = n_raw < 0 ? n_raw + 6 * delta : n_raw;
    const int twice_hue = 60 * n;
    const int above_min = twice_hue >= min_factor * delta;
    const int below_max = twice_hue <= max_factor * delta;
    const int hue_ok = kWraps ? (above_min | below_max) : (above_min & below_max);
    return hue_ok & (v >= value_min) & (delta > 0) & (510 * delta >= saturation_factor * v);
  }
};

// First column (row) of cell k of 3 in an extent of n pixels: ceil(k * n / 3).
int CellStart(int k, int n) {
  return (k * n + 2) / 3;
}

template <int kB, int kR, bool kWraps>
[[gnu::always_inline]] inline int CountRedPixels(const std::uint8_t* p, int begin, int end,
                                                 const RedTest& test) {
  int count = 0;
  for (int x = begin; x < end; ++x) {
    const std::uint8_t* px = p + 3 * x;
    count += test.Test<kWraps>(px[kB], px[1], px[kR]);
  }
  return count;
}

template <int kB, int kR, bool kWraps>
[[gnu::always_inline]] inline void MarkRedPixels(const std::uint8_t* p, int width,
                                                 const RedTest& test, std::uint8_t* mask) {
  for (int x = 0; x < width; ++x) {
    const std::uint8_t* px = p + 3 * x;
    mask[x] = static_cast<std::uint8_t>(255 * test.Test<kWraps>(px[kB], px[1], px[kR]));
  }
}

// Built twice, for AVX2 and for the x86-64 baseline, and picked at load time: with AVX2 the
// compiler vectorizes the packed 3-byte pixel loop, which it cannot do with SSE2 alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define NAOXCS_VISION_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define NAOXCS_VISION_CLONES
#endif

using CountFn = int (*)(const std::uint8_t*, int, int, const RedTest&);
using MarkFn = void (*)(const std::uint8_t*, int, const RedTest&, std::uint8_t*);

NAOXCS_VISION_CLONES int CountBgr(const std::uint8_t* p, int begin, int end, const RedTest& t) {
  return CountRedPixels<0, 2, false>(p, begin, end, t);
}
NAOXCS_VISION_CLONES int CountBgrWrapping(const std::uint8_t* p, int begin, int end,
                                          const RedTest& t) {
  return CountRedPixels<0, 2, true>(p, begin, end, t);
}
NAOXCS_VISION_CLONES int CountRgb(const std::uint8_t* p, int begin, int end, const RedTest& t) {
  return CountRedPixels<2, 0, false>(p, begin, end, t);
}
NAOXCS_VISION_CLONES int CountRgbWrapping(const std::uint8_t* p, int begin, int end,
                                          const RedTest& t) {
  return CountRedPixels<2, 0, true>(p, begin, end, t);
}
NAOXCS_VISION_CLONES void MarkBgr(const std::uint8_t* p, int w, const RedTest& t, std::uint8_t* m) {
  MarkRedPixels<0, 2, false>(p, w, t, m);
}
NAOXCS_VISION_CLONES void MarkBgrWrapping(const std::uint8_t* p, int w, const RedTest& t,
                                          std::uint8_t* m) {
  MarkRedPixels<0, 2, true>(p, w, t, m);
}
NAOXCS_VISION_CLONES void MarkRgb(const std::uint8_t* p, int w, const RedTest& t, std::uint8_t* m) {
  MarkRedPixels<2, 0, false>(p, w, t, m);
}
NAOXCS_VISION_CLONES void MarkRgbWrapping(const std::uint8_t* p, int w, const RedTest& t,
                                          std::uint8_t* m) {
  MarkRedPixels<2, 0, true>(p, w, t, m);
}

CountFn PickCount(bool rgb, bool wraps) {
  if (rgb) return wraps ? &CountRgbWrapping : &CountRgb;
  return wraps ? &CountBgrWrapping : &CountBgr;
}

MarkFn PickMark(bool rgb, bool wraps) {
  if (rgb) return wraps ? &MarkRgbWrapping : &MarkRgb;
  return wraps ? &MarkBgrWrapping : &MarkBgr;
}

void CheckFrame(const msg::CameraFrame& frame) {
  if (frame.encoding != msg::PixelEncoding::kBgr8 && frame.encoding != msg::PixelEncoding::kRgb8) {
    throw std::invalid_argument("camera frame has an unsupported pixel encoding (" +
                                std::to_string(static_cast<int>(frame.encoding)) + ")");
  }
  if (frame.width == 0 || frame.height == 0) {
    throw std::invalid_argument("camera frame is empty (" + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ")");
  }
  if (frame.width < 3 || frame.height < 3) {
    throw std::invalid_argument("camera frame " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " is too small for a 3x3 grid");
  }
  if (static_cast<std::uint64_t>(frame.step_bytes) < 3ull * frame.width) {
    throw std::invalid_argument(
        "camera frame row step " + std::to_string(frame.step_bytes) +
        " is smaller than 3 * width = " + std::to_string(3ull * frame.width));
  }
  const std::uint64_t expected = static_cast<std::uint64_t>(frame.step_bytes) * frame.height;
  if (frame.pixels.size() != expected) {
    throw std::invalid_argument(
        "camera frame has " + std::to_string(frame.pixels.size()) +
        " pixel bytes, expected step * height = " + std::to_string(expected));
  }
}

}  // namespace

RedGridEncoder::RedGridEncoder(GridConfig config) : config_(config) {
  config_.Validate();
}

GridObservation RedGridEncoder::Encode(const msg::CameraFrame& frame) const {
  CheckFrame(frame);
  return EncodePacked(frame.pixels.data(), static_cast<int>(frame.width),
                      static_cast<int>(frame.height), frame.step_bytes,
                      frame.encoding == msg::PixelEncoding::kRgb8);
}

GridObservation RedGridEncoder::Encode(const cv::Mat& bgr) const {
  if (bgr.type() != CV_8UC3 || bgr.cols < 3 || bgr.rows < 3) {
    throw std::invalid_argument("RedGridEncoder needs a CV_8UC3 image of at least 3x3 pixels");
  }
  return EncodePacked(bgr.data, bgr.cols, bgr.rows, bgr.step[0], false);
}

GridObservation RedGridEncoder::EncodePacked(const std::uint8_t* pixels, int width, int height,
                                             std::size_t step_bytes, bool rgb) const {
  GridObservation observation;
  const int x1 = CellStart(1, width);
  const int x2 = CellStart(2, width);
  const int y1 = CellStart(1, height);
  const int y2 = CellStart(2, height);
  if (config_.OpenRadiusFor(width) > 0 || config_.min_region_purity > 0.0) {
    const cv::Mat mask = MaskPacked(pixels, width, height, step_bytes, rgb);
    const int xs[4] = {0, x1, x2, width};
    const int ys[4] = {0, y1, y2, height};
    for (int i = 0; i < 9; ++i) {
      const int col = i % 3;
      const int row = i / 3;
      observation.red_pixels[static_cast<std::size_t>(i)] = cv::countNonZero(
          mask(cv::Rect(xs[col], ys[row], xs[col + 1] - xs[col], ys[row + 1] - ys[row])));
    }
  } else {
    const RedTest test(config_.red);
    const CountFn count = PickCount(rgb, config_.red.Wraps());
    for (int y = 0; y < height; ++y) {
      const int row = y < y1 ? 0 : (y < y2 ? 1 : 2);
      const std::uint8_t* line = pixels + static_cast<std::size_t>(y) * step_bytes;
      int* counts = observation.red_pixels.data() + 3 * row;
      counts[0] += count(line, 0, x1, test);
      counts[1] += count(line, x1, x2, test);
      counts[2] += count(line, x2, width, test);
    }
  }
  observation.min_pixels = config_.MinPixelsFor(width, height);
  for (std::size_t i = 0; i < 9; ++i) {
    observation.bits[i] = observation.red_pixels[i] > observation.min_pixels;
  }
  return observation;
}

cv::Mat RedGridEncoder::MaskPacked(const std::uint8_t* pixels, int width, int height,
                                   std::size_t step_bytes, bool rgb) const {
  cv::Mat mask(height, width, CV_8UC1);
  const RedTest test(config_.red);
  const MarkFn mark = PickMark(rgb, config_.red.Wraps());
  for (int y = 0; y < height; ++y) {
    mark(pixels + static_cast<std::size_t>(y) * step_bytes, width, test, mask.ptr(y));
  }
  if (config_.min_region_purity > 0.0) {
    RemoveImpureRegions(pixels, width, height, step_bytes, rgb, mask);
  }
  const int radius = config_.OpenRadiusFor(width);
  if (radius > 0) {
    // Opening (erode, then dilate) with a disc removes whatever is narrower than the disc —
    // specks, a thin red rim along an edge — and gives wider regions back their shape.
    const cv::Mat disc =
        cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius + 1, 2 * radius + 1});
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, disc);
  }
  return mask;
}

void RedGridEncoder::RemoveImpureRegions(const std::uint8_t* pixels, int width, int height,
                                         std::size_t step_bytes, bool rgb, cv::Mat& mask) const {
  RedThresholds wide = config_.red;
  const int band = (wide.hue_max - wide.hue_min + 180) % 180 + 1;
  if (band + 2 * config_.region_hue_margin >= 180) {
    wide.hue_min = 0;
    wide.hue_max = 179;
  } else {
    wide.hue_min = (wide.hue_min - config_.region_hue_margin + 180) % 180;
    wide.hue_max = (wide.hue_max + config_.region_hue_margin) % 180;
  }
  cv::Mat region_mask(height, width, CV_8UC1);
  const RedTest test(wide);
  const MarkFn mark = PickMark(rgb, wide.Wraps());
  for (int y = 0; y < height; ++y) {
    mark(pixels + static_cast<std::size_t>(y) * step_bytes, width, test, region_mask.ptr(y));
  }
  cv::Mat labels;
  const int regions = cv::connectedComponents(region_mask, labels, 8, CV_32S);
  std::vector<int> area(static_cast<std::size_t>(regions), 0);
  std::vector<int> red(static_cast<std::size_t>(regions), 0);
  for (int y = 0; y < height; ++y) {
    const int* l = labels.ptr<int>(y);
    const std::uint8_t* m = mask.ptr(y);
    for (int x = 0; x < width; ++x) {
      ++area[static_cast<std::size_t>(l[x])];
      red[static_cast<std::size_t>(l[x])] += m[x] != 0;
    }
  }
  for (int y = 0; y < height; ++y) {
    const int* l = labels.ptr<int>(y);
    std::uint8_t* m = mask.ptr(y);
    for (int x = 0; x < width; ++x) {
      const auto k = static_cast<std::size_t>(l[x]);
      if (m[x] != 0 && red[k] < config_.min_region_purity * area[k]) m[x] = 0;
    }
  }
}

cv::Mat RedGridEncoder::Mask(const cv::Mat& bgr) const {
  if (bgr.type() != CV_8UC3 || bgr.cols < 3 || bgr.rows < 3) {
    throw std::invalid_argument("RedGridEncoder needs a CV_8UC3 image of at least 3x3 pixels");
  }
  return MaskPacked(bgr.data, bgr.cols, bgr.rows, bgr.step[0], false);
}

cv::Mat FrameToBgr(const msg::CameraFrame& frame) {
  CheckFrame(frame);
  const cv::Mat view(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_8UC3,
                     const_cast<std::uint8_t*>(frame.pixels.data()), frame.step_bytes);
  cv::Mat bgr;
  if (frame.encoding == msg::PixelEncoding::kRgb8) {
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  } else {
    bgr = view.clone();
  }
  return bgr;
}

cv::Mat RedGridEncoder::DebugImage(const msg::CameraFrame& frame,
                                   const GridObservation& observation) const {
  return DebugImage(FrameToBgr(frame), observation);
}

cv::Mat RedGridEncoder::DebugImage(const cv::Mat& bgr, const GridObservation& observation) const {
  const cv::Mat mask = Mask(bgr);
  cv::Mat out(bgr.size(), CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(y);
    const std::uint8_t* m = mask.ptr(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = in[x];
      if (m[x] != 0) {
        o[x] = cv::Vec3b(0, 0, 255);
      } else {
        const auto grey = static_cast<std::uint8_t>((p[0] + 2 * p[1] + p[2]) / 8);
        o[x] = cv::Vec3b(grey, grey, grey);
      }
    }
  }
  const int w = bgr.cols;
  const int h = bgr.rows;
  const int xs[4] = {0, CellStart(1, w), CellStart(2, w), w};
  const int ys[4] = {0, CellStart(1, h), CellStart(2, h), h};
  const cv::Scalar grid_colour(200, 200, 200);
  for (int k = 1; k < 3; ++k) {
    cv::line(out, {xs[k], 0}, {xs[k], h - 1}, grid_colour, 1);
    cv::line(out, {0, ys[k]}, {w - 1, ys[k]}, grid_colour, 1);
  }
  const double font_scale = h >= 400 ? 0.6 : 0.4;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const int i = 3 * row + col;
      const cv::Rect cell(xs[col], ys[row], xs[col + 1] - xs[col], ys[row + 1] - ys[row]);
      if (observation.bits[static_cast<std::size_t>(i)]) {
        const cv::Scalar colour = i == 4 ? cv::Scalar(0, 255, 255) : cv::Scalar(0, 220, 0);
        cv::rectangle(out, cell.tl() + cv::Point(1, 1), cell.br() - cv::Point(2, 2), colour, 2);
      }
      cv::putText(out, std::to_string(observation.red_pixels[static_cast<std::size_t>(i)]),
                  cell.tl() + cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, font_scale,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  cv::putText(out, observation.ToString() + "  M=" + std::to_string(observation.min_pixels),
              {4, h - 6}, cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(255, 255, 0), 1,
              cv::LINE_AA);
  return out;
}

}  // namespace naoxcs::vision
