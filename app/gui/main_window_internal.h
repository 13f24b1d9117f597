#pragma once
// Helpers shared by the translation units of MainWindow (main_window.cpp, main_window_pipelines.cpp,
// main_window_inspect.cpp). Not part of any other interface.
#include <QObject>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <any>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "util/errors.h"

namespace partscope::app::detail {

// The user's cache folder for one kind of cached result ("descriptors", "coseg").
inline std::filesystem::path userCacheFolder(const char* kind) {
  return std::filesystem::path(
      (QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/" + kind).toStdU16String());
}

// A job whose errors are part of its result: {report, error} instead of a failed job (the runner's
// failure signal opens a modal message box; the folder commands report in the status line).
template <typename Report>
struct Reported {
  Report report;
  QString error;  // empty = the work succeeded
};
template <typename Report>
std::any reportedWork(const std::function<Report()>& work) {
  auto r = std::make_shared<Reported<Report>>();
  try {
    r->report = work();
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    r->error = QString::fromUtf8(e.what());
  }
  return std::any(std::shared_ptr<const Reported<Report>>(std::move(r)));
}
template <typename Report>
std::shared_ptr<const Reported<Report>> reportedResult(std::any result) {
  return std::any_cast<std::shared_ptr<const Reported<Report>>>(std::move(result));
}
// ". Skipped: a: why; b: why", or empty.
inline QString skippedText(const std::vector<std::pair<std::string, std::string>>& skipped) {
  QStringList parts;
  for (const auto& [name, why] : skipped) parts << QString::fromStdString(name + ": " + why);
  return parts.isEmpty() ? QString() : QObject::tr(". Skipped: ") + parts.join(QStringLiteral("; "));
}

}  // namespace partscope::app::detail
