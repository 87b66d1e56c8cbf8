#include "server/backends/naoqi_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/config_checker.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"
#include "common/log.hpp"
#include "server/backends/naoqi_dds_config.hpp"
#include "server/backends/naoqi_head_limits.hpp"

namespace naoxcs::server {
namespace {

constexpr std::string_view kYaw = "HeadYaw";
constexpr std::string_view kPitch = "HeadPitch";
constexpr std::intptr_t kImageToken = 1;

// naoqi_driver2's names (src/naoqi_driver.cpp): the camera's is relative, the others absolute.
constexpr std::string_view kCameraName = "camera/front/image_raw";
constexpr std::string_view kJointStatesName = "/joint_states";
constexpr std::string_view kJointAnglesName = "/joint_angles";
constexpr std::string_view kSpeechName = "/speech";

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t ToNs(std::chrono::milliseconds duration) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(duration).count();
}

double Off(const msg::HeadPose& a, const msg::HeadPose& b) {
  return std::max(std::abs(a.yaw_rad - b.yaw_rad), std::abs(a.pitch_rad - b.pitch_rad));
}

dds::Qos ImageQos(bool reliable) {
  dds::Qos q = dds::qos::RosSensor();
  if (reliable) dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  return q;
}

std::string DroppedEncodingAdvice(const std::string& encoding, const std::string& topic) {
  std::ostringstream out;
  out << "dropping images in encoding '" << encoding << "' on " << topic
      << ": naoxcs needs rgb8 or bgr8. naoqi_driver's front camera always publishes rgb8 (its "
         "boot_config.json sets only the camera's enabled, resolution and fps), so this topic "
         "carries another stream";
  if (encoding == "16UC1") out << " (16UC1 is the depth or infrared camera's)";
  out << ": check --naoqi-namespace and that no other node publishes on " << topic;
  return out.str();
}

}  // namespace

struct NaoqiBackend::Dds {
  Dds(std::uint32_t domain, const NaoqiBackend& owner, bool reliable_images)
      // naoqi_driver speaks plain ROS 2: this bridge stays unsecured even under --security.
      : participant(domain, std::nullopt),
        image_topic(participant, owner.TopicName(kCameraName)),
        joint_state_topic(participant, owner.TopicName(kJointStatesName)),
        joint_angles_topic(participant, owner.TopicName(kJointAnglesName)),
        speech_topic(participant, owner.TopicName(kSpeechName)),
        images(participant, image_topic, ImageQos(reliable_images)),
        joint_states(participant, joint_state_topic),
        joint_angles(participant, joint_angles_topic),
        speech(participant, speech_topic),
        image_arrived(images.handle()),
        wait_set(participant) {
    wait_set.Attach(image_arrived.handle(), kImageToken);
  }

  dds::Participant participant;
  dds::Topic<ros2::Image> image_topic;
  dds::Topic<ros2::JointState> joint_state_topic;
  dds::Topic<ros2::JointAnglesWithSpeed> joint_angles_topic;
  dds::Topic<ros2::String> speech_topic;
  dds::Reader<ros2::Image> images;
  dds::Reader<ros2::JointState> joint_states;
  dds::Writer<ros2::JointAnglesWithSpeed> joint_angles;
  dds::Writer<ros2::String> speech;
  dds::ReadCondition image_arrived;
  dds::WaitSet wait_set;
};

NaoqiBackend::NaoqiBackend(const BackendOptions& options) : naoqi_(options.naoqi) {
  naoqi_.Validate();
}

NaoqiBackend::~NaoqiBackend() = default;

std::uint32_t NaoqiBackend::capabilities() const {
  return msg::kCapSpeech | msg::kCapStreaming;
}

HeadLimits NaoqiBackend::limits() const {
  return NaoHeadLimits(kMaxJointSpeedRadPerS);
}

std::string NaoqiBackend::TopicName(std::string_view ros_name) const {
  if (!ros_name.empty() && ros_name.front() == '/') return "rt" + std::string(ros_name);
  std::string ns = naoqi_.ros_namespace;
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  while (!ns.empty() && ns.back() == '/') ns.pop_back();
  return "rt/" + (ns.empty() ? std::string() : ns + "/") + std::string(ros_name);
}

std::string NaoqiBackend::MissingDriverTopics() const {
  if (!dds_) return "not started";
  std::string missing;
  auto add = [&missing](const std::string& line) {
    missing += (missing.empty() ? "" : "; ") + line;
  };
  if (dds_->joint_states.matched() == 0) {
    add("no publisher on " + dds_->joint_state_topic.name());
  }
  if (dds_->images.matched() == 0) add("no publisher on " + dds_->image_topic.name());
  if (dds_->joint_angles.matched() == 0) {
    add("no subscriber on " + dds_->joint_angles_topic.name());
  }
  return missing;
}

std::string NaoqiBackend::DriverStatus() {
  const std::string missing = MissingDriverTopics();
  return missing.empty() ? "present" : "missing: " + missing;
}

void NaoqiBackend::Start() {
  RequireUntaggedDiscovery();
  dds_ = std::make_unique<Dds>(naoqi_.domain, *this, naoqi_.reliable_images);
  if (dds::WaitUntil([this] { return MissingDriverTopics().empty(); }, naoqi_.connect_timeout)) {
    NAOXCS_LOG(kInfo, "naoqi_driver found on domain " << naoqi_.domain);
    return;
  }
  std::ostringstream why;
  why << "naoqi_driver not found on domain " << naoqi_.domain << " after "
      << naoqi_.connect_timeout.count() << " ms (" << MissingDriverTopics()
      << "); is it running with RMW_IMPLEMENTATION=rmw_cyclonedds_cpp, the same ROS_DOMAIN_ID, "
         "and reachable? `naoxcs-server --backend naoqi-ros2 --check` says what is missing";
  if (naoqi_.require_driver) {
    dds_.reset();
    throw std::runtime_error(why.str());
  }
  NAOXCS_LOG(kWarn, why.str() << "; commands are refused until it is there");
}

void NaoqiBackend::Stop() {
  if (!dds_) return;
  HaltHead();
  dds_.reset();
}

void NaoqiBackend::SendAngles(const msg::HeadPose& pose, double speed_fraction) {
  ros2::JointAnglesWithSpeed command;
  const std::int64_t now = WallNowNs();
  command.header.stamp.sec = static_cast<std::int32_t>(now / 1'000'000'000);
  command.header.stamp.nanosec = static_cast<std::uint32_t>(now % 1'000'000'000);
  command.joint_names = {std::string(kYaw), std::string(kPitch)};
  command.joint_angles = {static_cast<float>(pose.yaw_rad), static_cast<float>(pose.pitch_rad)};
  command.speed = static_cast<float>(std::clamp(speed_fraction, 0.01, 1.0));
  command.relative = 0;
  dds_->joint_angles.Write(command);
}

void NaoqiBackend::MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) {
  if (!dds_) throw std::logic_error("naoqi-ros2 backend used before Start()");
  // Without the driver a move would run on invented poses; refuse it with the reason instead.
  if (const std::string missing = MissingDriverTopics(); !missing.empty()) {
    throw std::runtime_error("naoqi_driver missing: " + missing);
  }
  Drain();
  const std::int64_t now = NowNs();
  motion_ = Motion{EstimatedPose(now), target, speed_rad_per_s, now};
  note_.clear();
  still_pose_ = motion_->from;
  still_since_ns_ = now;
  commanded_ = target;
  SendAngles(target, speed_rad_per_s / kMaxJointSpeedRadPerS);
}

void NaoqiBackend::HaltHead() {
  if (!dds_) return;
  Drain();
  const std::int64_t now = NowNs();
  motion_.reset();
  if (!FeedbackFresh(now)) {
    NAOXCS_LOG(kWarn, "halting without a fresh joint state: no halt command sent");
    return;
  }
  // The measured pose at a moderate speed stops the head where it is without a snap.
  commanded_ = *measured_;
  SendAngles(*measured_, naoqi_.halt_speed_fraction);
}

bool NaoqiBackend::FeedbackFresh(std::int64_t now_ns) const {
  return measured_ && now_ns - measured_at_ns_ <= ToNs(naoqi_.feedback_timeout);
}

bool NaoqiBackend::Stationary(std::int64_t now_ns) const {
  return FeedbackFresh(now_ns) && now_ns - still_since_ns_ >= ToNs(naoqi_.stationary_window);
}

msg::HeadPose NaoqiBackend::EstimatedPose(std::int64_t now_ns) const {
  if (FeedbackFresh(now_ns)) return *measured_;
  if (!motion_) return measured_.value_or(commanded_);
  // Open loop: both joints travel at the commanded speed from where the move began.
  const double elapsed_s = static_cast<double>(now_ns - motion_->start_ns) * 1e-9;
  const double travel = motion_->speed_rad_per_s * elapsed_s;
  auto approach = [travel](double from, double to) {
    return std::abs(to - from) <= travel ? to : from + std::copysign(travel, to - from);
  };
  return msg::HeadPose{approach(motion_->from.yaw_rad, motion_->target.yaw_rad),
                       approach(motion_->from.pitch_rad, motion_->target.pitch_rad)};
}

void NaoqiBackend::Drain() {
  const std::int64_t now = NowNs();
  auto states = dds_->joint_states.Take();
  for (const ros2::JointState& state : states.samples) {
    std::optional<double> yaw, pitch;
    for (std::size_t i = 0; i < state.name.size(); ++i) {
      if (state.name[i] == kYaw) yaw = state.position[i];
      if (state.name[i] == kPitch) pitch = state.position[i];
    }
    if (yaw && pitch) {
      measured_ = msg::HeadPose{*yaw, *pitch};
      measured_at_ns_ = now;
      if (Off(*measured_, still_pose_) > naoqi_.stationary_rad) {
        still_pose_ = *measured_;
        still_since_ns_ = now;
      }
    }
  }
  TakeImages(now);
}

void NaoqiBackend::TakeImages(std::int64_t now) {
  auto images = dds_->images.Take();
  rejected_images_ += images.malformed;
  for (ros2::Image& image : images.samples) {
    msg::CameraFrame frame;
    if (image.encoding == "rgb8") {
      frame.encoding = msg::PixelEncoding::kRgb8;
    } else if (image.encoding == "bgr8") {
      frame.encoding = msg::PixelEncoding::kBgr8;
    } else {
      if (rejected_images_++ == 0) {
        NAOXCS_LOG(kWarn, DroppedEncodingAdvice(image.encoding, dds_->image_topic.name()));
      }
      continue;
    }
    if (image.step < image.width * 3) {
      ++rejected_images_;
      continue;
    }
    frame.seq = ++frame_seq_;
    const std::int64_t stamp =
        std::int64_t{image.header.stamp.sec} * 1'000'000'000 + image.header.stamp.nanosec;
    frame.stamp_ns = stamp > 0 ? stamp : now;
    frame.width = image.width;
    frame.height = image.height;
    frame.step_bytes = image.step;
    frame.pose = EstimatedPose(now);
    frame.pixels = std::move(image.data);
    frames_.push_back(Arrived{now, std::move(frame)});
    while (frames_.size() > naoqi_.settle_frames) frames_.pop_front();
  }
}

HeadReading NaoqiBackend::ReadHead() {
  if (!dds_) throw std::logic_error("naoqi-ros2 backend used before Start()");
  Drain();
  const std::int64_t now = NowNs();
  HeadReading reading;
  reading.pose = EstimatedPose(now);
  if (motion_) {
    const double off = Off(reading.pose, motion_->target);
    if (off <= naoqi_.arrival_tolerance_rad) {
      // Arrived open loop (no fresh joint state): the target is the pose known until a joint
      // state comes, not the stale measurement from before the move.
      if (!FeedbackFresh(now)) measured_ = motion_->target;
      motion_.reset();
    } else if (Stationary(now)) {
      std::ostringstream note;
      note.precision(3);
      note << "stopped short: head still at yaw " << reading.pose.yaw_rad << ", pitch "
           << reading.pose.pitch_rad << ", " << off << " rad from the target (yaw "
           << motion_->target.yaw_rad << ", pitch " << motion_->target.pitch_rad << ")";
      note_ = note.str();
      motion_.reset();
    } else {
      reading.moving = true;
    }
  }
  return reading;
}

std::optional<msg::CameraFrame> NaoqiBackend::CaptureFrame(std::int64_t not_before_ns,
                                                           std::chrono::milliseconds timeout) {
  if (!dds_) throw std::logic_error("naoqi-ros2 backend used before Start()");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    Drain();
    const auto after = std::count_if(frames_.begin(), frames_.end(),
                                     [&](const Arrived& a) { return a.seen_ns >= not_before_ns; });
    if (after >= static_cast<std::ptrdiff_t>(naoqi_.settle_frames)) return frames_.back().frame;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    dds_->wait_set.Wait(
        std::max<std::chrono::nanoseconds>(deadline - now, std::chrono::milliseconds(1)));
  }
}

std::int64_t NaoqiBackend::NowNs() {
  return WallNowNs();
}

void NaoqiBackend::Say(std::string_view text) {
  if (!dds_) throw std::logic_error("naoqi-ros2 backend used before Start()");
  NAOXCS_LOG(kInfo, "saying: " << text);
  dds_->speech.Write(ros2::String{std::string(text)});
}

ChangeResult NaoqiBackend::ApplyEnvironmentChange(const msg::EnvironmentChange& change) {
  std::ostringstream what;
  what.precision(3);
  switch (change.kind) {
    case msg::EnvironmentChangeKind::kMoveTarget:
      what << "move the red target to yaw " << change.yaw_rad << " rad, pitch " << change.pitch_rad
           << " rad as seen from the robot";
      break;
    case msg::EnvironmentChangeKind::kRotateBody:
      what << "turn the robot's body by " << change.yaw_rad << " rad ("
           << change.yaw_rad * 180.0 / M_PI << " degrees, positive to its left)";
      break;
    case msg::EnvironmentChangeKind::kScenario:
      what << "set up the scene '" << change.scenario << "'";
      break;
    case msg::EnvironmentChangeKind::kRandomize:
      what << "put the red target somewhere new";
      break;
  }
  what << ", then confirm in the console";
  return ChangeResult{msg::ChangeOutcome::kOperatorMustAct, what.str()};
}

}  // namespace naoxcs::server
