#include "server/fake_naoqi/fake_naoqi_driver.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "common/dds/topic.hpp"
#include "server/backends/naoqi_backend.hpp"
#include "server/backends/naoqi_head_limits.hpp"
#include "server/command_validator.hpp"

namespace naoxcs::server {
namespace {

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

ros2::Time Stamp(std::int64_t ns) {
  return {static_cast<std::int32_t>(ns / 1'000'000'000),
          static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

std::string CameraTopic(std::string ns) {
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  while (!ns.empty() && ns.back() == '/') ns.pop_back();
  return "rt/" + (ns.empty() ? std::string() : ns + "/") + "camera/front/image_raw";
}

dds::Qos ImagePublisherQos(bool reliable) {
  dds::Qos q = dds::qos::RosCommand();  // ROS's default profile, as image_transport uses
  if (!reliable) dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  return q;
}

dds_entity_t MakeWriter(const dds::Participant& participant, dds_entity_t topic,
                        const dds::Qos& qos) {
  return dds::Check(dds_create_writer(participant.handle(), topic, qos.get(), nullptr),
                    "create fake naoqi_driver writer");
}

void PaintRed(const msg::HeadPose& pose, std::uint32_t width, std::uint32_t height,
              std::vector<std::uint8_t>& rgb) {
  rgb.assign(std::size_t{width} * height * 3, 0);
  for (std::size_t p = 0; p < rgb.size(); p += 3) rgb[p] = 200;
  const float angles[2] = {static_cast<float>(pose.yaw_rad), static_cast<float>(pose.pitch_rad)};
  if (rgb.size() >= 3 + sizeof angles) std::memcpy(rgb.data() + 3, angles, sizeof angles);
}

}  // namespace

struct FakeNaoqiDriver::Dds {
  explicit Dds(const FakeNaoqiOptions& options)
      : participant(options.domain, std::nullopt),  // plain ROS 2, as naoqi_driver2
        joint_state_topic(participant, "rt/joint_states"),
        joint_state_writer(
            MakeWriter(participant, joint_state_topic.handle(), dds::qos::RosCommand())),
        speech_topic(participant, "rt/speech"),
        speech(participant, speech_topic) {
    if (options.wrong_image_type) {
      wrong_image_topic.emplace(participant, CameraTopic(options.ros_namespace));
      image_writer = dds::Entity(MakeWriter(participant, wrong_image_topic->handle(),
                                            ImagePublisherQos(options.reliable_images)));
    } else {
      image_topic.emplace(participant, CameraTopic(options.ros_namespace));
      image_writer = dds::Entity(MakeWriter(participant, image_topic->handle(),
                                            ImagePublisherQos(options.reliable_images)));
    }
    if (options.subscribe_joint_angles) {
      joint_angles_topic.emplace(participant, "rt/joint_angles");
      joint_angles.emplace(participant, *joint_angles_topic, dds::qos::RosCommand());
    }
  }

  dds::Participant participant;
  std::optional<dds::Topic<ros2::Image>> image_topic;
  std::optional<dds::Topic<ros2::String>> wrong_image_topic;
  dds::Entity image_writer;
  dds::Topic<ros2::JointState> joint_state_topic;
  dds::Entity joint_state_writer;
  std::optional<dds::Topic<ros2::JointAnglesWithSpeed>> joint_angles_topic;
  std::optional<dds::Reader<ros2::JointAnglesWithSpeed>> joint_angles;
  dds::Topic<ros2::String> speech_topic;
  dds::Reader<ros2::String> speech;
};

FakeNaoqiDriver::FakeNaoqiDriver(FakeNaoqiOptions options, Renderer renderer)
    : options_(std::move(options)),
      renderer_(renderer ? std::move(renderer) : Renderer(PaintRed)),
      dds_(std::make_unique<Dds>(options_)),
      thread_([this] { Loop(); }) {}

FakeNaoqiDriver::~FakeNaoqiDriver() {
  stop_ = true;
  thread_.join();
}

msg::HeadPose FakeNaoqiDriver::ExposedPose(const std::vector<std::uint8_t>& rgb) {
  float angles[2] = {0.0f, 0.0f};
  if (rgb.size() >= 3 + sizeof angles) std::memcpy(angles, rgb.data() + 3, sizeof angles);
  return {angles[0], angles[1]};
}

ros2::JointAnglesWithSpeed FakeNaoqiDriver::last_command() {
  std::lock_guard lock(mutex_);
  return last_command_;
}

std::size_t FakeNaoqiDriver::commands() {
  std::lock_guard lock(mutex_);
  return commands_;
}

std::vector<std::string> FakeNaoqiDriver::spoken() {
  std::lock_guard lock(mutex_);
  return spoken_;
}

msg::HeadPose FakeNaoqiDriver::pose() {
  std::lock_guard lock(mutex_);
  return joints_;
}

bool FakeNaoqiDriver::image_readers_reliable() {
  dds_instance_handle_t handles[16];
  const dds_return_t n = dds_get_matched_subscriptions(dds_->image_writer.handle(), handles, 16);
  if (n <= 0) return false;
  bool reliable = true;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 16); ++i) {
    dds_builtintopic_endpoint_t* reader =
        dds_get_matched_subscription_data(dds_->image_writer.handle(), handles[i]);
    if (reader == nullptr) continue;
    dds_reliability_kind_t kind = DDS_RELIABILITY_BEST_EFFORT;
    dds_duration_t blocking = 0;
    if (!dds_qget_reliability(reader->qos, &kind, &blocking) || kind != DDS_RELIABILITY_RELIABLE) {
      reliable = false;
    }
    dds_builtintopic_free_endpoint(reader);
  }
  return reliable;
}

void FakeNaoqiDriver::Loop() {
  using Clock = std::chrono::steady_clock;
  const auto frame_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.frame_rate_hz));
  const auto state_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.joint_state_rate_hz));
  auto last = Clock::now();
  auto next_frame = last + frame_period;
  auto next_state = last;
  while (!stop_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const auto now = Clock::now();
    Step(std::chrono::duration<double>(now - last).count());
    last = now;
    if (now >= next_state) {
      next_state += state_period;
      if (publish_joint_states) PublishJointState(WallNowNs());
    }
    if (now >= next_frame) {
      next_frame += frame_period;
      PublishImage(WallNowNs());
    }
  }
}

void FakeNaoqiDriver::Step(double dt_s) {
  std::lock_guard lock(mutex_);
  if (dds_->joint_angles) {
    static const HeadLimits kLimits = NaoHeadLimits(NaoqiBackend::kMaxJointSpeedRadPerS);
    for (auto& command : dds_->joint_angles->Take().samples) {
      last_command_ = command;
      ++commands_;
      msg::HeadPose target = command.relative ? joints_ : target_;
      for (std::size_t i = 0; i < command.joint_names.size(); ++i) {
        const double angle = command.joint_angles[i];
        if (command.joint_names[i] == "HeadYaw") {
          target.yaw_rad = command.relative ? joints_.yaw_rad + angle : angle;
        }
        if (command.joint_names[i] == "HeadPitch") {
          target.pitch_rad = command.relative ? joints_.pitch_rad + angle : angle;
        }
      }
      // ALMotion clamps to the joint limits; the servos stall short of targets near them.
      target.yaw_rad = std::clamp(target.yaw_rad, kLimits.yaw_min_rad, kLimits.yaw_max_rad);
      const auto [low, high] = PitchRangeAt(kLimits, target.yaw_rad);
      target.pitch_rad = std::clamp(target.pitch_rad, low, high);
      const double travel = target.pitch_rad - joints_.pitch_rad;
      if (target.pitch_rad > high - options_.stall_band_rad && travel > options_.stall_short_rad) {
        target.pitch_rad -= options_.stall_short_rad;
      } else if (target.pitch_rad < low + options_.stall_band_rad &&
                 -travel > options_.stall_short_rad) {
        target.pitch_rad += options_.stall_short_rad;
      }
      target_ = target;
      speed_rad_per_s_ = std::clamp(static_cast<double>(command.speed), 0.0, 1.0) *
                         NaoqiBackend::kMaxJointSpeedRadPerS;
    }
  }
  for (auto& text : dds_->speech.Take().samples) spoken_.push_back(text.data);
  const double step = speed_rad_per_s_ * dt_s;
  auto approach = [step](double& joint, double to) {
    const double gap = to - joint;
    joint = std::abs(gap) <= step ? to : joint + std::copysign(step, gap);
  };
  approach(joints_.yaw_rad, target_.yaw_rad);
  approach(joints_.pitch_rad, target_.pitch_rad);
}

void FakeNaoqiDriver::PublishJointState(std::int64_t stamp_ns) {
  ros2::JointState state;
  state.header.stamp = Stamp(stamp_ns);
  const msg::HeadPose now = pose();
  state.name = {"HeadYaw", "HeadPitch", "LShoulderPitch", "LShoulderRoll"};
  state.position = {now.yaw_rad, now.pitch_rad, 1.5, 0.1};
  state.velocity.assign(state.name.size(), 0.0);
  state.effort.assign(state.name.size(), 0.0);
  dds::Publish(dds_->joint_state_writer.handle(), state);
}

void FakeNaoqiDriver::PublishImage(std::int64_t stamp_ns) {
  // getImageRemote hands over the image the camera buffered at its previous frame.
  msg::HeadPose shown;
  {
    std::lock_guard lock(mutex_);
    shown = exposed_;
    exposed_ = joints_;
  }
  // naoqi_driver publishes a converter's message only while its topic has a subscriber.
  dds_publication_matched_status_t matched{};
  dds::Check(dds_get_publication_matched_status(dds_->image_writer.handle(), &matched),
             "image publication status");
  if (matched.current_count == 0) return;
  if (options_.wrong_image_type) {
    dds::Publish(dds_->image_writer.handle(), ros2::String{"not an image"});
    return;
  }
  ros2::Image image;
  image.header.stamp = Stamp(stamp_ns);  // stamped at fetch, not at exposure
  image.header.frame_id = "CameraTop_optical_frame";
  image.width = options_.width;
  image.height = options_.height;
  image.encoding = options_.encoding;
  const bool colour = options_.encoding == "rgb8" || options_.encoding == "bgr8";
  image.step = options_.width * (colour ? 3 : 1);
  renderer_(shown, options_.width, options_.height, image.data);
  image.data.resize(std::size_t{image.step} * options_.height);
  dds::Publish(dds_->image_writer.handle(), image);
  ++images_published_;
}

}  // namespace naoxcs::server
