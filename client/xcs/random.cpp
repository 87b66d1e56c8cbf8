#include "client/xcs/random.hpp"

#include <sstream>
#include <stdexcept>

namespace naoxcs::xcs {

namespace {
__extension__ typedef unsigned __int128 Uint128;
}  // namespace

std::uint64_t Random::Below(std::uint64_t n) {
  // Lemire's multiply-shift with rejection: unbiased and cheap.
  std::uint64_t x = engine_();
  Uint128 m = static_cast<Uint128>(x) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = -n % n;
    while (low < threshold) {
      x = engine_();
      m = static_cast<Uint128>(x) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

std::string Random::State() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

void Random::SetState(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) {
    throw std::invalid_argument("malformed random generator state");
  }
  in >> std::ws;
  if (!in.eof()) {
    throw std::invalid_argument("trailing text after random generator state");
  }
  engine_ = engine;
}

}  // namespace naoxcs::xcs
