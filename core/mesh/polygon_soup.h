#pragma once
// PolygonSoup: what a mesh file holds, before triangulation. Readers fill it in file order;
// Mesh::fromPolygons() turns it into a triangle mesh without reordering or dropping anything.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace partscope {

using Rgb = std::array<std::uint8_t, 3>;

struct PolygonSoup {
  std::vector<double> positions;                 // 3 per vertex, file order
  std::vector<std::uint32_t> polygonOffsets{0};  // polygon p uses indices [off[p], off[p+1])
  std::vector<std::uint32_t> polygonIndices;     // 0-based vertex indices
  std::vector<int> polygonLabels;                // empty, or one label id per polygon (-1 = none)
  std::vector<std::string> labelNames;           // names of label ids (OBJ groups), may be empty
  std::vector<Rgb> polygonColours;               // empty, or one colour per polygon
  std::vector<Rgb> vertexColours;                // empty, or one colour per vertex
  std::vector<int> vertexLabels;                 // empty, or one label id per vertex (-1 = none): PLY label

  std::size_t numVertices() const { return positions.size() / 3; }
  std::size_t numPolygons() const { return polygonOffsets.size() - 1; }
  void addVertex(double x, double y, double z) {
    positions.push_back(x);
    positions.push_back(y);
    positions.push_back(z);
  }
  void closePolygon() { polygonOffsets.push_back(static_cast<std::uint32_t>(polygonIndices.size())); }
};

}  // namespace partscope
