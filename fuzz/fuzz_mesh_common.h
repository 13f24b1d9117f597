#pragma once
// Shared body of the mesh-format fuzz targets: parse the buffer, then build the Mesh the way
// readMeshFile does. Only partscope::Error may escape the parser; anything else (a crash, a
// sanitizer report, std::bad_alloc, another exception type) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "util/errors.h"

namespace partscope::fuzz {

inline void parseAndBuild(const std::uint8_t* data, std::size_t size, MeshFormat format, double stlTolerance = 0.0) {
  const std::string_view buffer(reinterpret_cast<const char*>(data), size);
  try {
    MeshReadOptions options;
    options.stlWeldTolerance = stlTolerance;
    const PolygonSoup soup = parseMeshBuffer(buffer, format, "fuzz-input", options);
    const Mesh mesh = Mesh::fromPolygons(soup, "fuzz");
    // Per-polygon data must line up with the polygons it describes.
    if (!soup.polygonLabels.empty() && soup.polygonLabels.size() != soup.numPolygons()) __builtin_trap();
    if (!soup.polygonColours.empty() && soup.polygonColours.size() != soup.numPolygons()) __builtin_trap();
    if (!soup.vertexColours.empty() && soup.vertexColours.size() != soup.numVertices()) __builtin_trap();
    (void)mesh.numFaces();
  } catch (const partscope::Error&) {
    // Expected for malformed input.
  }
}

}  // namespace partscope::fuzz
