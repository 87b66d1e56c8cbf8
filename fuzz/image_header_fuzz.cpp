// libFuzzer harness: the PNG/JPEG header check that guards every world image
// (sim/image_header.hpp). Any bytes are accepted with a size within the limits or refused with
// ImageError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/image_header.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  naoxcs::sim::ImageLimits limits;
  limits.max_side_px = 4096;
  limits.max_pixels = 1 << 20;
  try {
    const naoxcs::sim::ImageHeader header = naoxcs::sim::CheckImageHeader(bytes, limits);
    if (header.width == 0 || header.height == 0 || header.width > limits.max_side_px ||
        header.height > limits.max_side_px ||
        std::uint64_t{header.width} * header.height > limits.max_pixels) {
      std::abort();
    }
  } catch (const naoxcs::sim::ImageError&) {
  }
  return 0;
}
