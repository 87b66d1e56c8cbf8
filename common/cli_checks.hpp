#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace naoxcs::cli {

/// Adds the checks every naoxcs flag gets from its type to every option of `app` and of its
/// subcommands (cli::Run calls it, so no program has to remember a flag): a floating-point value
/// must be finite ("nan", "inf", "1e999" are usage errors, not values that slip past a range
/// check), and an unsigned value must not be written with a minus sign (CLI11 would otherwise
/// take "-1" as 2^64 - 1). Call after every option is registered.
void AddTypeChecks(CLI::App& app);

/// A validator for a text flag that must not be empty, such as an output folder: `--out ""`
/// would otherwise mean the current folder.
CLI::Validator NonEmpty();

/// A validator for a file the program reads: it must be a regular file (a FIFO would block the
/// program, a device such as /dev/zero never ends).
CLI::Validator RegularFile();

/// The problem with `text` as the value of a floating-point flag, empty when there is none (or
/// when it is no number at all, which the flag's conversion reports itself).
std::string FiniteNumberProblem(const std::string& text);

/// The problem with `text` as the value of an unsigned flag, empty when there is none.
std::string NotNegativeProblem(const std::string& text);

/// For a command line `args` (without the program name) that `app` refused: a hint naming the
/// subcommand or flag the user probably meant ("unknown command 'consol'; did you mean
/// 'console'? (commands: ...)", "unknown flag '--seeed' for experiment; did you mean '--seed'?"),
/// empty when no word of `args` is unknown. Only names within a small edit distance are offered.
std::string SuggestionFor(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace naoxcs::cli
