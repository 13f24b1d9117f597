// libFuzzer target: parsePartNetHierarchy, PartNet's part trees (result.json, result_after_merging.json), then
// the part files of the tree at the depths 0-3, with and without instances (partNetPartFiles): every piece once,
// every label a non-empty path no deeper than the depth.
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <set>
#include <string_view>

#include "mesh/part_import.h"
#include "util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    const partscope::PartNetNode root = partscope::parsePartNetHierarchy(input, "fuzz-input");
    if (root.name.empty()) __builtin_trap();
    for (int run = 0; run <= 7; ++run) {
      const int level = run / 2;
      std::set<std::string> pieces;
      for (const partscope::PartFile& p : partscope::partNetPartFiles(root, "objs", level, run % 2 == 1)) {
        if (p.label.empty() || !pieces.insert(p.path.string()).second) __builtin_trap();
        if (level > 0 && static_cast<int>(std::count(p.label.begin(), p.label.end(), '/')) >= level) __builtin_trap();
      }
    }
  } catch (const partscope::Error&) {
  }
  return 0;
}
