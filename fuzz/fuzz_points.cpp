// libFuzzer target: parseLabelledPoints, labelled point clouds (PLY or text). The input up to its first NUL byte is
// the points; what follows, when there is a NUL, is a file of their labels (one id per point). The points then label
// the label targets' small mesh (faceLabelsFromPoints).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_labels_common.h"
#include "mesh/point_labels.h"
#include "util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view points = input.substr(0, nul);
  const std::string_view labels = nul == std::string_view::npos ? std::string_view() : input.substr(nul + 1);
  try {
    const partscope::LabelledPoints p = partscope::parseLabelledPoints(points, "fuzz-input", labels, "fuzz-labels");
    if (p.labels.size() != static_cast<std::size_t>(p.numPoints())) __builtin_trap();
    for (int l : p.labels)
      if (l < -1 || l >= static_cast<int>(p.names.size())) __builtin_trap();
    // Any finite points, however far or huge, give labels that fit the mesh, or an error.
    partscope::validateLabeling(partscope::faceLabelsFromPoints(partscope::fuzz::labelTestMesh(), p),
                                partscope::fuzz::labelTestMesh());
  } catch (const partscope::Error&) {
  }
  return 0;
}
