#include "client/console/encode_jpeg.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace naoxcs::console {

std::string EncodeJpeg(const cv::Mat& image, int quality) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw std::runtime_error("JPEG encoding failed");
  }
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace naoxcs::console
