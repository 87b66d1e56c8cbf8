#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace naoxcs::console {

/// A console command that could not be carried out, with the HTTP status that says why: 400 bad
/// parameters, 404 unknown command or file, 409 not allowed in the current state, 422 refused by
/// the robot or a bad file, 503 the robot did not answer. An error about one argument names it
/// as `field` (the API's name, e.g. "beta_p"), so a page can show it at that argument's control.
class CommandError : public std::runtime_error {
 public:
  CommandError(int status, const std::string& message, std::string field = {})
      : std::runtime_error(message), status_(status), field_(std::move(field)) {}
  int status() const { return status_; }
  /// The argument the error is about; empty when it is about none in particular.
  const std::string& field() const { return field_; }

 private:
  int status_;
  std::string field_;
};

}  // namespace naoxcs::console
