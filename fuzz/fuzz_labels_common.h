#pragma once
// Shared body of the label-file fuzz targets: a fixed small mesh (4 quads fan-triangulated, so
// polygon and face counts differ) and the parser under test.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/errors.h"

namespace partscope::fuzz {

inline const Mesh& labelTestMesh() {
  static const Mesh mesh = [] {
    PolygonSoup soup;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) soup.addVertex(j, i, 0);
    for (std::uint32_t i = 0; i < 2; ++i)
      for (std::uint32_t j = 0; j < 2; ++j) {
        const std::uint32_t a = i * 3 + j;
        for (std::uint32_t v : {a, a + 1, a + 4, a + 3}) soup.polygonIndices.push_back(v);
        soup.closePolygon();
      }
    return Mesh::fromPolygons(soup, "fuzz");
  }();
  return mesh;
}

template <typename Parser>
void parseLabels(const std::uint8_t* data, std::size_t size, Parser&& parse) {
  const std::string_view buffer(reinterpret_cast<const char*>(data), size);
  const Mesh& mesh = labelTestMesh();
  try {
    const Labeling l = parse(buffer, mesh);
    // A parsed labeling always fits the mesh.
    validateLabeling(l, mesh);
  } catch (const partscope::Error&) {
  }
}

}  // namespace partscope::fuzz
