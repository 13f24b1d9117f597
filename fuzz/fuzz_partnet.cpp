// libFuzzer target: parsePartNetHierarchy, PartNet's part trees (result.json, result_after_merging.json), then
// the part files of the tree at the depths 0-3 (partNetPartFiles): every piece once, every label a non-empty path.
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
    for (int level = 0; level <= 3; ++level) {
      std::set<std::string> pieces;
      for (const partscope::PartFile& p : partscope::partNetPartFiles(root, "objs", level)) {
        if (p.label.empty() || !pieces.insert(p.path.string()).second) __builtin_trap();
        if (level > 0 && static_cast<int>(std::count(p.label.begin(), p.label.end(), '/')) >= level) __builtin_trap();
      }
    }
  } catch (const partscope::Error&) {
  }
  return 0;
}
