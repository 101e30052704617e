#pragma once
// printf-style text appended to a string, for the matchers' MatchResult::details.
#include <cstdio>
#include <string>

namespace regolith::slam {

/// Appends `format` with `values` to `text`; a piece longer than 159 characters is truncated.
template <typename... Values>
void AppendFormat(std::string* text, const char* format, Values... values) {
  char piece[160];
  std::snprintf(piece, sizeof piece, format, values...);  // truncates, never overflows
  *text += piece;
}

}  // namespace regolith::slam
