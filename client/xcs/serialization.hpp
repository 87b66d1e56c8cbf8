#pragma once

#include <iosfwd>
#include <string>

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

/// Version 1 is version 2 without the parameter lines offspring_fitness, update_order and
/// GA_subsumption_fallback (added in version 2); a version 1 file loads with the behaviour it was
/// learned with: whole, prediction-first, false.
///
/// Reads a population written by WriteXcs() (version 1 or 2). Throws std::runtime_error with
/// `source`, the line number and the reason for an unknown version, a missing, extra or malformed
/// line, a parameter out of range, a classifier that does not fit, or a checksum mismatch. Nothing
/// is returned on error, so nothing is ever half-loaded.
Xcs ReadXcs(std::istream& in, const std::string& source);

}  // namespace naoxcs::xcs
