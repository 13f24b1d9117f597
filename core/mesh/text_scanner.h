#pragma once
// TextScanner: a fast, line-aware tokenizer over an in-memory file, shared by the text parsers
// (OFF, OBJ, PLY headers/ASCII bodies, STL ASCII, label files). Errors name the file and line.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "util/errors.h"

namespace partscope {

class TextScanner {
 public:
  TextScanner(std::string_view data, std::string fileName, char comment = '#')
      : m_data(data), m_file(std::move(fileName)), m_comment(comment) {}

  // Skips whitespace (including newlines) and comments; false at end of data.
  bool skipSpace() {
    while (m_pos < m_data.size()) {
      const char c = m_data[m_pos];
      if (c == '\n') {
        ++m_line;
        ++m_pos;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++m_pos;
      } else if (m_comment && c == m_comment) {
        while (m_pos < m_data.size() && m_data[m_pos] != '\n') ++m_pos;
      } else {
        return true;
      }
    }
    return false;
  }
  // Skips spaces but not newlines or comments; true when a token follows on this line.
  bool moreOnLine() {
    while (m_pos < m_data.size() && (m_data[m_pos] == ' ' || m_data[m_pos] == '\t' || m_data[m_pos] == '\r')) ++m_pos;
    if (m_pos >= m_data.size()) return false;
    const char c = m_data[m_pos];
    return c != '\n' && !(m_comment && c == m_comment);
  }
  // Moves past the end of the current line.
  void skipLine() {
    while (m_pos < m_data.size() && m_data[m_pos] != '\n') ++m_pos;
    if (m_pos < m_data.size()) {
      ++m_pos;
      ++m_line;
    }
  }
  // Next whitespace-delimited token (after skipSpace); empty at end.
  std::string_view token() {
    if (!skipSpace()) return {};
    return rawToken();
  }
  // Token starting exactly here (no skipping).
  std::string_view rawToken() {
    const std::size_t start = m_pos;
    while (m_pos < m_data.size()) {
      const char c = m_data[m_pos];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
      ++m_pos;
    }
    return m_data.substr(start, m_pos - start);
  }
  std::string_view restOfLine() {
    const std::size_t start = m_pos;
    while (m_pos < m_data.size() && m_data[m_pos] != '\n') ++m_pos;
    std::string_view s = m_data.substr(start, m_pos - start);
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  }

  double readDouble(std::string_view what) {
    const std::string_view t = token();
    if (t.empty()) fail("unexpected end of file while reading " + std::string(what));
    return parseDouble(t, what);
  }
  std::int64_t readInt(std::string_view what) {
    const std::string_view t = token();
    if (t.empty()) fail("unexpected end of file while reading " + std::string(what));
    return parseInt(t, what);
  }
  double parseDouble(std::string_view t, std::string_view what) const {
    double v = 0.0;
    const char* b = t.data();
    if (!t.empty() && *b == '+') ++b;
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      // from_chars rejects "nan"/"inf" spellings with a sign only in some forms; report uniformly.
      fail("expected a number for " + std::string(what) + ", found '" + std::string(t.substr(0, 40)) + "'");
    }
    if (!std::isfinite(v)) fail(std::string(what) + " is not finite ('" + std::string(t.substr(0, 40)) + "')");
    return v;
  }
  std::int64_t parseInt(std::string_view t, std::string_view what) const {
    std::int64_t v = 0;
    const char* b = t.data();
    if (!t.empty() && *b == '+') ++b;
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      fail("expected an integer for " + std::string(what) + ", found '" + std::string(t.substr(0, 40)) + "'");
    return v;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw IoError(m_file, problem, static_cast<std::int64_t>(m_line));
  }
  bool atEnd() const { return m_pos >= m_data.size(); }
  std::size_t position() const { return m_pos; }
  void setPosition(std::size_t p) { m_pos = p; }
  std::size_t line() const { return m_line; }
  const std::string& file() const { return m_file; }
  std::string_view data() const { return m_data; }

 private:
  std::string_view m_data;
  std::string m_file;
  char m_comment;
  std::size_t m_pos = 0;
  std::size_t m_line = 1;
};

}  // namespace partscope
