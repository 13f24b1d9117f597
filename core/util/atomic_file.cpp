#include "util/atomic_file.h"

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <system_error>

#include "util/errors.h"

namespace partscope {
namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

void createOutputFolder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec))
    throw IoError(folder.string(), "cannot create output folder" + (ec ? ": " + ec.message() : std::string()));
}

namespace {
fs::path temporaryPathFor(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(stamp % 1000000007) + "-" + std::to_string(counter++);
  return tmp;
}
}  // namespace

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const fs::path tmp = temporaryPathFor(path);
  try {
    {
      std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
      if (!out) throw IoError(path.string(), "cannot open for writing (folder missing or read-only?)");
      write(out);
      out.flush();
      if (!out) throw IoError(path.string(), "write failed (disk full?)");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw IoError(path.string(), "cannot replace file: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeTextFileAtomically(const fs::path& path, const std::string& text) {
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); }, true);
}

std::optional<std::string> readFileIfPresent(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    return readFileToString(path);
  } catch (const IoError&) {
    return std::nullopt;
  }
}

std::string readFileToString(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path.string(), "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), "cannot open for reading (missing or unreadable)");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw IoError(path.string(), "cannot determine file size");
  std::string data(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  in.read(data.data(), size);
  if (!in) throw IoError(path.string(), "read failed");
  return data;
}

}  // namespace partscope
