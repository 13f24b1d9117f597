#pragma once
// The typed error hierarchy of PartScope's core. Core never exits or prints: it throws one of
// these, and the CLI / GUI turn them into messages (CLI exit status 1 for InvalidInput/IoError,
// 2 for anything else).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace partscope {

// Base of every error core throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The caller passed something unusable (options out of range, labels that do not fit a mesh).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

// A file could not be read or written, or its contents are malformed. what() names the file and,
// where known, the line (1-based) or byte offset of the problem.
class IoError : public Error {
 public:
  IoError(std::string file, std::string problem, std::int64_t line = -1, std::int64_t byte = -1);
  const std::string& file() const { return m_file; }
  const std::string& problem() const { return m_problem; }
  std::int64_t line() const { return m_line; }  // 1-based, -1 when not applicable
  std::int64_t byte() const { return m_byte; }  // 0-based offset, -1 when not applicable

 private:
  std::string m_file;
  std::string m_problem;
  std::int64_t m_line;
  std::int64_t m_byte;
};

// A numerical solver failed (no convergence, non-finite costs).
class SolverError : public Error {
 public:
  using Error::Error;
};

// The user cancelled through RunControl. Not an error: callers catch it and discard the result.
class Cancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled"; }
};

}  // namespace partscope
