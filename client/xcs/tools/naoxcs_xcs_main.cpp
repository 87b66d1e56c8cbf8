#include "client/xcs/tools/xcs_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"naoxcs-xcs: run the XCS library on the multiplexer and maze benchmarks"};
  naoxcs::xcs::CommandOptions options;
  naoxcs::cli::AddCommonOptions(app, options.common);
  naoxcs::xcs::AddCommandOptions(app, options);
  return naoxcs::cli::Run(app, argc, argv, options.common,
                          [&] { return naoxcs::xcs::RunCommand(options); });
}
