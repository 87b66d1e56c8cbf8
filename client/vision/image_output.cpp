#include "client/vision/image_output.hpp"

#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace naoxcs::vision {

CLI::Validator ImageFileToWrite() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        const std::filesystem::path file(path);
        if (file.extension().empty() || !cv::haveImageWriter(path)) {
          return "no image format for '" + path + "' (use .png, .jpg, .bmp or .ppm)";
        }
        const std::filesystem::path folder =
            file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec)) {
          return "the folder of '" + path + "' does not exist";
        }
        if (::access(folder.c_str(), W_OK) != 0) {
          return "the folder of '" + path + "' is not writable";
        }
        return {};
      },
      "IMAGE", "an image file to write");
}

}  // namespace naoxcs::vision
