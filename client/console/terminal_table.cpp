#include "client/console/terminal_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace naoxcs::console {

using nlohmann::json;

namespace {

// A value that may be missing or null, as text.
std::string Text(const json& object, const char* key) {
  return object.is_object() && object.contains(key) ? ScalarText(object[key]) : "-";
}

double Number(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return 0.0;
  return object[key].get<double>();
}

void Flatten(const std::string& prefix, const json& value, std::vector<std::string>& out) {
  if (value.is_object()) {
    for (const auto& [key, inner] : value.items()) {
      Flatten(prefix.empty() ? key : prefix + "." + key, inner, out);
    }
    return;
  }
  if (value.is_array()) {
    std::string joined;
    for (const json& item : value) {
      if (!joined.empty()) joined += ",";
      joined += item.is_structured() ? item.dump() : ScalarText(item);
    }
    out.push_back(prefix + "=" + (joined.empty() ? "[]" : joined));
    return;
  }
  out.push_back(prefix + "=" + ScalarText(value));
}

}  // namespace

void TextTable::AddRow(std::vector<std::string> cells) {
  cells.resize(std::max(cells.size(), columns_.size()));
  rows_.push_back(std::move(cells));
}

std::string TextTable::Render() const {
  std::vector<std::size_t> widths(columns_.size(), 0);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    widths[c] = columns_[c].header.size();
    for (const auto& row : rows_) widths[c] = std::max(widths[c], row[c].size());
  }
  std::ostringstream out;
  const auto line = [&](const auto& cell_of) {
    std::string text;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const std::string cell = cell_of(c);
      const std::string pad(widths[c] - cell.size(), ' ');
      if (c > 0) text += "  ";
      text += columns_[c].right ? pad + cell : cell + pad;
    }
    text.erase(text.find_last_not_of(' ') + 1);
    out << text << "\n";
  };
  line([&](std::size_t c) { return columns_[c].header; });
  line([&](std::size_t c) { return std::string(widths[c], '-'); });
  for (const auto& row : rows_) line([&](std::size_t c) { return row[c]; });
  return out.str();
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  // -0.00 and the like: a rounded-away sign says nothing.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string ScalarText(const json& value) {
  if (value.is_null()) return "-";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return value.dump();
  if (value.is_number_float()) {
    std::string text = Fixed(value.get<double>(), 3);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text;
  }
  return value.dump();
}

std::string AgeText(const json& age_ms) {
  if (!age_ms.is_number()) return "none";
  const double ms = age_ms.get<double>();
  if (ms < 1000.0) return std::to_string(static_cast<long>(std::lround(ms))) + " ms";
  return Fixed(ms / 1000.0, 1) + " s";
}

std::string FormatState(const json& s) {
  std::vector<std::pair<std::string, std::string>> rows;
  const json& trial = s.value("trial", json::object());
  std::string trial_text = Text(trial, "number");
  if (trial.value("number", 0) > 0) {
    trial_text += trial.value("exploit", false) ? ", exploit" : ", explore";
    trial_text += trial.value("open", false) ? ", open" : ", ended";
    trial_text += ", " + Text(trial, "steps") + " steps";
  }
  rows.emplace_back("run", Text(s, "run_state"));
  rows.emplace_back("trial", trial_text);
  rows.emplace_back("steps", Text(s, "steps_total") + " in all, " + Text(s, "trials_finished") +
                                 " trials finished");
  rows.emplace_back("mode", Text(s, "mode") + ", strategy " + Text(s, "strategy"));
  const json& rates = s.value("rates", json::object());
  rows.emplace_back("rates", "beta_p " + Fixed(Number(rates, "beta_p"), 3) + "  beta_eps " +
                                 Fixed(Number(rates, "beta_eps"), 3) + "  beta_f " +
                                 Fixed(Number(rates, "beta_f"), 3));
  const json& framework = s.value("framework", json::object());
  rows.emplace_back("framework", Text(framework, "state"));
  const json& memory = framework.value("goal_memory", json());
  rows.emplace_back("goal memory", memory.is_object() ? Text(memory, "goal_bits") + " in " +
                                                            Text(memory, "steps") + " steps"
                                                      : "empty");
  const json& request = framework.value("change_request", json());
  if (request.is_string()) rows.emplace_back("change asked", request.get<std::string>());
  const json& step = s.value("last_step", json());
  if (step.is_object()) {
    rows.emplace_back("last step", Text(step, "bits") + " -> " + Text(step, "next_bits") + ", " +
                                       Text(step, "action") + ", reward " +
                                       Fixed(Number(step, "reward"), 1) +
                                       (step.value("trial_ended", false) ? ", trial ended" : ""));
  } else {
    rows.emplace_back("last step", "none");
  }
  const json& head = s.value("head", json());
  if (head.is_object()) {
    const json& pose = head.value("pose", json::object());
    std::string text = "yaw " + Fixed(Number(pose, "yaw_rad"), 3) + "  pitch " +
                       Fixed(Number(pose, "pitch_rad"), 3) + " rad, " + Text(head, "status");
    if (head.value("moving", false)) text += ", moving";
    if (!head.value("reason", std::string()).empty()) text += " (" + Text(head, "reason") + ")";
    rows.emplace_back("head", text);
  } else {
    rows.emplace_back("head", "unknown");
  }
  const json& c = s.value("connection", json::object());
  rows.emplace_back("frame", "seq " + Text(c, "frame_seq") + ", age " +
                                 AgeText(c.value("frame_age_ms", json())) + ", " +
                                 Fixed(Number(c, "fps"), 1) + " fps");
  const json& population = s.value("population", json::object());
  std::string population_text =
      Text(population, "macro") + " classifiers, numerosity " + Text(population, "micro");
  if (!population.value("last_saved", std::string()).empty())
    population_text += ", saved as " + Text(population, "last_saved");
  if (!population.value("last_loaded", std::string()).empty())
    population_text += ", loaded from " + Text(population, "last_loaded");
  rows.emplace_back("population", population_text);
  const json& world = s.value("world", json::object());
  std::string world_text = Text(world, "label");
  if (world.value("optimal_steps", json()).is_number())
    world_text += ", optimum " + Text(world, "optimal_steps") + " steps";
  rows.emplace_back("world", world_text);
  rows.emplace_back("server", Text(c, "server") + ", backend " + Text(c, "backend") + ", latency " +
                                  Fixed(Number(c, "latency_ms"), 1) + " ms");
  const json& environment = s.value("environment", json::object());
  if (environment.value("requests", 0) > 0) {
    rows.emplace_back(
        "environment",
        Text(environment, "last_request") + ": " + Text(environment, "outcome") +
            (environment.value("awaiting_confirmation", false) ? " (awaiting confirm-change)"
                                                               : ""));
  }
  for (const json& warning : c.value("warnings", json::array())) {
    rows.emplace_back("warning", ScalarText(warning));
  }
  if (!s.value("last_error", std::string()).empty())
    rows.emplace_back("error", Text(s, "last_error"));

  // As wide as the longest key that may come ("change asked", "environment"), so the values
  // start in the same column whichever rows there are.
  std::size_t width = 12;
  for (const auto& [key, value] : rows) width = std::max(width, key.size());
  std::ostringstream out;
  for (const auto& [key, value] : rows) {
    out << key << std::string(width - key.size() + 2, ' ') << value << "\n";
  }
  return out.str();
}

std::string FormatTrials(const json& trials, std::size_t hidden) {
  if (trials.empty()) return "no trials finished yet\n";
  TextTable table({{"trial", true},
                   {"kind", false},
                   {"goal", false},
                   {"steps", true},
                   {"payoff", true},
                   {"macro", true},
                   {"micro", true},
                   {"robot s", true},
                   {"framework", false}});
  for (const json& t : trials) {
    table.AddRow({Text(t, "trial"), t.value("exploit", false) ? "exploit" : "explore",
                  t.value("reached_goal", false) ? "yes" : "no", Text(t, "steps"),
                  Fixed(Number(t, "payoff"), 1), Text(t, "macro_population"),
                  Text(t, "micro_population"), Fixed(Number(t, "robot_seconds"), 1),
                  Text(t, "framework_state")});
  }
  std::string text = table.Render();
  if (hidden > 0) {
    text += std::to_string(table.rows()) + " shown, " + std::to_string(hidden) +
            " older not shown (trials N, trials --all)\n";
  }
  return text;
}

std::string FormatPopulation(const json& p) {
  const json& classifiers = p.value("classifiers", json::array());
  TextTable table({{"id", true},
                   {"condition", false},
                   {"action", false},
                   {"prediction", true},
                   {"error", true},
                   {"fitness", true},
                   {"exp", true},
                   {"num", true},
                   {"set", false}});
  for (const json& r : classifiers) {
    std::string set =
        r.value("in_action_set", false) ? "A" : (r.value("in_match_set", false) ? "M" : "");
    table.AddRow({Text(r, "id"), Text(r, "condition"), Text(r, "action"),
                  Fixed(Number(r, "prediction"), 1), Fixed(Number(r, "error"), 2),
                  Fixed(Number(r, "fitness"), 3), Text(r, "experience"), Text(r, "numerosity"),
                  set});
  }
  std::string text = classifiers.empty() ? std::string() : table.Render();
  text += std::to_string(classifiers.size()) + " shown of " + Text(p, "matched") + " matching (" +
          Text(p, "total") + " in all), sorted by " + Text(p, "sort") + " " + Text(p, "order") +
          "\n";
  return text;
}

std::string FormatFiles(const json& files) {
  const json& list = files.value("files", json::array());
  std::string text = "in " + Text(files, "directory") + ":\n";
  if (list.empty()) return text + "no population files\n";
  TextTable table({{"name", false}, {"bytes", true}});
  for (const json& f : list) table.AddRow({Text(f, "name"), Text(f, "bytes")});
  return text + table.Render();
}

std::string FormatResult(const json& result) {
  std::vector<std::string> pairs;
  if (result.is_object()) {
    for (const auto& [key, value] : result.items()) {
      if (key == "ok") continue;
      Flatten(key, value, pairs);
    }
  } else {
    Flatten("result", result, pairs);
  }
  std::string text = "ok";
  for (const std::string& pair : pairs) text += " " + pair;
  return text;
}

std::string FormatStatus(const json& s) {
  const json& trial = s.value("trial", json::object());
  const json& c = s.value("connection", json::object());
  std::string text = "[" + Text(s, "run_state") + "]";
  if (trial.value("number", 0) > 0) {
    text += " trial " + Text(trial, "number") +
            (trial.value("exploit", false) ? " exploit" : " explore") + ", step " +
            Text(trial, "steps");
  } else {
    text += " no trial yet";
  }
  text += " | " + Text(s, "steps_total") + " steps | mode " + Text(s, "mode") + " | " +
          Text(s.value("framework", json::object()), "state") + " | frame " +
          AgeText(c.value("frame_age_ms", json()));
  if (c.value("server", std::string()) != "connected") text += " | server " + Text(c, "server");
  return text;
}

}  // namespace naoxcs::console
