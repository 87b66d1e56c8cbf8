#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/child_process.hpp"

namespace naoxcs::testing {

/// naoxcs::ChildProcess the way tests start one: stdout and stderr to `<output_prefix>.out` and
/// `.err`, killed (SIGKILL) and reaped by the destructor if still running.
class ChildProcess : public naoxcs::ChildProcess {
 public:
  ChildProcess(std::vector<std::string> argv, const std::string& output_prefix)
      : naoxcs::ChildProcess(std::move(argv), {.stdout_path = output_prefix + ".out",
                                               .stderr_path = output_prefix + ".err"}) {}
};

}  // namespace naoxcs::testing
