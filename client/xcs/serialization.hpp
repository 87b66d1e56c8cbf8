#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

#include "client/xcs/xcs.hpp"

namespace naoxcs::xcs {

/// The current version of the population file format.
inline constexpr int kFormatVersion = 2;

/// Writes `xcs` as text, format version 2:
///
///     # comment lines, only before the format line
///     naoxcs-xcs 2
///     input_length <bits>
///     actions <count>
///     time_step <t>
///     ga_count <n>
///     covering_count <n>
///     random <the std::mt19937_64 state, 313 decimal numbers>
///     parameter <key> <value>          one line per key of ParameterNames(), in that order
///     classifiers <macro count>
///     <condition> <action> <prediction> <error> <fitness> <experience> <time stamp>
///         <action-set size> <numerosity>          one line per classifier, fields separated by one
///         space
///     checksum <16 hex digits>
///
/// Conditions are written with 0, 1 and #, position 0 first. Doubles have 17 significant digits, so
/// reading gives back the same bits. The checksum is the 64-bit FNV-1a hash of every byte before
/// the checksum line; it catches a file changed by hand or damaged on disk.
void WriteXcs(std::ostream& out, const Xcs& xcs);

/// The largest population file ReadXcs() reads: 64 MiB, about 300 000 classifiers of 200 bytes.
inline constexpr std::size_t kMaxPopulationFileBytes = std::size_t{64} << 20;

/// The largest input length and action count a population file may declare. Both size
/// allocations made before any classifier is read, so they are bounded here, far above every
/// problem in the tree (the 135-bit multiplexer, 8 maze actions).
inline constexpr std::size_t kMaxInputLength = 1 << 16;
inline constexpr int kMaxActions = 1 << 16;

/// The largest magnitude a classifier's prediction or error may have in a file. Any finite
/// payoff is possible in principle; a value beyond 1e15 is taken for damage, not learning.
inline constexpr double kMaxStatisticMagnitude = 1e15;

/// Version 1 is version 2 without the parameter lines offspring_fitness, update_order and
/// GA_subsumption_fallback (added in version 2); a version 1 file loads with the behaviour it was
/// learned with: whole, prediction-first, false.
///
/// Reads a population written by WriteXcs() (version 1 or 2). Throws std::runtime_error with
/// `source`, the line number and the reason for an unknown version, a missing, extra or malformed
/// line, a parameter out of range, a classifier that does not fit, or a checksum mismatch. Every
/// number is range-checked: input_length in [1, kMaxInputLength], actions in [1, kMaxActions],
/// counts and the time step >= 0, at most N classifiers; per classifier a finite prediction and
/// error of at most kMaxStatisticMagnitude (error >= 0), fitness in [0, max(numerosity, F_I)] (a
/// macro-classifier's fitness is a sum of micro-classifier fitnesses in [0, 1], or F_I), experience
/// >= 0, time stamp in [0, time_step], action-set size in [0, 2N], numerosity in [1, N]. A file
/// larger than kMaxPopulationFileBytes is refused unread, so memory stays bounded by the file's
/// size. Nothing is returned on error, so nothing is ever half-loaded and the caller's XCS is
/// untouched.
Xcs ReadXcs(std::istream& in, const std::string& source);

/// The checksum line WriteXcs() ends a file with, for `body`, every byte before it:
/// "checksum <16 hex digits>\n".
std::string ChecksumLine(std::string_view body);

}  // namespace naoxcs::xcs
