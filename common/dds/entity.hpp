#pragma once

#include <dds/dds.h>

#include <utility>

namespace naoxcs::dds {

/// Owns one DDS entity handle and deletes it on destruction. Move-only.
///
/// Deleting an entity deletes its children too, so an Entity whose parent went first finds its
/// handle already gone; that is harmless and ignored.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { Reset(); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  /// Deletes the entity now (and its children).
  void Reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace naoxcs::dds
