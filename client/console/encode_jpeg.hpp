#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace naoxcs::console {

/// `image` (BGR) as JPEG bytes at `quality` (1..100), for the viewers' camera stream. Throws
/// std::runtime_error when OpenCV cannot encode it.
std::string EncodeJpeg(const cv::Mat& image, int quality = 85);

}  // namespace naoxcs::console
