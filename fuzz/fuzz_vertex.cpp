// libFuzzer target: parseVertexLabels, one label per vertex (see fuzz_labels_common.h).
#include "fuzz_labels_common.h"
#include "mesh/vertex_labels.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  partscope::fuzz::parseLabels(data, size, [](std::string_view buffer, const partscope::Mesh& mesh) {
    return partscope::parseVertexLabels(buffer, "fuzz-input", mesh);
  });
  return 0;
}
