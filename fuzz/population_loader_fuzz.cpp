// libFuzzer harness: the population loader (client/xcs/serialization.hpp). When the first byte is
// even the harness appends the right checksum line, so mutations reach the range checks behind
// it rather than stopping at a checksum mismatch. A file that loads saves to text that loads back
// to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "client/xcs/serialization.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using naoxcs::xcs::Xcs;
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) text += naoxcs::xcs::ChecksumLine(text);
  std::string saved;
  try {
    std::istringstream in(text);
    const Xcs xcs = Xcs::Load(in, "fuzz.pop");
    std::ostringstream out;
    xcs.Save(out);
    saved = out.str();
  } catch (const std::runtime_error&) {
    return 0;
  }
  // Outside the try: a population that loaded must load again from what it saves.
  std::istringstream again(saved);
  std::ostringstream resaved;
  Xcs::Load(again, "saved.pop").Save(resaved);
  if (resaved.str() != saved) std::abort();
  return 0;
}
