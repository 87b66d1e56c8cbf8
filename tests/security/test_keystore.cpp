#include "tests/security/test_keystore.hpp"

#include <stdlib.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace naoxcs::testing {
namespace {

std::string Quoted(const std::filesystem::path& path) {
  std::string quoted = "'";
  for (const char c : path.string()) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

}  // namespace

TestKeystore::TestKeystore() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "naoxcs-keystore-XXXXXX").string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern + " failed");
  root_ = buffer.data();
  dir_ = root_ / "keystore";
  const auto log = root_ / "make-keystore.log";
  const std::string command =
      Quoted(std::filesystem::path(NAOXCS_SOURCE_DIR) / "scripts/make-keystore.sh") + " " +
      Quoted(dir_) + " >" + Quoted(log) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    std::filesystem::remove_all(root_);
    throw std::runtime_error("scripts/make-keystore.sh failed:\n" + text.str());
  }
}

TestKeystore::~TestKeystore() {
  std::error_code ignored;
  std::filesystem::remove_all(root_, ignored);
}

std::filesystem::path TestKeystore::Copy(const std::string& name) const {
  const auto copy = root_ / name;
  std::filesystem::copy(dir_, copy, std::filesystem::copy_options::recursive);
  return copy;
}

}  // namespace naoxcs::testing
