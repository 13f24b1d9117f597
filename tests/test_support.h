#pragma once
// Helpers shared by the test executables: data locations and skip messages.
#include <QtTest>
#include <filesystem>
#include <string>

namespace partscope::test {

inline std::filesystem::path sharedData() { return std::filesystem::path(PARTSCOPE_SHARED_DATA); }
inline std::filesystem::path testData() { return std::filesystem::path(PARTSCOPE_TEST_DATA); }
inline std::filesystem::path examples() { return std::filesystem::path(PARTSCOPE_EXAMPLES); }
inline std::filesystem::path cgalMeshes() {
  if (const char* env = std::getenv("PARTSCOPE_CGAL_DATA")) return env;
  return std::filesystem::path(PARTSCOPE_CGAL_DATA);
}
inline bool haveSharedData() { return std::filesystem::is_directory(sharedData() / "labeledDb"); }

}  // namespace partscope::test

// Skips the current test function when ../shared/data is absent.
#define PARTSCOPE_REQUIRE_SHARED_DATA()                                                              \
  do {                                                                                               \
    if (!partscope::test::haveSharedData())                                                          \
      QSKIP(qPrintable(QString("shared data not found at %1 (clone with ../shared beside the repo)") \
                           .arg(QString::fromStdString(partscope::test::sharedData().string()))));   \
  } while (0)
