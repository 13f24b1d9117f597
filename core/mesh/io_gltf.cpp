// glTF 2.0 reader/writer (.gltf JSON, .glb binary), through tinygltf (Debian's libtinygltf-dev).
//
// Reading: the triangles of the default scene (else scene 0; a file without scenes: every mesh once),
// each node's transform (matrix, or translation * rotation * scale, composed down the tree) applied
// to its positions. Primitives in mode TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN become triangles
// in the file's order (primitives in order, nodes depth-first); points and lines add vertices only.
// Positions are floats, or bytes or shorts as KHR_mesh_quantization allows (what gltfpack writes);
// compressed geometry (Draco, meshopt) is refused by name.
// Primitives of one node that share a POSITION accessor share vertices (so parts written as one
// primitive per label stay joined). Labels: a primitive's material name is its label (ids in the
// order of the materials array, equal names one label); primitives without a named material are
// unlabelled; a file without named materials has no labels. Images are never decoded, and external
// files (a .gltf's .bin) are read only from the file's own folder: never above it, never for an
// in-memory buffer. Every accessor is checked against its buffer before it is read, and a scene is
// counted from its accessors first: more than kMaxTriangles triangles or vertices once placed is
// refused before anything is allocated. The node tree is walked with a stack of its own.
//
// Writing: one mesh, one node, one primitive per label (in id order, then the unlabelled faces),
// sharing one float32 POSITION accessor; a material per label name (in id order, also for labels
// with no faces) with the label's colour as its base colour (the palette's when no colours are
// given, so that tools merging equal materials keep the labels apart), matte and double-sided. glTF stores
// positions as float32, so coordinates round to about 7 significant digits (like binary STL).
// Grouping by label reorders the triangles; the original order is kept in the mesh's extras
// ("partscope_face_order": an accessor of uint32 face ids) and restored by this reader, so label
// files of the mesh stay valid. .gltf embeds the buffer as a base64 data URI (one file).
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace {
namespace fs = std::filesystem;

// More triangles (or vertices) than this after instancing is refused: a small file whose nodes or
// primitives repeat one large accessor would otherwise expand to gigabytes. 2^25 = 33.5M triangles,
// ~30 times the largest mesh the app is measured on (1.2M faces).
constexpr std::size_t kMaxTriangles = std::size_t{1} << 25;

bool isImage(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  for (const char* image : {".png", ".jpg", ".jpeg", ".webp", ".ktx2", ".ktx", ".gif", ".bmp", ".dds", ".basis"})
    if (ext == image) return true;
  return false;
}

// What the file-system callbacks may read: files inside baseDir only.
struct FileAccess {
  const fs::path* baseDir = nullptr;
  std::vector<std::string> refused;  // paths asked for and not allowed (named in the error)
  bool allowed(const std::string& path) {
    if (check(path)) return true;
    if (std::find(refused.begin(), refused.end(), path) == refused.end()) refused.push_back(path);
    return false;
  }
  bool check(const std::string& path) const {
    if (!baseDir) return false;
    const fs::path p = fs::path(path).lexically_normal();
    const fs::path rel = p.lexically_relative(baseDir->lexically_normal());
    if (rel.empty() || rel.is_absolute()) return false;
    const auto first = rel.begin();
    if (first == rel.end() || *first == "..") return false;
    // Images are never needed: refusing them keeps the loader from reading (and decoding) them.
    return !isImage(p);
  }
};

bool fileExists(const std::string& path, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  std::error_code ec;
  return access->allowed(path) && fs::is_regular_file(path, ec);
}
std::string expandFilePath(const std::string& path, void*) { return path; }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  if (!access->allowed(path)) {
    if (err) *err += "refused to read " + path + " (outside the file's folder, or an image)\n";
    return false;
  }
  try {
    const std::string bytes = readFileToString(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const Error& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed while reading\n";
  return false;
}
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // geometry only: images are not decoded
}

std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

// The bytes of an accessor's elements, checked: element k starts at data + k * stride.
struct AccessorView {
  const unsigned char* data = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
};

AccessorView viewAccessor(const tinygltf::Model& model, int index, std::size_t elementSize, const std::string& what,
                          const std::string& fileName) {
  auto fail = [&](const std::string& problem) -> AccessorView {
    throw IoError(fileName, "glTF: " + what + " (accessor " + std::to_string(index) + ") " + problem);
  };
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) fail("does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse) fail("is sparse, which PartScope does not read");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size())
    fail("has no buffer view");
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) fail("refers to a missing buffer");
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(v.buffer)].data;
  const std::uint64_t viewEnd = std::uint64_t{v.byteOffset} + v.byteLength;
  if (viewEnd > buffer.size())
    fail("lies in a buffer view that ends at byte " + std::to_string(viewEnd) + " of a buffer of " +
         std::to_string(buffer.size()) + " bytes");
  const std::size_t stride = v.byteStride == 0 ? elementSize : v.byteStride;
  if (stride < elementSize) fail("has a byte stride smaller than its element");
  AccessorView out;
  out.stride = stride;
  out.count = a.count;
  if (a.count == 0) return out;
  const std::uint64_t start = std::uint64_t{v.byteOffset} + a.byteOffset;
  const std::uint64_t end = start + std::uint64_t{stride} * (a.count - 1) + elementSize;
  if (a.count > buffer.size() || end > viewEnd)
    fail("claims " + std::to_string(a.count) + " elements, more than its buffer view holds");
  out.data = buffer.data() + start;
  return out;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index, const std::string& what,
                                       const std::string& fileName) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw IoError(fileName, "glTF: " + what + " (accessor " + std::to_string(index) + ") does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  std::size_t size = 0;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      size = 1;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      size = 2;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      size = 4;
      break;
    default:
      throw IoError(fileName, "glTF: " + what + " (accessor " + std::to_string(index) +
                                  ") must be unsigned bytes, shorts or ints");
  }
  if (a.type != TINYGLTF_TYPE_SCALAR)
    throw IoError(fileName, "glTF: " + what + " (accessor " + std::to_string(index) + ") is not a list of scalars");
  const AccessorView view = viewAccessor(model, index, size, what, fileName);
  std::vector<std::uint32_t> out(view.count);
  for (std::size_t k = 0; k < view.count; ++k) {
    const unsigned char* p = view.data + k * view.stride;
    if (size == 1) {
      out[k] = p[0];
    } else if (size == 2) {
      std::uint16_t s;
      std::memcpy(&s, p, 2);
      out[k] = s;
    } else {
      std::memcpy(&out[k], p, 4);
    }
  }
  return out;
}

// POSITION components: float, or the integer types KHR_mesh_quantization allows (gltfpack writes
// unsigned shorts and moves the dequantization into the node's transform), normalized or not.
std::size_t positionComponentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    default:
      return 0;
  }
}
double positionComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float x;
      std::memcpy(&x, p, 4);
      return x;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto x = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(x / 127.0, -1.0) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t x;
      std::memcpy(&x, p, 2);
      return normalized ? std::max(x / 32767.0, -1.0) : x;
    }
    default: {  // unsigned short
      std::uint16_t x;
      std::memcpy(&x, p, 2);
      return normalized ? x / 65535.0 : x;
    }
  }
}

// Compressed geometry (Draco, meshopt) is not decoded: said by name before tinygltf reports a
// buffer that does not add up. Reads only the top-level "extensionsRequired" of the JSON.
void refuseCompressedGeometry(std::string_view data, const std::string& fileName) {
  std::string_view text = data;
  if (data.size() >= 20 && std::memcmp(data.data(), "glTF", 4) == 0) {
    std::uint32_t length;
    std::memcpy(&length, data.data() + 12, 4);
    if (length > data.size() - 20) return;  // tinygltf says what is wrong with the container
    text = data.substr(20, length);
  }
  if (text.find("extensionsRequired") == std::string_view::npos) return;  // the usual case: no second parse
  const nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (!doc.is_object() || !doc.contains("extensionsRequired") || !doc["extensionsRequired"].is_array()) return;
  for (const auto& e : doc["extensionsRequired"]) {
    if (!e.is_string()) continue;
    const std::string name = e.get<std::string>();
    if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" || name == "KHR_meshopt_compression")
      throw IoError(fileName, "glTF: the geometry is compressed (" + name +
                                  "), which PartScope does not decode; write the file without compression "
                                  "(gltfpack without -c, or Blender's glTF export with compression off)");
  }
}

Eigen::Affine3d nodeTransform(const tinygltf::Node& node, const std::string& fileName, int index) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[static_cast<std::size_t>(4 * c + r)];  // column-major
    t.matrix() = m;
  } else {
    if (!node.matrix.empty())
      throw IoError(fileName, "glTF: node " + std::to_string(index) + " has a matrix of " +
                                  std::to_string(node.matrix.size()) + " numbers, not 16");
    if (node.translation.size() == 3)
      t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // x y z w
      if (!(q.norm() > 0)) throw IoError(fileName, "glTF: node " + std::to_string(index) + " has a zero rotation");
      t.rotate(q.normalized());
    }
    if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  }
  if (!t.matrix().allFinite())
    throw IoError(fileName, "glTF: node " + std::to_string(index) + " has a transform that is not finite");
  return t;
}

class SoupBuilder {
 public:
  SoupBuilder(const tinygltf::Model& model, const std::string& fileName) : m_model(model), m_file(fileName) {
    // Label ids: named materials in the materials array's order, equal names one id.
    std::map<std::string, int> ids;
    for (const tinygltf::Material& m : model.materials) {
      int id = -1;
      if (!m.name.empty()) {
        const auto [it, added] = ids.emplace(m.name, static_cast<int>(m_soup.labelNames.size()));
        if (added) m_soup.labelNames.push_back(m.name);
        id = it->second;
      }
      m_materialLabel.push_back(id);
    }
  }

  // Counts first (from the accessors' counts, nothing read), so that a scene too large is refused
  // before anything is allocated for it; then reads.
  void addScene() {
    std::uint64_t triangles = 0, vertices = 0;
    forEachInstance([&](int mesh, const Eigen::Affine3d&, int) { countMesh(mesh, triangles, vertices); });
    if (triangles > kMaxTriangles || vertices > kMaxTriangles)
      throw IoError(m_file, "glTF: the scene has more than " + std::to_string(kMaxTriangles) + " " +
                                (triangles > kMaxTriangles ? "triangles" : "vertices") +
                                " once every node's mesh is placed (" + std::to_string(triangles) + " triangles, " +
                                std::to_string(vertices) + " vertices)");
    forEachInstance([&](int mesh, const Eigen::Affine3d& t, int node) { addMesh(mesh, t, node); });
  }

  PolygonSoup finish() {
    if (m_soup.numVertices() == 0) throw IoError(m_file, "glTF: the scene has no mesh with positions");
    restoreFaceOrder();
    // A file without a labelled triangle has no labels (not a labeling with every face unlabelled).
    if (std::none_of(m_soup.polygonLabels.begin(), m_soup.polygonLabels.end(), [](int l) { return l >= 0; })) {
      m_soup.polygonLabels.clear();
      m_soup.labelNames.clear();
    }
    return std::move(m_soup);
  }

 private:
  // Every mesh the scene places, with its node's world transform, nodes depth-first in the file's
  // order. An explicit stack, not recursion: a chain of a million nodes must not overflow the stack.
  template <typename Visit>
  void forEachInstance(Visit&& visit) const {
    const auto& m = m_model;
    if (m.scenes.empty()) {
      for (std::size_t i = 0; i < m.meshes.size(); ++i) visit(static_cast<int>(i), Eigen::Affine3d::Identity(), -1);
      return;
    }
    const int scene =
        m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size() ? m.defaultScene : 0;
    const std::vector<int>& roots = m.scenes[static_cast<std::size_t>(scene)].nodes;
    std::vector<char> seen(m.nodes.size(), 0);
    std::vector<std::pair<int, Eigen::Affine3d>> stack;
    for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, Eigen::Affine3d::Identity());
    while (!stack.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      if (index < 0 || static_cast<std::size_t>(index) >= m.nodes.size())
        throw IoError(m_file, "glTF: node " + std::to_string(index) + " does not exist");
      if (seen[static_cast<std::size_t>(index)])
        throw IoError(m_file, "glTF: node " + std::to_string(index) + " is reached twice (the nodes must form a tree)");
      seen[static_cast<std::size_t>(index)] = 1;
      const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(index)];
      const Eigen::Affine3d t = parent * nodeTransform(node, m_file, index);
      if (!t.matrix().allFinite())
        throw IoError(m_file, "glTF: node " + std::to_string(index) + " has a transform that is not finite");
      if (node.mesh >= 0) visit(node.mesh, t, index);
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.emplace_back(*c, t);
    }
  }

  // What addMesh will add, from the accessors' counts (entries it will refuse count as nothing): the
  // same vertices (one copy per POSITION accessor per instance) and the same triangles per mode.
  void countMesh(int meshIndex, std::uint64_t& triangles, std::uint64_t& vertices) const {
    if (meshIndex < 0 || static_cast<std::size_t>(meshIndex) >= m_model.meshes.size()) return;
    auto count = [&](int accessor) -> std::uint64_t {
      return accessor >= 0 && static_cast<std::size_t>(accessor) < m_model.accessors.size()
                 ? m_model.accessors[static_cast<std::size_t>(accessor)].count
                 : 0;
    };
    std::vector<int> positions;
    for (const tinygltf::Primitive& prim : m_model.meshes[static_cast<std::size_t>(meshIndex)].primitives) {
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) continue;
      if (std::find(positions.begin(), positions.end(), pos->second) == positions.end()) {
        positions.push_back(pos->second);
        vertices += count(pos->second);
      }
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      const std::uint64_t corners = prim.indices >= 0 ? count(prim.indices) : count(pos->second);
      if (mode == TINYGLTF_MODE_TRIANGLES) triangles += corners / 3;
      if ((mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) && corners >= 3)
        triangles += corners - 2;
    }
  }

  void addMesh(int meshIndex, const Eigen::Affine3d& t, int nodeIndex) {
    if (static_cast<std::size_t>(meshIndex) >= m_model.meshes.size())
      throw IoError(m_file, "glTF: mesh " + std::to_string(meshIndex) + " does not exist");
    const tinygltf::Mesh& mesh = m_model.meshes[static_cast<std::size_t>(meshIndex)];
    ++m_meshInstances;
    m_lastMesh = meshIndex;
    std::map<int, std::uint32_t> firstVertex;  // POSITION accessor -> its first vertex in the soup (this node)
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      // Points and lines carry no faces; their positions are still vertices (a point cloud reads as
      // vertices without faces, as a PLY without faces does).
      const bool faces =
          mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) throw IoError(m_file, "glTF: " + what + " has no POSITION");
      const int posIndex = pos->second;
      if (posIndex < 0 || static_cast<std::size_t>(posIndex) >= m_model.accessors.size())
        throw IoError(m_file, "glTF: " + what + " has a POSITION accessor that does not exist");
      const tinygltf::Accessor& pa = m_model.accessors[static_cast<std::size_t>(posIndex)];
      const std::size_t componentSize = positionComponentSize(pa.componentType);
      if (pa.type != TINYGLTF_TYPE_VEC3 || componentSize == 0)
        throw IoError(
            m_file,
            "glTF: " + what + " has positions that are not triples of floats, bytes or shorts (KHR_mesh_quantization)");
      const AccessorView positions = viewAccessor(m_model, posIndex, 3 * componentSize, what + " POSITION", m_file);
      auto [slot, added] = firstVertex.emplace(posIndex, static_cast<std::uint32_t>(m_soup.numVertices()));
      if (added) {  // addScene's count keeps the total under kMaxTriangles, so ids fit 32 bits
        for (std::size_t k = 0; k < positions.count; ++k) {
          const unsigned char* e = positions.data + k * positions.stride;
          const Eigen::Vector3d v =
              t * Eigen::Vector3d(positionComponent(e, pa.componentType, pa.normalized),
                                  positionComponent(e + componentSize, pa.componentType, pa.normalized),
                                  positionComponent(e + 2 * componentSize, pa.componentType, pa.normalized));
          if (!v.allFinite())
            throw IoError(m_file,
                          "glTF: " + what + " vertex " + std::to_string(k) + " is not finite" +
                              (nodeIndex >= 0 ? " (after node " + std::to_string(nodeIndex) + "'s transform)" : ""));
          m_soup.addVertex(v.x(), v.y(), v.z());
        }
      }
      if (!faces) continue;
      const std::uint32_t base = slot->second;
      std::vector<std::uint32_t> idx;
      if (prim.indices >= 0) {
        idx = readIndices(m_model, prim.indices, what + " indices", m_file);
        for (std::size_t k = 0; k < idx.size(); ++k)
          if (idx[k] >= positions.count)
            throw IoError(m_file, "glTF: " + what + " index " + std::to_string(k) + " is " + std::to_string(idx[k]) +
                                      ", but there are " + std::to_string(positions.count) + " positions");
      } else {
        idx.resize(positions.count);
        for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<std::uint32_t>(k);
      }
      int label = -1;
      if (prim.material >= 0) {
        if (static_cast<std::size_t>(prim.material) >= m_materialLabel.size())
          throw IoError(m_file, "glTF: " + what + " has a material that does not exist");
        label = m_materialLabel[static_cast<std::size_t>(prim.material)];
      }
      std::size_t triangles = 0;
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (idx.size() % 3 != 0)
          throw IoError(m_file,
                        "glTF: " + what + " has " + std::to_string(idx.size()) + " corners, not a multiple of 3");
        triangles = idx.size() / 3;
      } else {
        triangles = idx.size() >= 3 ? idx.size() - 2 : 0;
      }
      for (std::size_t k = 0; k < triangles; ++k) {
        std::uint32_t a, b, c;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
          a = idx[3 * k], b = idx[3 * k + 1], c = idx[3 * k + 2];
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
          a = idx[k], b = idx[k + 1], c = idx[k + 2];
          if (k % 2 == 1) std::swap(a, b);  // every other triangle of a strip is flipped back
        } else {
          a = idx[0], b = idx[k + 1], c = idx[k + 2];
        }
        m_soup.polygonIndices.insert(m_soup.polygonIndices.end(), {base + a, base + b, base + c});
        m_soup.closePolygon();
        m_soup.polygonLabels.push_back(label);
      }
    }
  }

  // PartScope's own files: one mesh, drawn once, whose extras give the original face order.
  void restoreFaceOrder() {
    if (m_meshInstances != 1 || m_lastMesh < 0) return;
    const tinygltf::Value& extras = m_model.meshes[static_cast<std::size_t>(m_lastMesh)].extras;
    if (!extras.IsObject() || !extras.Has("partscope_face_order")) return;
    const tinygltf::Value& v = extras.Get("partscope_face_order");
    if (!v.IsInt()) throw IoError(m_file, "glTF: partscope_face_order is not an accessor index");
    const std::vector<std::uint32_t> order = readIndices(m_model, v.GetNumberAsInt(), "partscope_face_order", m_file);
    const std::size_t n = m_soup.numPolygons();
    if (order.size() != n)
      throw IoError(m_file, "glTF: partscope_face_order has " + std::to_string(order.size()) + " entries for " +
                                std::to_string(n) + " triangles");
    std::vector<std::uint32_t> where(n, std::numeric_limits<std::uint32_t>::max());
    for (std::size_t k = 0; k < n; ++k) {
      if (order[k] >= n || where[order[k]] != std::numeric_limits<std::uint32_t>::max())
        throw IoError(m_file, "glTF: partscope_face_order is not an order of the " + std::to_string(n) + " triangles");
      where[order[k]] = static_cast<std::uint32_t>(k);
    }
    PolygonSoup sorted;
    sorted.positions = std::move(m_soup.positions);
    sorted.labelNames = std::move(m_soup.labelNames);
    sorted.polygonIndices.reserve(3 * n);
    sorted.polygonLabels.reserve(n);
    for (std::size_t f = 0; f < n; ++f) {
      const std::size_t k = where[f];
      for (int c = 0; c < 3; ++c)
        sorted.polygonIndices.push_back(m_soup.polygonIndices[3 * k + static_cast<std::size_t>(c)]);
      sorted.closePolygon();
      sorted.polygonLabels.push_back(m_soup.polygonLabels[k]);
    }
    m_soup = std::move(sorted);
  }

  const tinygltf::Model& m_model;
  const std::string& m_file;
  PolygonSoup m_soup;
  std::vector<int> m_materialLabel;
  int m_meshInstances = 0;
  int m_lastMesh = -1;
};

// sRGB byte -> linear factor (glTF colours are linear) and back.
double srgbToLinear(std::uint8_t c) {
  const double s = c / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

template <typename T>
void appendBytes(std::vector<unsigned char>& buffer, const T* data, std::size_t count) {
  const auto* p = reinterpret_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + count * sizeof(T));
}

int addView(tinygltf::Model& model, std::size_t offset, std::size_t length, int target) {
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = length;
  v.target = target;
  model.bufferViews.push_back(v);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int addIndexAccessor(tinygltf::Model& model, const std::vector<std::uint32_t>& values, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  const std::size_t offset = buffer.size();
  appendBytes(buffer, values.data(), values.size());
  tinygltf::Accessor a;
  a.bufferView = addView(model, offset, values.size() * 4, target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = values.size();
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}
}  // namespace

PolygonSoup parseGltf(std::string_view data, const std::string& fileName, const fs::path* baseDir) {
  refuseCompressedGeometry(data, fileName);
  tinygltf::TinyGLTF loader;
  FileAccess access;
  access.baseDir = baseDir;
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = baseDir ? baseDir->string() : std::string();
  if (data.size() > std::numeric_limits<unsigned int>::max()) throw IoError(fileName, "glTF: file larger than 4 GB");
  bool ok = false;
  try {
    if (data.size() >= 4 && std::memcmp(data.data(), "glTF", 4) == 0)
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(data.data()),
                                       static_cast<unsigned int>(data.size()), base);
    else
      ok = loader.LoadASCIIFromString(&model, &err, &warn, data.data(), static_cast<unsigned int>(data.size()), base);
  } catch (const std::exception& e) {
    throw IoError(fileName, std::string("glTF: ") + e.what());
  }
  if (!ok) {
    std::string why = "glTF: " + (err.empty() ? std::string("cannot be read") : oneLine(err));
    for (const std::string& path : access.refused)
      if (!isImage(path))  // a missing image is only a warning: it never fails the load
        why += baseDir ? "; " + path + " is outside the file's folder, and only files inside it are read"
                       : "; " + path + " is a file, and a glTF read from memory cannot refer to files";
    throw IoError(fileName, why);
  }
  SoupBuilder builder(model, fileName);
  builder.addScene();
  return builder.finish();
}

namespace detail {
void writeGltf(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options, bool binary) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "PartScope";
  model.buffers.emplace_back();
  std::vector<unsigned char>& buffer = model.buffers[0].data;

  // Positions, float32, with the bounds the format requires.
  const int nv = mesh.numVertices();
  std::vector<float> xyz(static_cast<std::size_t>(nv) * 3);
  std::vector<double> lo(3, std::numeric_limits<double>::max()), hi(3, std::numeric_limits<double>::lowest());
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      const float x = static_cast<float>(mesh.vertices()(v, c));
      if (!std::isfinite(x)) throw IoError("glTF", "vertex " + std::to_string(v) + " does not fit a float");
      xyz[static_cast<std::size_t>(3 * v + c)] = x;
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], static_cast<double>(x));
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], static_cast<double>(x));
    }
  appendBytes(buffer, xyz.data(), xyz.size());
  tinygltf::Accessor positions;
  positions.bufferView = addView(model, 0, buffer.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.type = TINYGLTF_TYPE_VEC3;
  positions.count = static_cast<std::size_t>(nv);
  if (nv > 0) positions.minValues = lo, positions.maxValues = hi;
  model.accessors.push_back(positions);

  // Faces by label: labels in id order, then the unlabelled faces.
  const std::vector<int>* labels = options.faceLabels;
  int numLabels = options.labelNames ? static_cast<int>(options.labelNames->size()) : 0;
  if (labels)
    for (int l : *labels) numLabels = std::max(numLabels, l + 1);
  std::vector<std::vector<std::uint32_t>> groups(static_cast<std::size_t>(numLabels) + 1);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const int l = labels ? (*labels)[static_cast<std::size_t>(f)] : -1;
    groups[l < 0 ? static_cast<std::size_t>(numLabels) : static_cast<std::size_t>(l)].push_back(
        static_cast<std::uint32_t>(f));
  }
  // Materials: one per label (named; colour from the label's first face), one unnamed grey.
  auto addMaterial = [&](const std::string& name, Rgb colour) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {srgbToLinear(colour[0]), srgbToLinear(colour[1]), srgbToLinear(colour[2]),
                                              1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0;
    m.doubleSided = true;
    model.materials.push_back(m);
  };
  if (labels) {
    for (int l = 0; l < numLabels; ++l) {
      const auto& g = groups[static_cast<std::size_t>(l)];
      // Without colours, the default palette's: distinct materials, which tools that merge equal
      // materials (gltfpack does, names aside) keep apart.
      Rgb colour = defaultLabelColour(l);
      if (options.faceColours && !g.empty()) colour = (*options.faceColours)[g.front()];
      std::string name = options.labelNames && static_cast<std::size_t>(l) < options.labelNames->size()
                             ? (*options.labelNames)[static_cast<std::size_t>(l)]
                             : std::string();
      if (name.empty()) name = "label " + std::to_string(l);
      addMaterial(name, colour);
    }
    if (!groups.back().empty()) addMaterial("", Rgb{180, 180, 180});
  }

  tinygltf::Mesh shape;
  shape.name = mesh.name();
  std::vector<std::uint32_t> order;
  order.reserve(static_cast<std::size_t>(mesh.numFaces()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty()) continue;
    std::vector<std::uint32_t> corners;
    corners.reserve(3 * groups[g].size());
    for (std::uint32_t f : groups[g])
      for (int c = 0; c < 3; ++c) corners.push_back(static_cast<std::uint32_t>(mesh.faces()(static_cast<int>(f), c)));
    order.insert(order.end(), groups[g].begin(), groups[g].end());
    tinygltf::Primitive p;
    p.attributes["POSITION"] = 0;
    p.indices = addIndexAccessor(model, corners, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    p.mode = TINYGLTF_MODE_TRIANGLES;
    if (labels) p.material = g < static_cast<std::size_t>(numLabels) ? static_cast<int>(g) : numLabels;
    shape.primitives.push_back(p);
  }
  bool identity = true;
  for (std::size_t k = 0; k < order.size(); ++k) identity = identity && order[k] == k;
  if (!identity) {
    tinygltf::Value::Object extras;
    extras["partscope_face_order"] = tinygltf::Value(addIndexAccessor(model, order, 0));
    shape.extras = tinygltf::Value(extras);
  }
  if (mesh.numFaces() == 0) {  // vertices only: a point cloud, so the positions are part of the scene
    tinygltf::Primitive p;
    p.attributes["POSITION"] = 0;
    p.mode = TINYGLTF_MODE_POINTS;
    shape.primitives.push_back(p);
  }
  model.meshes.push_back(shape);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = mesh.name();
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  std::ostringstream text(std::ios::binary);
  if (!writer.WriteGltfSceneToStream(&model, text, !binary, binary))
    throw IoError("glTF", "tinygltf could not write the model");
  out << text.str();
}
}  // namespace detail

}  // namespace partscope
