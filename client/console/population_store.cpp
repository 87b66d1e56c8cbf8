#include "client/console/population_store.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "client/console/command_error.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::console {

using nlohmann::json;

std::filesystem::path PopulationStore::PathFor(const std::string& name) const {
  auto allowed = [](char c, bool first) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    return alnum || c == '_' || (!first && (c == '.' || c == '-'));
  };
  bool ok = !name.empty() && name.size() <= 100;
  for (std::size_t i = 0; ok && i < name.size(); ++i) ok = allowed(name[i], i == 0);
  if (!ok) {
    throw CommandError(400,
                       "population name '" + name +
                           "' must be 1-100 letters, digits, '.', '_' or '-', not starting "
                           "with '.' or '-' (a file in the population directory)",
                       "name");
  }
  return directory_ / name;
}

void PopulationStore::Save(const std::filesystem::path& path, bool overwrite,
                           std::string_view content) const {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !overwrite) {
    throw CommandError(409,
                       "population file '" + path.filename().string() +
                           "' exists: replace it with overwrite=true, or choose another name",
                       "name");
  }
  try {
    WriteFileAtomically(path, content);
  } catch (const std::runtime_error& e) {
    throw CommandError(500, std::string("saving the population failed: ") + e.what());
  }
}

void PopulationStore::CheckExists(const std::filesystem::path& path) const {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw CommandError(
        404, "no population file '" + path.filename().string() + "' in " + directory_.string());
  }
}

std::string PopulationStore::Serialize(const Learner& learner) {
  std::ostringstream text;
  try {
    learner.SavePopulation(text);
  } catch (const std::exception& e) {
    throw CommandError(500, std::string("saving the population failed: ") + e.what());
  }
  return text.str();
}

void PopulationStore::LoadInto(Learner& learner, const std::filesystem::path& path) {
  try {
    learner.LoadPopulation(path);
  } catch (const std::exception& e) {
    throw CommandError(422, "population file '" + path.filename().string() +
                                "' was not loaded (the current population is kept): " + e.what());
  }
}

json PopulationStore::Answer(const std::filesystem::path& path, std::size_t classifiers) {
  return {{"ok", true}, {"file", path.string()}, {"classifiers", classifiers}};
}

json PopulationStore::Files() const {
  json files = json::array();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory_, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || name.empty() || name[0] == '.') continue;
    files.push_back({{"name", name}, {"bytes", entry.file_size(ec)}});
  }
  std::sort(files.begin(), files.end(),
            [](const json& a, const json& b) { return a["name"] < b["name"]; });
  return {{"directory", directory_.string()}, {"files", files}};
}

}  // namespace naoxcs::console
