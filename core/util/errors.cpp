#include "util/errors.h"

namespace partscope {
namespace {
std::string formatIoError(const std::string& file, const std::string& problem, std::int64_t line, std::int64_t byte) {
  std::string s = file.empty() ? std::string("<stream>") : file;
  if (line >= 0) s.append(":").append(std::to_string(line));
  if (byte >= 0) s.append(" (byte ").append(std::to_string(byte)).append(")");
  s.append(": ").append(problem);
  return s;
}
}  // namespace

IoError::IoError(std::string file, std::string problem, std::int64_t line, std::int64_t byte)
    : Error(formatIoError(file, problem, line, byte)),
      m_file(std::move(file)),
      m_problem(std::move(problem)),
      m_line(line),
      m_byte(byte) {}

}  // namespace partscope
