#pragma once
// Time stamps in text files (TUM, KITTI times.txt): seconds with nine decimals written from the
// integer nanoseconds and parsed back into them exactly, never through a double (DESIGN.md §4
// tools/ "Time"), so that epoch-scale stamps (~1.7e18 ns) survive a round trip.
#include <cstdint>
#include <string>
#include <string_view>

namespace regolith::slam::io {

/// "S.NNNNNNNNN" with a leading '-' for negative stamps: -5 -> "-0.000000005".
std::string SecondsText(int64_t t_ns);

/// Parses "[-]S[.F]" (at most 9 fraction digits, no exponent) into nanoseconds; throws
/// std::runtime_error "where: time stamp 'text' ..." on anything else or on overflow.
int64_t ParseSecondsText(std::string_view text, const std::string& where);

/// A stamp as other tools write it: seconds as ParseSecondsText reads them, or integer
/// nanoseconds (16 digits or more, no decimal point: TUM files with EuRoC stamps).
int64_t ParseStampText(std::string_view text, const std::string& where);

}  // namespace regolith::slam::io
