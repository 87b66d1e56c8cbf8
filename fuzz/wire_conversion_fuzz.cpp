// libFuzzer harness: FromWire() of every topic type (common/dds/conversion.hpp and the ROS 2
// mirrors). The first byte picks the type; the rest fills the generated C struct field by field,
// as Cyclone's deserializer would hand it over: any value in every scalar (enums out of range,
// NaN doubles), strings of any content, sequences whose length matches their buffer but not
// necessarily the header fields next to them. FromWire() must return a message or throw
// ConversionError, and a message it returns must go back on the wire and convert again.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "common/dds/conversion.hpp"
#include "common/dds/dds_error.hpp"

namespace {

using naoxcs::dds::FromWire;
using naoxcs::dds::ToWire;

class Filler {
 public:
  explicit Filler(FuzzedDataProvider& provider) : p_(provider) {}

  // Any bit pattern in each field, as a peer could send for a scalar or an enum.
  template <typename... T>
  void Raw(T&... fields) {
    (RawOne(fields), ...);
  }

  void Bool(bool& field) { field = p_.ConsumeBool(); }

  char* String() {
    strings_.push_back(p_.ConsumeRandomLengthString(512));
    return strings_.back().data();
  }

  // A sequence of `count` elements (or a random count), with storage this filler keeps.
  template <typename Sequence, typename T>
  void Fill(Sequence& out, std::size_t count) {
    auto& storage = Storage<T>();
    storage.emplace_back(count);
    for (T& element : storage.back()) Raw(element);
    Point(out, storage.back());
  }
  template <typename Sequence, typename T>
  void Fill(Sequence& out) {
    Fill<Sequence, T>(out, p_.ConsumeIntegralInRange<std::size_t>(0, 64));
  }

  template <typename Sequence>
  void Strings(Sequence& out) {
    pointers_.emplace_back(p_.ConsumeIntegralInRange<std::size_t>(0, 16));
    for (char*& s : pointers_.back()) s = String();
    Point(out, pointers_.back());
  }

  // The byte count the header fields `a` x `b` would ask for, when the fuzzer chooses to match it
  // (and it is small), else any small count.
  std::size_t MatchingOrNot(std::uint64_t wanted) {
    if (p_.ConsumeBool() && wanted <= (1u << 16)) return static_cast<std::size_t>(wanted);
    return p_.ConsumeIntegralInRange<std::size_t>(0, 1024);
  }

  void Header(std_msgs_msg_dds__Header_& h) {
    Raw(h.stamp.sec, h.stamp.nanosec);
    h.frame_id = String();
  }

 private:
  template <typename T>
  void RawOne(T& field) {
    unsigned char bytes[sizeof(T)] = {};
    p_.ConsumeData(bytes, sizeof bytes);
    std::memcpy(&field, bytes, sizeof bytes);
  }

  template <typename T>
  std::deque<std::vector<T>>& Storage() {
    if constexpr (std::is_same_v<T, std::uint8_t>) {
      return bytes_;
    } else if constexpr (std::is_same_v<T, double>) {
      return doubles_;
    } else {
      return floats_;
    }
  }
  template <typename Sequence, typename T>
  static void Point(Sequence& out, std::vector<T>& storage) {
    out._maximum = static_cast<std::uint32_t>(storage.size());
    out._length = static_cast<std::uint32_t>(storage.size());
    out._buffer = storage.data();
    out._release = false;
  }

  FuzzedDataProvider& p_;
  std::deque<std::string> strings_;
  std::deque<std::vector<std::uint8_t>> bytes_;
  std::deque<std::vector<double>> doubles_;
  std::deque<std::vector<float>> floats_;
  std::deque<std::vector<char*>> pointers_;
};

// Converts `wire`; if it converts, the message goes back on the wire and must convert again.
template <typename Wire>
void RoundTrip(const Wire& wire) {
  try {
    const auto message = FromWire(wire);
    Wire again{};
    ToWire(message, again);
    FromWire(again);
  } catch (const naoxcs::dds::ConversionError&) {
  }
}

template <typename Wire>
void RoundTripWithScratch(const Wire& wire) {
  try {
    const auto message = FromWire(wire);
    Wire again{};
    naoxcs::dds::WireScratch scratch;
    ToWire(message, again, scratch);
    FromWire(again);
  } catch (const naoxcs::dds::ConversionError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider provider(data, size);
  Filler f(provider);
  switch (provider.ConsumeIntegralInRange<int>(0, 10)) {
    case 0: {
      naoxcs_CameraFrame w{};
      f.Raw(w.seq, w.stamp_ns, w.width, w.height, w.encoding, w.step_bytes, w.pose,
            w.answers_command_seq);
      f.Fill<dds_sequence_octet, std::uint8_t>(
          w.pixels, f.MatchingOrNot(std::uint64_t{w.step_bytes} * w.height));
      RoundTrip(w);
      break;
    }
    case 1: {
      naoxcs_HeadState w{};
      f.Raw(w.stamp_ns, w.pose, w.last_command_seq, w.status);
      f.Bool(w.moving);
      w.reason = f.String();
      RoundTrip(w);
      break;
    }
    case 2: {
      naoxcs_HeadCommand w{};
      f.Raw(w.seq, w.kind, w.direction, w.step_rad, w.speed_rad_per_s, w.target);
      RoundTrip(w);
      break;
    }
    case 3: {
      naoxcs_Speech w{};
      f.Raw(w.seq);
      w.text = f.String();
      RoundTrip(w);
      break;
    }
    case 4: {
      naoxcs_EnvironmentChange w{};
      f.Raw(w.seq, w.kind, w.yaw_rad, w.pitch_rad, w.seed);
      w.scenario = f.String();
      RoundTrip(w);
      break;
    }
    case 5: {
      naoxcs_ServerStatus w{};
      f.Raw(w.capabilities, w.clock_mode, w.realtime_factor, w.robot_time_ns, w.frames_published,
            w.commands_received, w.commands_rejected, w.commands_clamped, w.malformed_messages,
            w.last_change_seq, w.last_change_outcome, w.last_change_robot_time_ns);
      f.Raw(w.commands_unleased, w.commands_out_of_order, w.commands_rate_limited, w.texts_too_long,
            w.samples_rejected, w.samples_lost, w.incarnation);
      f.Bool(w.busy);
      w.backend = f.String();
      w.last_change_detail = f.String();
      w.robot_name = f.String();
      w.lease_holder = f.String();
      w.scenario = f.String();
      w.host = f.String();
      w.driver = f.String();
      RoundTrip(w);
      break;
    }
    case 6: {
      naoxcs_LearningProgress w{};
      f.Raw(w.run, w.trial, w.steps, w.payoff, w.macro_population, w.micro_population,
            w.robot_seconds);
      f.Bool(w.exploit);
      f.Bool(w.reached_goal);
      w.experiment = f.String();
      w.framework_state = f.String();
      RoundTrip(w);
      break;
    }
    case 7: {
      std_msgs_msg_dds__String_ w{};
      w.data = f.String();
      RoundTrip(w);
      break;
    }
    case 8: {
      sensor_msgs_msg_dds__Image_ w{};
      f.Header(w.header);
      f.Raw(w.height, w.width, w.is_bigendian, w.step);
      w.encoding = f.String();
      f.Fill<dds_sequence_octet, std::uint8_t>(w.data,
                                               f.MatchingOrNot(std::uint64_t{w.step} * w.height));
      RoundTrip(w);
      break;
    }
    case 9: {
      sensor_msgs_msg_dds__JointState_ w{};
      f.Header(w.header);
      f.Strings(w.name);
      f.Fill<dds_sequence_double, double>(w.position);
      f.Fill<dds_sequence_double, double>(w.velocity);
      f.Fill<dds_sequence_double, double>(w.effort);
      RoundTripWithScratch(w);
      break;
    }
    default: {
      naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_ w{};
      f.Header(w.header);
      f.Strings(w.joint_names);
      f.Fill<dds_sequence_float, float>(w.joint_angles);
      f.Raw(w.speed, w.relative);
      RoundTripWithScratch(w);
      break;
    }
  }
  return 0;
}
