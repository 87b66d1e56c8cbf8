// ROS 2 interop independent of idl/ros2_naoqi.idl: the upstream .msg definitions are held here as
// data, and both the generated type descriptors and the XCDR1 bytes of a serialized sample are
// checked against what those definitions imply. An IDL edit that breaks interop with ROS fails.
#include <dds/dds.h>
#include <dds/ddsc/dds_opcodes.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "common/dds/topic.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::dds {
namespace {

struct Field {
  std::string name;
  std::string type;  // a ROS primitive, "T[]" for an unbounded sequence, or "pkg/Msg"
};

// The .msg files of rcl_interfaces (builtin_interfaces), common_interfaces (std_msgs,
// sensor_msgs) and naoqi_bridge_msgs2, field by field, in order (comments and constants left out).
const std::map<std::string, std::vector<Field>>& Upstream() {
  static const std::map<std::string, std::vector<Field>> defs = {
      {"builtin_interfaces/Time", {{"sec", "int32"}, {"nanosec", "uint32"}}},
      {"std_msgs/Header", {{"stamp", "builtin_interfaces/Time"}, {"frame_id", "string"}}},
      {"std_msgs/String", {{"data", "string"}}},
      {"sensor_msgs/Image",
       {{"header", "std_msgs/Header"},
        {"height", "uint32"},
        {"width", "uint32"},
        {"encoding", "string"},
        {"is_bigendian", "uint8"},
        {"step", "uint32"},
        {"data", "uint8[]"}}},
      {"sensor_msgs/JointState",
       {{"header", "std_msgs/Header"},
        {"name", "string[]"},
        {"position", "float64[]"},
        {"velocity", "float64[]"},
        {"effort", "float64[]"}}},
      {"naoqi_bridge_msgs/JointAnglesWithSpeed",
       {{"header", "std_msgs/Header"},
        {"joint_names", "string[]"},
        {"joint_angles", "float32[]"},
        {"speed", "float32"},
        {"relative", "uint8"}}},
  };
  return defs;
}

// rosidl's DDS type name for "pkg/Msg": "pkg::msg::dds_::Msg_".
std::string DdsTypeName(const std::string& msg) {
  const auto slash = msg.find('/');
  return msg.substr(0, slash) + "::msg::dds_::" + msg.substr(slash + 1) + "_";
}

// --- The descriptor side: the op stream flattened to one token per primitive. -----------------

std::string Primitive(const std::string& type) {
  if (type == "int32") return "4BY signed";
  if (type == "uint32") return "4BY";
  if (type == "uint8") return "1BY";
  if (type == "float32") return "4BY fp";
  if (type == "float64") return "8BY fp";
  if (type == "string") return "STR";
  return "";
}

void Expected(const std::string& msg, std::vector<std::string>& out) {
  for (const Field& f : Upstream().at(msg)) {
    if (f.type.size() > 2 && f.type.substr(f.type.size() - 2) == "[]") {
      out.push_back("SEQ<" + Primitive(f.type.substr(0, f.type.size() - 2)) + ">");
    } else if (f.type.find('/') != std::string::npos) {
      out.push_back("{");
      Expected(f.type, out);
      out.push_back("}");
    } else {
      out.push_back(Primitive(f.type));
    }
  }
}

std::string Code(std::uint32_t type, std::uint32_t op) {
  std::string code;
  switch (type) {
    case DDS_OP_VAL_1BY:
      code = "1BY";
      break;
    case DDS_OP_VAL_2BY:
      code = "2BY";
      break;
    case DDS_OP_VAL_4BY:
      code = "4BY";
      break;
    case DDS_OP_VAL_8BY:
      code = "8BY";
      break;
    case DDS_OP_VAL_STR:
      code = "STR";
      break;
    default:
      return "op" + std::to_string(type);
  }
  if (op & DDS_OP_FLAG_SGN) code += " signed";
  if (op & DDS_OP_FLAG_FP) code += " fp";
  return code;
}

void Walk(const std::uint32_t* ops, std::uint32_t at, std::vector<std::string>& out) {
  while (DDS_OP(ops[at]) != DDS_OP_RTS) {
    const std::uint32_t op = ops[at];
    if (DDS_OP(op) != DDS_OP_ADR) {
      out.push_back("unexpected op " + std::to_string(op));
      return;
    }
    switch (DDS_OP_TYPE(op)) {
      case DDS_OP_VAL_EXT:
        out.push_back("{");
        Walk(ops, at + (ops[at + 2] & 0xffffu), out);
        out.push_back("}");
        at += 3;
        break;
      case DDS_OP_VAL_SEQ:
        out.push_back("SEQ<" + Code(DDS_OP_SUBTYPE(op), op) + ">");
        at += 2;
        break;
      default:
        out.push_back(Code(DDS_OP_TYPE(op), op));
        at += 2;
        break;
    }
  }
}

template <typename Message>
void ExpectDescriptorMatches(const std::string& msg) {
  const dds_topic_descriptor_t* d = TopicTraits<Message>::descriptor();
  EXPECT_EQ(std::string(d->m_typename), DdsTypeName(msg));
  EXPECT_EQ(d->m_nkeys, 0u) << msg << ": ROS 2 messages have no keys";
  std::vector<std::string> expected, generated;
  Expected(msg, expected);
  Walk(d->m_ops, 0, generated);
  EXPECT_EQ(generated, expected) << msg;
}

TEST(Ros2ConformanceTest, GeneratedDescriptorsFollowTheUpstreamDefinitions) {
  ExpectDescriptorMatches<ros2::String>("std_msgs/String");
  ExpectDescriptorMatches<ros2::Image>("sensor_msgs/Image");
  ExpectDescriptorMatches<ros2::JointState>("sensor_msgs/JointState");
  ExpectDescriptorMatches<ros2::JointAnglesWithSpeed>("naoqi_bridge_msgs/JointAnglesWithSpeed");
}

// --- The wire side: a sample's value tree, encoded by hand in XCDR1 (little endian). ----------

struct Value;
using Record = std::map<std::string, Value>;
struct Value {
  std::variant<std::int64_t, double, std::string, std::vector<Value>, Record> v;
  const Value& operator[](const std::string& field) const { return std::get<Record>(v).at(field); }
  std::int64_t i() const { return std::get<std::int64_t>(v); }
  double d() const { return std::get<double>(v); }
  const std::string& s() const { return std::get<std::string>(v); }
  const std::vector<Value>& seq() const { return std::get<std::vector<Value>>(v); }
};

// Deterministic, distinct values for every field, from the definition alone.
Value Sample(const std::string& type, int& counter) {
  if (type.size() > 2 && type.substr(type.size() - 2) == "[]") {
    std::vector<Value> items;
    for (int k = 0; k < 3; ++k) items.push_back(Sample(type.substr(0, type.size() - 2), counter));
    return {items};
  }
  if (type.find('/') != std::string::npos) {
    Record record;
    for (const Field& f : Upstream().at(type)) record[f.name] = Sample(f.type, counter);
    return {record};
  }
  ++counter;
  if (type == "string") return {std::string("s") + std::to_string(counter)};
  if (type == "float32" || type == "float64") return {counter + 0.25};
  if (type == "int32") return {std::int64_t{-counter}};
  return {std::int64_t{counter}};
}

class Xcdr1 {
 public:
  std::vector<std::uint8_t> bytes;
  void Align(std::size_t n) {
    while (bytes.size() % n != 0) bytes.push_back(0);
  }
  template <typename T>
  void Put(T value) {
    Align(sizeof(T));  // XCDR1 aligns every primitive to its size, 8-byte ones included
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void Encode(const std::string& type, const Value& value) {
    if (type.size() > 2 && type.substr(type.size() - 2) == "[]") {
      Put(static_cast<std::uint32_t>(value.seq().size()));
      for (const Value& item : value.seq()) Encode(type.substr(0, type.size() - 2), item);
    } else if (type.find('/') != std::string::npos) {
      for (const Field& f : Upstream().at(type)) Encode(f.type, value[f.name]);
    } else if (type == "string") {
      Put(static_cast<std::uint32_t>(value.s().size() + 1));
      bytes.insert(bytes.end(), value.s().begin(), value.s().end());
      bytes.push_back(0);
    } else if (type == "int32") {
      Put(static_cast<std::int32_t>(value.i()));
    } else if (type == "uint32") {
      Put(static_cast<std::uint32_t>(value.i()));
    } else if (type == "uint8") {
      Put(static_cast<std::uint8_t>(value.i()));
    } else if (type == "float32") {
      Put(static_cast<float>(value.d()));
    } else if (type == "float64") {
      Put(value.d());
    } else {
      ADD_FAILURE() << "no encoding for " << type;
    }
  }
};

// The mirrors filled from the value tree by the upstream field names.
ros2::Header ToHeader(const Value& v) {
  return {{static_cast<std::int32_t>(v["stamp"]["sec"].i()),
           static_cast<std::uint32_t>(v["stamp"]["nanosec"].i())},
          v["frame_id"].s()};
}
template <typename T>
std::vector<T> Numbers(const Value& v) {
  std::vector<T> out;
  for (const Value& item : v.seq()) {
    if constexpr (std::is_floating_point_v<T>) {
      out.push_back(static_cast<T>(item.d()));
    } else {
      out.push_back(static_cast<T>(item.i()));
    }
  }
  return out;
}
std::vector<std::string> Strings(const Value& v) {
  std::vector<std::string> out;
  for (const Value& item : v.seq()) out.push_back(item.s());
  return out;
}

ros2::String Mirror(const Value& v, ros2::String*) {
  return {v["data"].s()};
}
ros2::Image Mirror(const Value& v, ros2::Image*) {
  ros2::Image m;
  m.header = ToHeader(v["header"]);
  m.height = static_cast<std::uint32_t>(v["height"].i());
  m.width = static_cast<std::uint32_t>(v["width"].i());
  m.encoding = v["encoding"].s();
  m.is_bigendian = static_cast<std::uint8_t>(v["is_bigendian"].i());
  m.step = static_cast<std::uint32_t>(v["step"].i());
  m.data = Numbers<std::uint8_t>(v["data"]);
  return m;
}
ros2::JointState Mirror(const Value& v, ros2::JointState*) {
  return {ToHeader(v["header"]), Strings(v["name"]), Numbers<double>(v["position"]),
          Numbers<double>(v["velocity"]), Numbers<double>(v["effort"])};
}
ros2::JointAnglesWithSpeed Mirror(const Value& v, ros2::JointAnglesWithSpeed*) {
  ros2::JointAnglesWithSpeed m;
  m.header = ToHeader(v["header"]);
  m.joint_names = Strings(v["joint_names"]);
  m.joint_angles = Numbers<float>(v["joint_angles"]);
  m.speed = static_cast<float>(v["speed"].d());
  m.relative = static_cast<std::uint8_t>(v["relative"].i());
  return m;
}

// Writes `message` and takes it back as serialized data: the bytes Cyclone puts on the wire.
template <typename Message>
std::vector<std::uint8_t> Serialized(const Message& message, const std::string& topic_name) {
  Participant participant;
  Topic<Message> topic(participant, topic_name);
  Qos qos = qos::RosCommand();
  Entity reader(Check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                      "conformance reader"));
  Entity writer(Check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr),
                      "conformance writer"));
  Publish(writer.handle(), message);
  struct ddsi_serdata* data = nullptr;
  dds_sample_info_t info;
  dds_return_t n = 0;
  for (int attempt = 0; attempt < 2000 && n <= 0; ++attempt) {
    n = dds_takecdr(reader.handle(), &data, 1, &info, 0);
    if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (n <= 0) {
    ADD_FAILURE() << "no sample came back on " << topic_name;
    return {};
  }
  std::vector<std::uint8_t> bytes(ddsi_serdata_size(data));
  ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(data);
  return bytes;
}

std::string TopicFor(std::string msg) {
  for (char& c : msg) {
    if (c == '/') c = '_';
  }
  return "conformance_" + msg;
}

template <typename Message>
void ExpectWireMatches(const std::string& msg) {
  int counter = 0;
  const Value sample = Sample(msg, counter);
  Xcdr1 expected;
  expected.Encode(msg, sample);
  const std::vector<std::uint8_t> wire =
      Serialized(Mirror(sample, static_cast<Message*>(nullptr)), TopicFor(msg));
  ASSERT_GE(wire.size(), 4u) << msg;
  // Encapsulation header: CDR_LE (plain XCDR1, little endian), as ROS 2 over Cyclone sends.
  EXPECT_EQ(wire[0], 0x00) << msg;
  EXPECT_EQ(wire[1], 0x01) << msg << ": not CDR_LE";
  std::vector<std::uint8_t> body(wire.begin() + 4, wire.end());
  // The sender may pad the body to a multiple of 4 (flagged in the header's options).
  while (body.size() > expected.bytes.size() && body.back() == 0) body.pop_back();
  EXPECT_EQ(body, expected.bytes) << msg;
}

TEST(Ros2ConformanceTest, SerializedSamplesHaveTheUpstreamXcdr1Layout) {
  naoxcs::testing::IsolateDds();
  ExpectWireMatches<ros2::String>("std_msgs/String");
  ExpectWireMatches<ros2::Image>("sensor_msgs/Image");
  ExpectWireMatches<ros2::JointState>("sensor_msgs/JointState");
  ExpectWireMatches<ros2::JointAnglesWithSpeed>("naoqi_bridge_msgs/JointAnglesWithSpeed");
}

}  // namespace
}  // namespace naoxcs::dds
