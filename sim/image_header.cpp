#include "sim/image_header.hpp"

#include <array>

namespace naoxcs::sim {
namespace {

std::uint32_t Be16(std::string_view b, std::size_t at) {
  return (std::uint32_t{static_cast<unsigned char>(b[at])} << 8) |
         static_cast<unsigned char>(b[at + 1]);
}

std::uint32_t Be32(std::string_view b, std::size_t at) {
  return (Be16(b, at) << 16) | Be16(b, at + 2);
}

constexpr std::string_view kPngSignature{"\x89PNG\r\n\x1a\n", 8};

}  // namespace

std::uint32_t PngCrc32(std::string_view bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) != 0 ? 0xedb88320U ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xffffffffU;
  for (const char ch : bytes)
    crc = table[(crc ^ static_cast<unsigned char>(ch)) & 0xff] ^ (crc >> 8);
  return crc ^ 0xffffffffU;
}

namespace {

ImageHeader CheckPng(std::string_view b) {
  ImageHeader header;
  header.format = ImageFormat::kPng;
  std::size_t at = kPngSignature.size();
  bool first = true;
  bool have_data = false;
  for (;;) {
    if (b.size() - at < 12) throw ImageError("truncated PNG: a chunk is cut short (no IEND)");
    const std::uint32_t length = Be32(b, at);
    if (length > 0x7fffffffU || b.size() - at - 12 < length) {
      throw ImageError("truncated PNG: a chunk runs past the end of the file");
    }
    const std::string_view type = b.substr(at + 4, 4);
    const std::string_view data = b.substr(at + 8, length);
    if (PngCrc32(b.substr(at + 4, 4 + std::size_t{length})) != Be32(b, at + 8 + length)) {
      throw ImageError("damaged PNG: a chunk's CRC does not match");
    }
    at += 12 + std::size_t{length};
    if (first) {
      if (type != "IHDR" || length != 13)
        throw ImageError("not a PNG: IHDR is not the first chunk");
      header.width = Be32(data, 0);
      header.height = Be32(data, 4);
      first = false;
    } else if (type == "IDAT") {
      have_data = true;
    } else if (type == "IEND") {
      if (!have_data) throw ImageError("PNG without image data (no IDAT chunk)");
      return header;
    }
  }
}

bool IsStartOfFrame(unsigned marker) {
  // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
  return marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
}

ImageHeader CheckJpeg(std::string_view b) {
  ImageHeader header;
  header.format = ImageFormat::kJpeg;
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(b[i]); };
  std::size_t at = 2;
  bool have_frame = false;
  bool in_scan = false;
  for (;;) {
    if (in_scan) {
      // Entropy-coded data: 0xff 0x00 is a stuffed byte, 0xff 0xd0..0xd7 a restart marker,
      // 0xff 0xff fill; any other 0xff xx is the next marker.
      while (at + 1 < b.size() &&
             !(byte(at) == 0xff && byte(at + 1) != 0x00 && byte(at + 1) != 0xff &&
               (byte(at + 1) < 0xd0 || byte(at + 1) > 0xd7))) {
        ++at;
      }
      in_scan = false;
    }
    while (at < b.size() && byte(at) == 0xff && at + 1 < b.size() && byte(at + 1) == 0xff) ++at;
    if (b.size() - at < 2) throw ImageError("truncated JPEG: the file ends before its EOI marker");
    if (byte(at) != 0xff) throw ImageError("damaged JPEG: expected a marker");
    const unsigned marker = byte(at + 1);
    at += 2;
    if (marker == 0xd9) {
      if (!have_frame) throw ImageError("JPEG without a frame header (SOF)");
      return header;
    }
    if (marker == 0xd8 || marker == 0x00) throw ImageError("damaged JPEG: unexpected marker");
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;  // no length
    if (b.size() - at < 2) throw ImageError("truncated JPEG: a segment is cut short");
    const std::uint32_t length = Be16(b, at);
    if (length < 2 || b.size() - at < length) {
      throw ImageError("truncated JPEG: a segment runs past the end of the file");
    }
    if (IsStartOfFrame(marker)) {
      if (have_frame) throw ImageError("damaged JPEG: a second frame header (SOF)");
      if (length < 8) throw ImageError("damaged JPEG: the frame header (SOF) is too short");
      header.height = Be16(b, at + 3);
      header.width = Be16(b, at + 5);
      have_frame = true;
    } else if (marker == 0xda) {
      if (!have_frame) throw ImageError("damaged JPEG: scan data before the frame header (SOF)");
      in_scan = true;
    }
    at += length;
  }
}

}  // namespace

std::vector<std::string> ImageLimits::Problems() const {
  std::vector<std::string> problems;
  if (max_file_bytes < 1) problems.push_back("max_file_bytes = 0 must be >= 1");
  if (max_side_px < 1) problems.push_back("max_side_px = 0 must be >= 1");
  if (max_pixels < 1) problems.push_back("max_pixels = 0 must be >= 1");
  return problems;
}

void ImageLimits::Validate() const {
  const auto problems = Problems();
  if (problems.empty()) return;
  std::string message = "invalid image limits: ";
  for (std::size_t i = 0; i < problems.size(); ++i) message += (i == 0 ? "" : "; ") + problems[i];
  throw std::invalid_argument(message);
}

ImageHeader CheckImageHeader(std::string_view bytes, const ImageLimits& limits) {
  limits.Validate();
  if (bytes.size() > limits.max_file_bytes) {
    throw ImageError("image file of " + std::to_string(bytes.size()) +
                     " bytes, more than the limit of " + std::to_string(limits.max_file_bytes));
  }
  ImageHeader header;
  if (bytes.starts_with(kPngSignature)) {
    header = CheckPng(bytes);
  } else if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xff &&
             static_cast<unsigned char>(bytes[1]) == 0xd8) {
    header = CheckJpeg(bytes);
  } else {
    throw ImageError("not a PNG or JPEG file");
  }
  const std::string size = std::to_string(header.width) + "x" + std::to_string(header.height);
  if (header.width == 0 || header.height == 0) throw ImageError("image of size " + size);
  if (header.width > limits.max_side_px || header.height > limits.max_side_px ||
      std::uint64_t{header.width} * header.height > limits.max_pixels) {
    throw ImageError("image of " + size + " pixels is larger than the limit (" +
                     std::to_string(limits.max_side_px) + " per side, " +
                     std::to_string(limits.max_pixels) + " pixels)");
  }
  return header;
}

}  // namespace naoxcs::sim
