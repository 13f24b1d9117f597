#pragma once
// Mesh readers and writers: OFF, OBJ, PLY (ASCII, binary little/big endian), STL (ASCII,
// binary), glTF 2.0 (.gltf, .glb; io_gltf.cpp says what is read and written). Readers keep the file's polygon order
// exactly; polygons are fan-triangulated with a map back (Mesh::faceToPolygon). Per-face data the file carries (PLY
// label/colour properties, OBJ groups) is kept. Every malformed input is an IoError naming the file and line/byte;
// counts in a header are checked against the file size before anything is allocated.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/polygon_soup.h"

namespace partscope {

enum class MeshFormat { Off, Obj, Ply, Stl, Gltf, Glb };  // Gltf: JSON with the buffer embedded; Glb: binary

// Format from the file extension (case-insensitive). Throws IoError for an unknown extension.
MeshFormat meshFormatFromPath(const std::filesystem::path& path);
// The extension of path in lower case (".ply"), empty when it has none.
std::string lowerExtension(const std::filesystem::path& path);
std::string_view meshFormatName(MeshFormat format);

struct MeshReadOptions {
  double stlWeldTolerance = 0.0;  // STL: vertices closer than this (mesh units) are merged; 0 = exact
  // glTF: the folder external files (a .gltf's .bin) are read from, never above it; empty = none may be read.
  // readMeshFile sets it to the file's own folder.
  std::filesystem::path externalFilesFolder;
};

// What a mesh file holds besides geometry, per polygon (map to faces with faceToPolygon).
struct MeshFile {
  Mesh mesh;
  MeshFormat format = MeshFormat::Off;
  std::vector<int> polygonLabels;       // empty, or per polygon (-1 = none): PLY label, OBJ group, glTF material
  std::vector<std::string> labelNames;  // names of label ids, when the file has them (OBJ, glTF)
  std::vector<Rgb> polygonColours;      // empty, or per polygon
  std::vector<Rgb> vertexColours;       // empty, or per vertex
  std::vector<int> vertexLabels;        // empty, or per vertex (-1 = none): a PLY vertex 'label' property
};

// Parsers over an in-memory buffer (what the fuzz targets call). fileName is used in errors.
PolygonSoup parseOff(std::string_view data, const std::string& fileName);
PolygonSoup parseObj(std::string_view data, const std::string& fileName);
PolygonSoup parsePly(std::string_view data, const std::string& fileName);
// A PLY point cloud: the vertex element (positions, an integer vertex 'label') of a file with or without faces,
// and, when comments is not null, the text of the header's comment lines. Throws IoError as parsePly.
PolygonSoup parsePlyPoints(std::string_view data, const std::string& fileName,
                           std::vector<std::string>* comments = nullptr);
PolygonSoup parseStl(std::string_view data, const std::string& fileName, double weldTolerance = 0.0);
// glTF 2.0, JSON or binary (told apart by the "glTF" magic). External files (a .gltf's .bin) are read from
// inside baseDir only; with baseDir null (an in-memory buffer) a file that needs one is an IoError.
PolygonSoup parseGltf(std::string_view data, const std::string& fileName, const std::filesystem::path* baseDir);
// Whether a PLY header (the start of a file, up to end_header) declares a per-face label property
// ("label" or "segment"): such a file beside a mesh of the same name is that mesh's label file. A
// malformed or incomplete header gives false. Threading: pure.
bool plyHeaderHasFaceLabels(std::string_view data);
PolygonSoup parseMeshBuffer(std::string_view data, MeshFormat format, const std::string& fileName,
                            const MeshReadOptions& options = {});

// Reads a mesh file. Throws IoError (file, line/byte, problem).
MeshFile readMeshFile(const std::filesystem::path& path, const MeshReadOptions& options = {});
Mesh readMesh(const std::filesystem::path& path, const MeshReadOptions& options = {});

struct MeshWriteOptions {
  std::optional<MeshFormat> format;                      // default: from the extension
  bool binary = true;                                    // PLY/STL: binary little endian; false = ASCII
  const std::vector<int>* faceLabels = nullptr;          // per face; PLY 'label' property, OBJ groups, glTF materials
  const std::vector<std::string>* labelNames = nullptr;  // OBJ group and glTF material names (label id -> name)
  const std::vector<Rgb>* faceColours = nullptr;         // per face; PLY red/green/blue, OFF colours, glTF (per label)
  const std::vector<int>* vertexLabels = nullptr;        // per vertex; PLY vertex 'label' property
  int precision = 17;                                    // significant digits for text coordinates (17 = exact)
};

// Writes triangles (face order kept) atomically. Throws IoError.
void writeMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshWriteOptions& options = {});
// Serialises to a string (for tests and in-memory round trips).
std::string writeMeshToString(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options = {});

namespace detail {
// Largest count a header may claim given the bytes left and the minimum bytes per element.
// Throws IoError when count is larger (a header that claims 10^12 vertices in a 1 KB file).
void checkClaimedCount(std::uint64_t count, std::size_t bytesLeft, std::size_t minBytesPerElement,
                       std::string_view what, const std::string& fileName);
}  // namespace detail

}  // namespace partscope
