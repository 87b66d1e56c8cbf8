#pragma once

#include <string>
#include <vector>

namespace naoxcs::console {

/// What the terminal can complete beyond the fixed words: the session's scenarios and
/// population files.
struct CompletionWords {
  std::vector<std::string> scenarios;
  std::vector<std::string> files;
};

/// What pressing TAB does to a line: `insert` goes in at the cursor; `choices`, when the word
/// is ambiguous and nothing more can be inserted, are the words it could become.
struct Completion {
  std::string insert;
  std::vector<std::string> choices;
};

/// The words the last (partial) word of `before` (the line up to the cursor) may become: command
/// and query names for the first word; for later words the command's argument keys (`key=`),
/// its values by position (modes, strategies, directions, change kinds, scenarios, files), the
/// queries' flags (--all, --json) and, after `key=`, that key's values. Sorted, no repeats.
std::vector<std::string> CompletionCandidates(const std::string& before,
                                              const CompletionWords& words = {});

/// Completes the last word of `before`: a single candidate is inserted whole (followed by a
/// space unless it ends in '='), several by their common prefix.
Completion Complete(const std::string& before, const CompletionWords& words = {});

/// The terminal's own queries, beside the command table: state, trials, population, files,
/// commands, status, help, quit.
const std::vector<std::string>& TerminalQueries();

}  // namespace naoxcs::console
