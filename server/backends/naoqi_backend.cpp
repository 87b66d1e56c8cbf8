#include "server/backends/naoqi_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/config_checker.hpp"
#include "common/dds/writer.hpp"
#include "common/log.hpp"

namespace naoxcs::server {
namespace {

constexpr std::string_view kYaw = "HeadYaw";
constexpr std::string_view kPitch = "HeadPitch";
constexpr std::intptr_t kImageToken = 1;

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

struct NaoqiBackend::Dds {
  explicit Dds(std::uint32_t domain, const NaoqiBackend& owner)
      // naoqi_driver speaks plain ROS 2: this bridge stays unsecured even under --security.
      : participant(domain, std::nullopt),
        image_topic(participant, owner.TopicName("camera/front/image_raw")),
        joint_state_topic(participant, owner.TopicName("joint_states")),
        joint_angles_topic(participant, owner.TopicName("joint_angles")),
        speech_topic(participant, owner.TopicName("speech")),
        images(participant, image_topic),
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

void NaoqiBackendOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("connect_timeout_ms", static_cast<double>(connect_timeout.count()), 0);
  check.AtLeast("settle_ms", static_cast<double>(settle.count()), 0);
  check.Range("arrival_tolerance_rad", arrival_tolerance_rad, 0, 1, true);
  check.AtLeast("feedback_timeout_ms", static_cast<double>(feedback_timeout.count()), 0, true);
  check.ThrowIfAny("invalid naoqi-ros2 options");
}

NaoqiBackend::NaoqiBackend(const BackendOptions& options, NaoqiBackendOptions naoqi)
    : options_(options), naoqi_(naoqi) {
  naoqi_.Validate();
}

NaoqiBackend::~NaoqiBackend() = default;

std::uint32_t NaoqiBackend::capabilities() const {
  return msg::kCapSpeech | msg::kCapStreaming;
}

HeadLimits NaoqiBackend::limits() const {
  HeadLimits limits;  // NAO's joint range is the default
  limits.max_speed_rad_per_s = kMaxJointSpeedRadPerS;
  return limits;
}

std::string NaoqiBackend::TopicName(std::string_view base) const {
  std::string ns = options_.ros_namespace;
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  while (!ns.empty() && ns.back() == '/') ns.pop_back();
  return "rt/" + (ns.empty() ? std::string() : ns + "/") + std::string(base);
}

void NaoqiBackend::Start() {
  dds_ = std::make_unique<Dds>(options_.domain, *this);
  if (!dds_->images.WaitForWriters(1, naoqi_.connect_timeout)) {
    NAOXCS_LOG(kWarn, "no naoqi_driver publishes "
                          << dds_->image_topic.name() << " on domain " << options_.domain
                          << " after " << naoqi_.connect_timeout.count()
                          << " ms; is it running with the same "
                             "ROS_DOMAIN_ID and reachable? Waiting for it");
  } else {
    NAOXCS_LOG(kInfo, "naoqi_driver found on " << dds_->image_topic.name());
  }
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
  Drain();
  const std::int64_t now = NowNs();
  motion_ = Motion{EstimatedPose(now), target, speed_rad_per_s, now};
  commanded_ = target;
  SendAngles(target, speed_rad_per_s / kMaxJointSpeedRadPerS);
}

void NaoqiBackend::HaltHead() {
  if (!dds_) return;
  Drain();
  const msg::HeadPose here = EstimatedPose(NowNs());
  motion_.reset();
  commanded_ = here;
  // Commanding the present position at full speed is how naoqi stops a joint where it is.
  SendAngles(here, 1.0);
}

msg::HeadPose NaoqiBackend::EstimatedPose(std::int64_t now_ns) const {
  const bool feedback_fresh =
      measured_ &&
      now_ns - measured_at_ns_ <=
          std::chrono::duration_cast<std::chrono::nanoseconds>(naoqi_.feedback_timeout).count();
  if (feedback_fresh) return *measured_;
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
    }
  }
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
        NAOXCS_LOG(kWarn, "dropping images in encoding '"
                              << image.encoding
                              << "': naoxcs needs rgb8 or bgr8 (set naoqi_driver's camera "
                                 "colour space to RGB)");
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
    latest_frame_ = std::move(frame);
    latest_frame_seen_ns_ = now;
  }
}

HeadReading NaoqiBackend::ReadHead() {
  if (!dds_) throw std::logic_error("naoqi-ros2 backend used before Start()");
  Drain();
  HeadReading reading;
  reading.pose = EstimatedPose(NowNs());
  if (motion_) {
    const double off = std::max(std::abs(reading.pose.yaw_rad - motion_->target.yaw_rad),
                                std::abs(reading.pose.pitch_rad - motion_->target.pitch_rad));
    if (off <= naoqi_.arrival_tolerance_rad) {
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
  const std::int64_t accept_from =
      not_before_ns + std::chrono::duration_cast<std::chrono::nanoseconds>(naoqi_.settle).count();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    Drain();
    if (latest_frame_ && latest_frame_seen_ns_ >= accept_from) return latest_frame_;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    // Wake on the next image, or when the settle time has passed for one already here.
    auto wait = deadline - now;
    if (latest_frame_) {
      const auto until_settled = std::chrono::nanoseconds(accept_from - latest_frame_seen_ns_);
      if (until_settled < wait) wait = until_settled;
    }
    dds_->wait_set.Wait(std::max<std::chrono::nanoseconds>(wait, std::chrono::milliseconds(1)));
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
