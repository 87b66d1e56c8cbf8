#include "sim/world_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <string>

#include "sim/regular_file.hpp"

namespace naoxcs::sim {

cv::Mat LoadWorldImage(const std::filesystem::path& path, const ImageLimits& limits) {
  limits.Validate();
  const std::string bytes = ReadRegularFile(path, limits.max_file_bytes);
  ImageHeader header;
  try {
    header = CheckImageHeader(bytes, limits);
  } catch (const ImageError& e) {
    throw ImageError(path.string() + ": " + e.what());
  }
  cv::Mat photo;
  try {
    const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1,
                          const_cast<char*>(bytes.data()));
    photo = cv::imdecode(encoded, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw ImageError(path.string() + ": cannot decode the image (" + e.what() + ")");
  }
  if (photo.empty()) throw ImageError(path.string() + ": cannot decode the image");
  if (photo.cols != static_cast<int>(header.width) ||
      photo.rows != static_cast<int>(header.height)) {
    throw ImageError(path.string() + ": decoded to a size other than its header says");
  }
  return photo;
}

}  // namespace naoxcs::sim
