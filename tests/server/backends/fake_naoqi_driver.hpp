#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/dds_error.hpp"
#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "server/backends/naoqi_backend.hpp"

namespace naoxcs::testing {

/// The wall clock the stand-in stamps its samples with, as the real driver does.
inline std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// Stands in for naoqi_driver on the robot: streams images and joint states, moves its two head
/// joints towards the last joint_angles command at the commanded fraction of NAO's maximum speed,
/// and records what it was told to say. Its participant joins the domain of the process's DDS
/// isolation, so IsolateDds() must have run before one is made.
class FakeNaoqiDriver {
 public:
  static constexpr std::uint32_t kWidth = 32;
  static constexpr std::uint32_t kHeight = 24;

  FakeNaoqiDriver()
      : participant_(0),
        image_topic_(participant_),
        joint_state_topic_(participant_),
        joint_angles_topic_(participant_),
        speech_topic_(participant_),
        images_(dds::Check(dds_create_writer(participant_.handle(), image_topic_.handle(),
                                             dds::qos::RosCommand().get(), nullptr),
                           "create image writer")),
        joint_states_(
            dds::Check(dds_create_writer(participant_.handle(), joint_state_topic_.handle(),
                                         dds::qos::RosCommand().get(), nullptr),
                       "create joint state writer")),
        joint_angles_(participant_, joint_angles_topic_),
        speech_(participant_, speech_topic_),
        thread_([this] { Loop(); }) {}

  ~FakeNaoqiDriver() {
    stop_ = true;
    thread_.join();
  }

  std::atomic<bool> publish_joint_states{true};
  std::atomic<bool> publish_mono{false};

  ros2::JointAnglesWithSpeed last_command() {
    std::lock_guard lock(mutex_);
    return last_command_;
  }
  std::size_t commands() {
    std::lock_guard lock(mutex_);
    return commands_;
  }
  std::vector<std::string> spoken() {
    std::lock_guard lock(mutex_);
    return spoken_;
  }

 private:
  void Loop() {
    auto last = std::chrono::steady_clock::now();
    int tick = 0;
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      {
        std::lock_guard lock(mutex_);
        for (auto& command : joint_angles_.Take().samples) {
          last_command_ = command;
          ++commands_;
          for (std::size_t i = 0; i < command.joint_names.size(); ++i) {
            if (command.joint_names[i] == "HeadYaw") target_[0] = command.joint_angles[i];
            if (command.joint_names[i] == "HeadPitch") target_[1] = command.joint_angles[i];
          }
          speed_ = command.speed * server::NaoqiBackend::kMaxJointSpeedRadPerS;
        }
        for (auto& text : speech_.Take().samples) spoken_.push_back(text.data);
        for (int j = 0; j < 2; ++j) {
          const double step = speed_ * dt;
          const double gap = target_[j] - joints_[j];
          joints_[j] = std::abs(gap) <= step ? target_[j] : joints_[j] + std::copysign(step, gap);
        }
      }
      const std::int64_t stamp = WallNowNs();
      if (publish_joint_states) {
        ros2::JointState state;
        state.header.stamp = {static_cast<std::int32_t>(stamp / 1'000'000'000),
                              static_cast<std::uint32_t>(stamp % 1'000'000'000)};
        state.name = {"HeadYaw", "HeadPitch", "LShoulderPitch"};
        state.position = {joints_[0], joints_[1], 1.5};
        dds::Publish(joint_states_.handle(), state);
      }
      if (++tick % 4 == 0) {  // 50 frames per second
        ros2::Image image;
        image.header.stamp = {static_cast<std::int32_t>(stamp / 1'000'000'000),
                              static_cast<std::uint32_t>(stamp % 1'000'000'000)};
        image.width = kWidth;
        image.height = kHeight;
        const bool mono = publish_mono;
        image.encoding = mono ? "mono8" : "rgb8";
        image.step = mono ? kWidth : kWidth * 3;
        image.data.assign(static_cast<std::size_t>(image.step) * kHeight, 0);
        if (!mono) {
          for (std::size_t p = 0; p < image.data.size(); p += 3) image.data[p] = 200;  // red
        }
        dds::Publish(images_.handle(), image);
      }
    }
  }

  dds::Participant participant_;
  dds::Topic<ros2::Image> image_topic_;
  dds::Topic<ros2::JointState> joint_state_topic_;
  dds::Topic<ros2::JointAnglesWithSpeed> joint_angles_topic_;
  dds::Topic<ros2::String> speech_topic_;
  dds::Entity images_;
  dds::Entity joint_states_;
  dds::Reader<ros2::JointAnglesWithSpeed> joint_angles_;
  dds::Reader<ros2::String> speech_;
  std::mutex mutex_;
  double joints_[2] = {0.0, 0.0};
  double target_[2] = {0.0, 0.0};
  double speed_ = 0.0;
  ros2::JointAnglesWithSpeed last_command_;
  std::size_t commands_ = 0;
  std::vector<std::string> spoken_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace naoxcs::testing
