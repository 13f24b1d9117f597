#pragma once
// Checked reads of JSON integers from files a user gives us. nlohmann's get<int>() casts whatever
// number it finds: a double out of int's range is undefined behaviour (a label file with
// "version": 6.7e35 crashed the sanitizer build), an integer out of range wraps (4294967297 read as
// 1) and 1.5 reads as 1. These accept a JSON integer, or a number with no fraction (1.0, as some
// writers emit), when it fits the target type, and nothing else.
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "util/errors.h"

namespace partscope {

// v as an int, or false when it is not a whole number in int's range.
inline bool jsonToInt(const nlohmann::json& v, int& out) {
  constexpr auto lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) return false;
    out = static_cast<int>(u);
    return true;
  }
  if (v.is_number_integer()) {
    const std::int64_t s = v.get<std::int64_t>();
    if (s < lo || s > hi) return false;
    out = static_cast<int>(s);
    return true;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d) || d != std::floor(d) || d < lo || d > hi) return false;
    out = static_cast<int>(d);
    return true;
  }
  return false;
}

// The value as the error messages below show it: at most 40 characters.
inline std::string jsonShown(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// v as an int. Throws InvalidInput("<what> must be a whole number between ...") otherwise.
inline int jsonInt(const nlohmann::json& v, const char* what) {
  int out = 0;
  if (!jsonToInt(v, out))
    throw InvalidInput(std::string(what) + " must be a whole number between " +
                       std::to_string(std::numeric_limits<int>::min()) + " and " +
                       std::to_string(std::numeric_limits<int>::max()) + " (found " + jsonShown(v) + ")");
  return out;
}

// v as an unsigned 64-bit integer (a JSON integer >= 0). Throws InvalidInput otherwise.
inline std::uint64_t jsonUint64(const nlohmann::json& v, const char* what) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer() && v.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(v.get<std::int64_t>());
  throw InvalidInput(std::string(what) + " must be a whole number >= 0 (found " + jsonShown(v) + ")");
}

}  // namespace partscope
