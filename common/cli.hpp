#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace naoxcs::cli {

/// Options every naoxcs executable takes.
struct CommonOptions {
  int domain = 0;                  ///< DDS domain id (--domain, or NAOXCS_DOMAIN)
  std::string log_level = "info";  ///< --log-level
  bool json = false;               ///< --json: print figures as one JSON object on stdout
  std::string dds_config;          ///< --dds-config: Cyclone DDS configuration file
};

/// Adds --version, --domain, --log-level, --json and --dds-config to `app`, with `options` holding
/// the defaults. The domain default is taken from the NAOXCS_DOMAIN environment variable when it is
/// set.
void AddCommonOptions(CLI::App& app, CommonOptions& options);

/// Adds --security DIR and --identity NAME (default `default_identity`): when --security is given,
/// every DDS participant the program creates presents that identity of the keystore DIR (made by
/// scripts/make-keystore.sh; see docs/security.md). A missing keystore or identity is a usage
/// error (exit 2). Call once, next to AddCommonOptions.
void AddSecurityOptions(CLI::App& app, const std::string& default_identity);

/// Parses the command line (with cli::AddTypeChecks() on every option) and runs `body`, enforcing
/// the conventions: --help and --version exit 0; a bad flag prints a clear message and the usage
/// hint to stderr and exits 2; an exception escaping `body` is printed as "error: ..." and exits 1.
/// Applies --log-level before `body` runs, and --dds-config (as CYCLONEDDS_URI, so child processes
/// inherit it too).
int Run(CLI::App& app, int argc, char** argv, const CommonOptions& options,
        const std::function<int()>& body);

/// Prints `figures` as one line of JSON on stdout (for --json).
void PrintJson(const nlohmann::json& figures);

/// The naoxcs version string, e.g. "0.1.0".
std::string Version();

}  // namespace naoxcs::cli
