#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

#include "sim/image_header.hpp"

namespace naoxcs::sim {

/// Loads a photograph to wrap around the robot (World::SetPhoto()) as 8-bit BGR. The file must
/// be a regular file within `limits.max_file_bytes`, and CheckImageHeader() must accept it —
/// complete, and of a size within `limits` — before a single pixel is decoded. Throws ImageError
/// (or FileError from sim/regular_file.hpp) naming the file and the reason.
cv::Mat LoadWorldImage(const std::filesystem::path& path, const ImageLimits& limits = {});

}  // namespace naoxcs::sim
