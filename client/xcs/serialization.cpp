#include "client/xcs/serialization.hpp"

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace naoxcs::xcs {

namespace {

constexpr const char* kMagic = "naoxcs-xcs";

std::uint64_t Fnv1a(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string Double(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') {
      ++i;
    }
    if (i > start) {
      fields.push_back(line.substr(start, i - start));
    }
  }
  return fields;
}

// The parameter keys that format version 2 added.
bool IsVersion2Key(std::string_view key) {
  return key == "offspring_fitness" || key == "update_order" || key == "GA_subsumption_fallback";
}

// A value quoted in an error, cut short: a damaged field may be megabytes long.
std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 40;
  return "\"" + std::string(text.substr(0, kMax)) + (text.size() > kMax ? "...\"" : "\"");
}

class Reader {
 public:
  Reader(std::istream& in, std::string source) : source_(std::move(source)) {
    // Read in blocks up to the limit, so a stream without end (/dev/zero) or without newlines
    // cannot grow memory past kMaxPopulationFileBytes.
    std::string text;
    char block[1 << 16];
    while (in.read(block, sizeof block) || in.gcount() > 0) {
      if (text.size() + static_cast<std::size_t>(in.gcount()) > kMaxPopulationFileBytes) {
        throw std::runtime_error(source_ + ": larger than the limit of " +
                                 std::to_string(kMaxPopulationFileBytes) +
                                 " bytes for a population file");
      }
      text.append(block, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) {
      throw std::runtime_error(source_ + ": read error");
    }
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) {
        end = text.size();
      }
      lines_.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }

  [[noreturn]] void Fail(const std::string& reason) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line_number_) + ": " + reason);
  }

  // The next non-comment line, split into fields; fails at the end of the file.
  std::vector<std::string_view> Next(const char* expected) {
    while (next_ < lines_.size()) {
      const std::string& line = lines_[next_++];
      line_number_ = next_;
      // Comments may only precede the format line: a condition can start with '#'.
      if (!started_ && !line.empty() && line[0] == '#') {
        continue;
      }
      started_ = true;
      return Split(line);
    }
    line_number_ = lines_.size() + 1;
    Fail(std::string("file ends where ") + expected + " was expected (truncated file?)");
  }

  // The next line, which must be `key` followed by exactly one value.
  std::string_view Keyed(const char* key) {
    const auto fields = Next(key);
    if (fields.size() != 2 || fields[0] != key) {
      Fail(std::string("expected \"") + key + " <value>\"");
    }
    return fields[1];
  }

  template <typename T>
  T Number(std::string_view text, const char* what) const {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      Fail(std::string("cannot read ") + what + " from " + Quote(text));
    }
    return value;
  }

  // A number that must lie in [low, high] (and be finite, for a double).
  template <typename T>
  T Bounded(std::string_view text, const char* what, T low, T high) const {
    const T value = Number<T>(text, what);
    if (!(value >= low && value <= high)) {
      Fail(std::string(what) + " " + Quote(text) + " is outside [" + Text(low) + ", " + Text(high) +
           "]");
    }
    return value;
  }

  std::size_t lines_left() const { return lines_.size() - next_; }

  // The bytes of every line before the current one, as written (each line ends in '\n').
  std::string TextBeforeCurrent() const {
    std::string text;
    for (std::size_t i = 0; i + 1 < line_number_; ++i) {
      text += lines_[i];
      text += '\n';
    }
    return text;
  }

  bool AtEnd() {
    while (next_ < lines_.size() && lines_[next_].empty()) {
      ++next_;
    }
    return next_ == lines_.size();
  }

  std::size_t line_number() const { return line_number_; }

  template <typename T>
  static std::string Text(T value) {
    if constexpr (std::is_floating_point_v<T>) {
      return Double(value);
    } else {
      return std::to_string(value);
    }
  }

 private:
  std::string source_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
  std::size_t line_number_ = 0;
  bool started_ = false;
};

}  // namespace

void WriteXcs(std::ostream& out, const Xcs& xcs) {
  std::ostringstream body;
  body << "# naoxcs XCS population; format: client/xcs/serialization.hpp\n";
  body << kMagic << ' ' << kFormatVersion << '\n';
  body << "input_length " << xcs.input_length() << '\n';
  body << "actions " << xcs.action_count() << '\n';
  body << "time_step " << xcs.time_step_ << '\n';
  body << "ga_count " << xcs.ga_count_ << '\n';
  body << "covering_count " << xcs.covering_count_ << '\n';
  body << "random " << xcs.random_.State() << '\n';
  for (const auto& [key, value] : ParameterValues(xcs.parameters_)) {
    body << "parameter " << key << ' ' << value << '\n';
  }
  body << "classifiers " << xcs.population_.size() << '\n';
  for (const Classifier& cl : xcs.population_.classifiers()) {
    body << cl.condition.ToString() << ' ' << cl.action << ' ' << Double(cl.prediction) << ' '
         << Double(cl.error) << ' ' << Double(cl.fitness) << ' ' << cl.experience << ' '
         << cl.time_stamp << ' ' << Double(cl.action_set_size) << ' ' << cl.numerosity << '\n';
  }
  const std::string text = body.str();
  out << text << ChecksumLine(text);
}

std::string ChecksumLine(std::string_view body) {
  char line[48];
  std::snprintf(line, sizeof line, "checksum %016" PRIx64 "\n", Fnv1a(body));
  return line;
}

Xcs ReadXcs(std::istream& in, const std::string& source) {
  Reader reader(in, source);
  int version = 0;
  {
    const auto fields = reader.Next("the format line");
    if (fields.size() != 2 || fields[0] != kMagic) {
      reader.Fail(std::string("not a naoxcs XCS population file (expected \"") + kMagic +
                  " <version>\")");
    }
    version = reader.Number<int>(fields[1], "the format version");
    if (version < 1 || version > kFormatVersion) {
      reader.Fail("unsupported format version " + std::to_string(version) +
                  " (this build reads versions 1 to " + std::to_string(kFormatVersion) + ")");
    }
  }
  constexpr auto kMaxCount = std::numeric_limits<std::int64_t>::max();
  const auto input_length =
      reader.Bounded<std::size_t>(reader.Keyed("input_length"), "input_length", 1, kMaxInputLength);
  const int actions = reader.Bounded<int>(reader.Keyed("actions"), "actions", 1, kMaxActions);
  const auto time_step =
      reader.Bounded<std::int64_t>(reader.Keyed("time_step"), "time_step", 0, kMaxCount);
  const auto ga_count =
      reader.Bounded<std::int64_t>(reader.Keyed("ga_count"), "ga_count", 0, kMaxCount);
  const auto covering_count =
      reader.Bounded<std::int64_t>(reader.Keyed("covering_count"), "covering_count", 0, kMaxCount);
  Random random;
  {
    const auto fields = reader.Next("the random state");
    if (fields.size() < 2 || fields[0] != "random") {
      reader.Fail("expected \"random <generator state>\"");
    }
    std::string state;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      if (i > 1) {
        state.push_back(' ');
      }
      state.append(fields[i]);
    }
    try {
      random.SetState(state);
    } catch (const std::invalid_argument& e) {
      reader.Fail(e.what());
    }
  }
  Parameters parameters;
  if (version == 1) {
    // Version 1 predates these keys; its populations were learned with this behaviour.
    parameters.update_order = UpdateOrder::kPredictionFirst;
    parameters.offspring_fitness = OffspringFitness::kWhole;
    parameters.ga_subsumption_fallback = false;
  }
  for (const std::string& key : ParameterNames()) {
    if (version == 1 && IsVersion2Key(key)) {
      continue;
    }
    const auto fields = reader.Next("a parameter line");
    if (fields.size() != 3 || fields[0] != "parameter" || fields[1] != key) {
      reader.Fail("expected \"parameter " + key + " <value>\"");
    }
    try {
      SetParameter(parameters, key, fields[2]);
    } catch (const std::invalid_argument& e) {
      reader.Fail(e.what());
    }
  }
  if (const auto problems = parameters.Problems(); !problems.empty()) {
    reader.Fail("bad parameters: " + problems.front());
  }
  const int n = parameters.population_size;
  // Each classifier has a line of its own and stands for at least one of at most N
  // micro-classifiers.
  const auto count = reader.Bounded<std::size_t>(
      reader.Keyed("classifiers"), "classifiers", 0,
      std::min<std::size_t>(static_cast<std::size_t>(n), reader.lines_left()));
  Population population(input_length);
  for (std::size_t i = 0; i < count; ++i) {
    const auto f = reader.Next("a classifier line");
    if (f.size() != 9) {
      reader.Fail("a classifier line has 9 fields, this one has " + std::to_string(f.size()));
    }
    Classifier cl;
    try {
      cl.condition = Condition::FromString(f[0]);
    } catch (const std::invalid_argument& e) {
      reader.Fail(e.what());
    }
    if (cl.condition.size() != input_length) {
      reader.Fail("condition has " + std::to_string(cl.condition.size()) +
                  " positions, input_length is " + std::to_string(input_length));
    }
    cl.action = reader.Bounded<int>(f[1], "action", 0, actions - 1);
    cl.prediction =
        reader.Bounded<double>(f[2], "prediction", -kMaxStatisticMagnitude, kMaxStatisticMagnitude);
    cl.error = reader.Bounded<double>(f[3], "error", 0, kMaxStatisticMagnitude);
    cl.numerosity = reader.Bounded<int>(f[8], "numerosity", 1, n);
    cl.fitness = reader.Bounded<double>(
        f[4], "fitness", 0, std::max<double>(cl.numerosity, parameters.fitness_initial));
    cl.experience = reader.Bounded<std::int64_t>(f[5], "experience", 0, kMaxCount);
    cl.time_stamp = reader.Bounded<std::int64_t>(f[6], "time stamp", 0, time_step);
    cl.action_set_size = reader.Bounded<double>(f[7], "action-set size", 0, 2.0 * n);
    try {
      population.Add(std::move(cl));
    } catch (const std::invalid_argument& e) {
      reader.Fail(e.what());
    }
  }
  {
    const auto fields = reader.Next("the checksum line");
    if (fields.size() != 2 || fields[0] != "checksum") {
      reader.Fail("expected \"checksum <hex>\" after " + std::to_string(count) + " classifiers");
    }
    const std::string expected = ChecksumLine(reader.TextBeforeCurrent());
    if ("checksum " + std::string(fields[1]) + "\n" != expected) {
      reader.Fail("checksum mismatch: the file was changed or damaged after it was written");
    }
  }
  if (!reader.AtEnd()) {
    reader.Fail("unexpected text after the checksum line");
  }
  try {
    Xcs xcs(parameters, input_length, actions, 0);
    xcs.RestorePopulation(std::move(population), time_step);
    xcs.random_ = random;
    xcs.ga_count_ = ga_count;
    xcs.covering_count_ = covering_count;
    return xcs;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
}

}  // namespace naoxcs::xcs
