#include "common/cli.hpp"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "common/cli_checks.hpp"
#include "common/dds/security_config.hpp"
#include "common/log.hpp"

namespace naoxcs::cli {

std::string Version() {
  return NAOXCS_VERSION;
}

void AddCommonOptions(CLI::App& app, CommonOptions& options) {
  if (const char* env = std::getenv("NAOXCS_DOMAIN"); env != nullptr && *env != '\0') {
    options.domain = std::atoi(env);
  }
  app.set_version_flag("--version", app.get_name() + " " + Version());
  app.add_option("--domain", options.domain, "DDS domain id (default: $NAOXCS_DOMAIN or 0)")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "warning", "error", "off"}))
      ->capture_default_str();
  app.add_flag("--json", options.json, "print the figures as one JSON object on stdout");
  app.add_option("--dds-config", options.dds_config,
                 "Cyclone DDS configuration file (sets CYCLONEDDS_URI; e.g. "
                 "config/cyclonedds-network.xml for a real robot)")
      ->check(RegularFile());
}

void AddSecurityOptions(CLI::App& app, const std::string& default_identity) {
  // Owned by the callback, which lives as long as `app`.
  struct Values {
    std::string keystore;
    std::string identity;
  };
  auto values = std::make_shared<Values>(Values{"", default_identity});
  auto* keystore = app.add_option("--security", values->keystore,
                                  "secure DDS with this keystore (scripts/make-keystore.sh)");
  app.add_option("--identity", values->identity, "identity of the keystore to present")
      ->needs(keystore)
      ->capture_default_str();
  app.parse_complete_callback([values, keystore] {
    if (keystore->count() == 0) return;
    try {
      dds::SetDefaultSecurity(dds::SecurityConfig{values->keystore, values->identity});
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--security", e.what());
    }
  });
}

int Run(CLI::App& app, int argc, char** argv, const CommonOptions& options,
        const std::function<int()>& body) {
  SetLogProgramName(app.get_name());
  AddTypeChecks(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // An unknown word: name what was probably meant instead of CLI11's "not expected".
    std::string hint;
    if (dynamic_cast<const CLI::ExtrasError*>(&e) || dynamic_cast<const CLI::RequiredError*>(&e)) {
      hint = SuggestionFor(app, std::vector<std::string>(argv + 1, argv + argc));
    }
    std::cerr << app.get_name() << ": " << (hint.empty() ? std::string(e.what()) : hint) << "\n"
              << "Run with --help for more information.\n";
    return 2;
  }
  try {
    SetLogLevel(ParseLogLevel(options.log_level));
    if (!options.dds_config.empty()) {
      const std::string uri =
          "file://" + std::filesystem::absolute(options.dds_config).lexically_normal().string();
      if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0) {
        throw std::runtime_error("cannot set CYCLONEDDS_URI");
      }
    }
    return body();
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return 1;
  }
}

void PrintJson(const nlohmann::json& figures) {
  std::cout << figures.dump() << std::endl;
}

}  // namespace naoxcs::cli
