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

// Skips the current test function when the CGAL demo meshes (Debian's libcgal-demo, unpacked by
// tests/core/CMakeLists.txt) are absent.
#define PARTSCOPE_REQUIRE_CGAL_MESHES()                                                                            \
  do {                                                                                                             \
    if (!std::filesystem::is_directory(partscope::test::cgalMeshes()))                                             \
      QSKIP(qPrintable(QString("CGAL demo meshes not found at %1: install Debian's libcgal-demo and re-run "       \
                               "cmake (tests/core/CMakeLists.txt unpacks /usr/share/doc/libcgal-dev/data.tar.gz)") \
                           .arg(QString::fromStdString(partscope::test::cgalMeshes().string()))));                 \
  } while (0)
