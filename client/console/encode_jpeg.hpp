#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "common/messages.hpp"

namespace naoxcs::console {

/// The frame's pixels as a BGR image (a copy). Throws std::invalid_argument when the frame's
/// size, row step and pixel buffer disagree.
cv::Mat ToBgrImage(const msg::CameraFrame& frame);

/// `image` (BGR) as JPEG bytes at `quality` (1..100).
std::string EncodeJpeg(const cv::Mat& image, int quality = 85);

}  // namespace naoxcs::console
