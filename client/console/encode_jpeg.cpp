#include "client/console/frame_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace naoxcs::console {

cv::Mat ToBgrImage(const msg::CameraFrame& frame) {
  const std::size_t row = static_cast<std::size_t>(frame.width) * 3;
  if (frame.width == 0 || frame.height == 0 || frame.step_bytes < row ||
      frame.pixels.size() < static_cast<std::size_t>(frame.step_bytes) * frame.height) {
    throw std::invalid_argument("camera frame " + std::to_string(frame.seq) + " is malformed (" +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", step " + std::to_string(frame.step_bytes) + ", " +
                                std::to_string(frame.pixels.size()) + " bytes)");
  }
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

std::string EncodeJpeg(const cv::Mat& image, int quality) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw std::runtime_error("JPEG encoding failed");
  }
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace naoxcs::console
