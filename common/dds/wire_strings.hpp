#pragma once

#include <string>

// How the conversions to and from the generated wire structs handle strings.
namespace naoxcs::dds::wire {

/// The generated structs hold unbounded strings as char*; the serializer only reads them, so a
/// struct handed to a write may point into `text` for as long as the write lasts.
inline char* Borrow(const std::string& text) {
  return const_cast<char*>(text.c_str());
}

/// A received string, a null pointer read as empty.
inline std::string Copy(const char* text) {
  return text == nullptr ? std::string() : std::string(text);
}

}  // namespace naoxcs::dds::wire
