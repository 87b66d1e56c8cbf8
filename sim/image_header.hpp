#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace naoxcs::sim {

/// An image file was refused before decoding. what() says why (never quoting the file).
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How large an image file may be, on disk and decoded.
struct ImageLimits {
  std::size_t max_file_bytes = std::size_t{64} << 20;  ///< 64 MiB on disk.
  std::uint32_t max_side_px = 16384;                   ///< Width and height each.
  std::uint64_t max_pixels = 40'000'000;               ///< Width × height: 120 MB as BGR.

  /// Every bad field with its name and range (all must be at least 1).
  std::vector<std::string> Problems() const;
  /// Throws std::invalid_argument listing Problems(), if any.
  void Validate() const;
};

/// The two image formats a world image may have.
enum class ImageFormat { kPng, kJpeg };

/// What the header of an image file says, read without decoding any pixels.
struct ImageHeader {
  ImageFormat format = ImageFormat::kPng;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

/// Checks a whole PNG or JPEG file held in `bytes` without decoding it, so a small file that
/// would decode to gigabytes is refused before any allocation. PNG: the signature, an IHDR first,
/// every chunk complete with a correct CRC, image data, and IEND. JPEG: SOI, a frame header
/// (SOF) before the first scan, every segment complete, and EOI after the scan data (a truncated
/// JPEG has none, where a decoder would quietly fill the missing rows with grey). Then the size
/// against `limits`. Linear in the file size; a pure function. Throws ImageError.
ImageHeader CheckImageHeader(std::string_view bytes, const ImageLimits& limits = {});

/// The CRC-32 PNG chunks carry (ISO 3309), over a chunk's type and data.
std::uint32_t PngCrc32(std::string_view bytes);

}  // namespace naoxcs::sim
