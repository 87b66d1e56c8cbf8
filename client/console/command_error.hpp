#pragma once

#include <stdexcept>
#include <string>

namespace naoxcs::console {

/// A console command that could not be carried out, with the HTTP status that says why: 400 bad
/// parameters, 404 unknown command or file, 409 not allowed in the current state, 422 refused by
/// the robot or a bad file, 503 the robot did not answer.
class CommandError : public std::runtime_error {
 public:
  CommandError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

}  // namespace naoxcs::console
