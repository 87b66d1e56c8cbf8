#include "server/backends/naoqi_doctor.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "common/dds/match.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "common/dds/topic.hpp"
#include "server/backend_options.hpp"
#include "server/backends/naoqi_backend.hpp"
#include "server/backends/naoqi_dds_config.hpp"

namespace naoxcs::server {
namespace {

struct Endpoint {
  bool publication = false;
  std::string topic;
  std::string type;
  bool reliable = false;
};

// One endpoint naoxcs needs from naoqi_driver.
struct Need {
  std::string ros_name;  // as naoqi_driver names it
  std::string topic;     // the DDS name
  std::string type;
  bool publication;     // the driver publishes it (else it subscribes)
  bool needs_reliable;  // naoxcs's side is reliable
};

constexpr const char* kNobodyFix =
    "no ROS 2 node is visible at all: start naoqi_driver (ros2 launch naoqi_driver "
    "naoqi_driver.launch.py nao_ip:=<robot>) with RMW_IMPLEMENTATION=rmw_cyclonedds_cpp (Humble "
    "and Jazzy default to Fast DDS, which naoxcs cannot see); use the same ROS_DOMAIN_ID as "
    "--domain; unset ROS_LOCALHOST_ONLY / ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST on the driver "
    "when it runs on another machine; run naoxcs with --dds-config config/cyclonedds-network.xml "
    "and NAOXCS_DDS_INTERFACE set to the interface that reaches the driver; if the network drops "
    "multicast (many WiFi access points do) or a firewall blocks UDP 7400-7600, add the driver "
    "host as a unicast peer (see docs/naoqi.md)";

bool Reliable(const dds_qos_t* qos) {
  dds_reliability_kind_t kind = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t blocking = 0;
  return qos != nullptr && dds_qget_reliability(qos, &kind, &blocking) &&
         kind == DDS_RELIABILITY_RELIABLE;
}

void TakeEndpoints(dds_entity_t reader, bool publication, const dds_guid_t& self,
                   std::map<std::string, Endpoint>& seen) {
  constexpr std::size_t kBatch = 64;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (!infos[i].valid_data || ep->topic_name == nullptr) continue;
      if (std::equal(std::begin(ep->participant_key.v), std::end(ep->participant_key.v),
                     std::begin(self.v))) {
        continue;  // the doctor's own readers
      }
      Endpoint endpoint{publication, ep->topic_name, ep->type_name ? ep->type_name : "",
                        Reliable(ep->qos)};
      std::ostringstream key;
      key << (publication ? "P " : "S ") << endpoint.topic << " " << endpoint.type << " "
          << endpoint.reliable;
      seen[key.str()] = endpoint;
    }
    dds_return_loan(reader, samples, n);
    if (static_cast<std::size_t>(n) < kBatch) return;
  }
}

std::vector<Need> Needs(const NaoqiDoctorOptions& options) {
  BackendOptions backend;
  backend.naoqi.ros_namespace = options.ros_namespace;
  const NaoqiBackend names(backend);
  auto type = [](const dds_topic_descriptor_t* d) { return std::string(d->m_typename); };
  using dds::TopicTraits;
  return {
      {"camera/front/image_raw", names.TopicName("camera/front/image_raw"),
       type(TopicTraits<ros2::Image>::descriptor()), true, options.reliable_images},
      {"/joint_states", names.TopicName("/joint_states"),
       type(TopicTraits<ros2::JointState>::descriptor()), true, false},
      {"/joint_angles", names.TopicName("/joint_angles"),
       type(TopicTraits<ros2::JointAnglesWithSpeed>::descriptor()), false, true},
      {"/speech", names.TopicName("/speech"), type(TopicTraits<ros2::String>::descriptor()), false,
       true},
  };
}

std::string Side(bool publication) {
  return publication ? "publisher" : "subscriber";
}

DoctorCheck CheckNeed(const Need& need, const std::vector<Endpoint>& all) {
  DoctorCheck check;
  check.name = Side(need.publication) + " of " + need.topic;
  std::vector<Endpoint> here;
  for (const Endpoint& e : all) {
    if (e.publication == need.publication && e.topic == need.topic) here.push_back(e);
  }
  if (here.empty()) {
    const bool any_ros = std::any_of(
        all.begin(), all.end(), [](const Endpoint& e) { return e.topic.rfind("rt/", 0) == 0; });
    // Same name under another namespace?
    const std::string tail = "/" + need.ros_name.substr(need.ros_name.front() == '/' ? 1 : 0);
    for (const Endpoint& e : all) {
      if (e.publication == need.publication && e.topic.size() > tail.size() &&
          e.topic.compare(e.topic.size() - tail.size(), tail.size(), tail) == 0) {
        std::string ns = e.topic.substr(3, e.topic.size() - tail.size() - 3);
        check.detail = "not found; the driver offers " + e.topic;
        check.fix = need.ros_name.front() == '/'
                        ? "naoqi_driver names this topic absolutely; check the driver's remappings"
                        : "run with --naoqi-namespace " + (ns.empty() ? "\"\"" : ns);
        return check;
      }
    }
    check.detail = "not found";
    check.fix = any_ros ? "other ROS 2 topics are visible but not this one: is this naoqi_driver "
                          "(2.x) with the " +
                              std::string(need.publication ? "converter" : "subscriber") +
                              " enabled (share/boot_config.json)?"
                        : kNobodyFix;
    return check;
  }
  const auto right_type = std::find_if(here.begin(), here.end(),
                                       [&](const Endpoint& e) { return e.type == need.type; });
  if (right_type == here.end()) {
    check.detail = "type " + here.front().type + ", expected " + need.type;
    check.fix =
        "another message type is published under this name: naoxcs speaks naoqi_driver2's "
        "sensor_msgs/std_msgs/naoqi_bridge_msgs types; check which node owns the topic (ros2 "
        "topic info -v " +
        need.ros_name + ")";
    return check;
  }
  // A reliable reader does not match a best-effort writer; the reverse matches.
  const bool writer_reliable = need.publication ? right_type->reliable : true;
  const bool reader_reliable = need.publication ? need.needs_reliable : right_type->reliable;
  if (reader_reliable && !writer_reliable) {
    check.detail = "the publisher is best effort and the subscriber reliable: they never match";
    check.fix = need.publication ? "run naoxcs-server with --best-effort-images (or make the "
                                   "driver's publisher reliable, its default)"
                                 : "make the driver's subscriber best effort";
    return check;
  }
  check.ok = true;
  check.detail = need.type + (right_type->reliable ? ", reliable" : ", best effort");
  return check;
}

// The newest sample within `timeout`, counting malformed ones.
template <typename Message>
std::optional<Message> TakeOne(dds::Reader<Message>& reader, std::chrono::milliseconds timeout,
                               std::size_t& malformed) {
  std::optional<Message> sample;
  dds::WaitUntil(
      [&] {
        auto taken = reader.Take();
        malformed += taken.malformed;
        if (!taken.samples.empty()) sample = std::move(taken.samples.back());
        return sample.has_value();
      },
      timeout);
  return sample;
}

DoctorCheck CheckImage(const dds::Participant& participant, const Need& need,
                       const NaoqiDoctorOptions& options) {
  DoctorCheck check;
  check.name = "one image on " + need.topic;
  dds::Topic<ros2::Image> topic(participant, need.topic);
  dds::Qos qos = dds::qos::RosSensor();
  if (options.reliable_images)
    dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds::Reader<ros2::Image> reader(participant, topic, qos);
  std::size_t malformed = 0;
  const std::optional<ros2::Image> image = TakeOne(reader, options.sample_timeout, malformed);
  if (!image) {
    check.detail = malformed > 0
                       ? std::to_string(malformed) + " malformed images"
                       : "none within " + std::to_string(options.sample_timeout.count()) + " ms";
    check.fix =
        "naoqi_driver publishes images only while subscribed and once it has the "
        "camera: check the driver's log; if images are large and the link lossy, run "
        "the driver next to the server (docs/naoqi.md)";
    return check;
  }
  std::ostringstream detail;
  detail << image->width << "x" << image->height << " " << image->encoding << ", step "
         << image->step;
  check.detail = detail.str();
  if (image->encoding != "rgb8" && image->encoding != "bgr8") {
    check.fix =
        "naoxcs needs rgb8 or bgr8; naoqi_driver's front camera publishes rgb8, so this "
        "topic carries another stream";
    return check;
  }
  if (image->step < image->width * 3) {
    check.fix = "the step is shorter than a row of pixels: the publisher is broken";
    return check;
  }
  check.ok = true;
  return check;
}

DoctorCheck CheckJointState(const dds::Participant& participant, const Need& need,
                            const NaoqiDoctorOptions& options) {
  DoctorCheck check;
  check.name = "HeadYaw and HeadPitch in " + need.topic;
  dds::Topic<ros2::JointState> topic(participant, need.topic);
  dds::Reader<ros2::JointState> reader(participant, topic);
  std::size_t malformed = 0;
  const std::optional<ros2::JointState> state = TakeOne(reader, options.sample_timeout, malformed);
  if (!state) {
    check.detail =
        "no joint state within " + std::to_string(options.sample_timeout.count()) + " ms";
    check.fix = "naoqi_driver publishes joint states always at 50 Hz: check its log";
    return check;
  }
  const auto has = [&](const char* joint) {
    return std::find(state->name.begin(), state->name.end(), joint) != state->name.end();
  };
  check.detail = std::to_string(state->name.size()) + " joints";
  if (!has("HeadYaw") || !has("HeadPitch")) {
    check.fix = "the joint names lack HeadYaw/HeadPitch: this is not a NAO's joint_states";
    return check;
  }
  check.ok = true;
  return check;
}

}  // namespace

bool DoctorReport::ok() const {
  return std::all_of(checks.begin(), checks.end(), [](const DoctorCheck& c) { return c.ok; });
}

void DoctorReport::Print(std::ostream& out) const {
  std::string last_fix;
  for (const DoctorCheck& check : checks) {
    out << (check.ok ? "[ ok ] " : "[FAIL] ") << check.name;
    if (!check.detail.empty()) out << ": " << check.detail;
    out << "\n";
    if (!check.ok && !check.fix.empty()) {
      out << "       fix: " << (check.fix == last_fix ? "as above" : check.fix) << "\n";
      last_fix = check.fix;
    }
  }
  out << "ROS 2 topics discovered (" << discovered.size() << "):\n";
  for (const std::string& line : discovered) out << "  " << line << "\n";
  out << (ok() ? "all checks passed\n" : "some checks failed\n");
}

int RunBackendCheck(const std::string& backend_name, const BackendOptions& options,
                    std::ostream& out) {
  if (backend_name != "naoqi-ros2") {
    throw std::invalid_argument("--check needs --backend naoqi-ros2 (the " + backend_name +
                                " backend has no driver to check)");
  }
  NaoqiDoctorOptions doctor;
  doctor.domain = options.naoqi.domain;
  doctor.ros_namespace = options.naoqi.ros_namespace;
  doctor.reliable_images = options.naoqi.reliable_images;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  doctor.cyclonedds_uri = uri != nullptr ? uri : "";
  out << "naoxcs-server --check: naoqi_driver on DDS domain " << doctor.domain
      << (doctor.cyclonedds_uri.empty() ? " (Cyclone's default configuration)"
                                        : " with " + doctor.cyclonedds_uri)
      << "\n";
  const DoctorReport report = RunNaoqiDoctor(doctor);
  report.Print(out);
  return report.ok() ? 0 : 1;
}

DoctorReport RunNaoqiDoctor(const NaoqiDoctorOptions& options) {
  DoctorReport report;
  DoctorCheck config{"DDS configuration without a discovery tag", true, "", ""};
  if (const std::string tag = DiscoveryTag(options.cyclonedds_uri); !tag.empty()) {
    config.ok = false;
    config.detail = "tag '" + tag + "' set by " + options.cyclonedds_uri;
    config.fix =
        "a tagged participant never discovers a ROS 2 node: use --dds-config "
        "config/cyclonedds-network.xml";
  }
  report.checks.push_back(config);

  const std::vector<Need> needs = Needs(options);
  // The driver speaks plain ROS 2: the check joins unsecured, as the backend's bridge does.
  dds::Participant participant(options.domain, std::nullopt);
  dds_guid_t self{};
  dds::Check(dds_get_guid(participant.handle(), &self), "participant guid");
  dds::Entity publications(dds::Check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "read DCPSPublication"));
  dds::Entity subscriptions(dds::Check(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "read DCPSSubscription"));
  std::map<std::string, Endpoint> seen;
  auto all = [&] {
    std::vector<Endpoint> out;
    for (const auto& [key, e] : seen) out.push_back(e);
    return out;
  };
  dds::WaitUntil(
      [&] {
        TakeEndpoints(publications.handle(), true, self, seen);
        TakeEndpoints(subscriptions.handle(), false, self, seen);
        const std::vector<Endpoint> now = all();
        return std::all_of(needs.begin(), needs.end(),
                           [&](const Need& n) { return CheckNeed(n, now).ok; });
      },
      options.discovery_time);
  const std::vector<Endpoint> endpoints = all();
  for (const Endpoint& e : endpoints) {
    if (e.topic.rfind("rt/", 0) != 0) continue;
    report.discovered.push_back(std::string(e.publication ? "publication " : "subscription ") +
                                e.topic + " " + e.type +
                                (e.reliable ? " reliable" : " best-effort"));
  }
  bool camera_ok = false;
  bool joints_ok = false;
  for (const Need& need : needs) {
    report.checks.push_back(CheckNeed(need, endpoints));
    if (need.ros_name == "camera/front/image_raw") camera_ok = report.checks.back().ok;
    if (need.ros_name == "/joint_states") joints_ok = report.checks.back().ok;
  }
  if (camera_ok) report.checks.push_back(CheckImage(participant, needs[0], options));
  if (joints_ok) report.checks.push_back(CheckJointState(participant, needs[1], options));
  return report;
}

}  // namespace naoxcs::server
