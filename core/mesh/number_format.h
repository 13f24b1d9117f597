#pragma once
// Fast number formatting for the text writers (OBJ, PLY ASCII, STL ASCII): std::to_chars, no
// locale, no stream state.
#include <algorithm>
#include <charconv>
#include <string>

namespace partscope::detail {

// precision >= 17: the shortest representation that reads back to the same double (exact round
// trip); otherwise that many significant digits.
inline void appendNumber(std::string& out, double v, int precision) {
  char buf[64];
  const auto r = precision >= 17
                     ? std::to_chars(buf, buf + sizeof buf, v)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, std::max(precision, 1));
  out.append(buf, r.ptr);
}

inline void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace partscope::detail
