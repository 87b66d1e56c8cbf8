#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace naoxcs::dds {

/// A Cyclone DDS call failed; what() names the call and carries dds_strretcode's text.
class DdsError : public std::runtime_error {
 public:
  DdsError(std::string_view what, dds_return_t code);

  /// The DDS_RETCODE_* value the call returned.
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

/// A sample on the wire cannot be represented as a domain message (an enum out of range, an image
/// whose size does not match its header).
class ConversionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws DdsError when `rc` is negative (a DDS error code); returns `rc` otherwise, so handles and
/// counts pass through: `dds_entity_t e = Check(dds_create_topic(...), "create topic camera")`.
dds_return_t Check(dds_return_t rc, std::string_view what);

}  // namespace naoxcs::dds
