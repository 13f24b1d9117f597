#include "mesh/part_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <nlohmann/json.hpp>

#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace fs = std::filesystem;

MergedParts mergePartMeshes(const std::vector<PartFile>& parts, const std::string& name,
                            const PartMergeOptions& options, const RunControl& control) {
  if (parts.empty()) throw InvalidInput(name + ": no part meshes to merge");
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> faceToPolygon, faceLabels;
  MergedParts out;
  // The weld: an exact position -> its vertex. std::map's ordering treats 0.0 and -0.0 as one position.
  std::map<std::array<double, 3>, int> byPosition;
  int polygons = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    control.checkpoint(i, parts.size(), "reading the parts");
    const Mesh part = readMesh(parts[i].path);  // IoError names the file
    const int label = out.labels.labelId(parts[i].label);
    std::vector<int> newId(static_cast<std::size_t>(part.numVertices()));
    for (int v = 0; v < part.numVertices(); ++v) {
      const Eigen::Vector3d p = part.vertex(v);
      if (options.weld) {
        const auto [it, added] = byPosition.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(vertices.size()));
        newId[static_cast<std::size_t>(v)] = it->second;
        if (!added) {
          ++out.weldedVertices;
          continue;
        }
      } else {
        newId[static_cast<std::size_t>(v)] = static_cast<int>(vertices.size());
      }
      vertices.push_back(p);
    }
    out.firstFace.push_back(static_cast<int>(faces.size()));
    for (int f = 0; f < part.numFaces(); ++f) {
      faces.push_back({newId[static_cast<std::size_t>(part.faces()(f, 0))],
                       newId[static_cast<std::size_t>(part.faces()(f, 1))],
                       newId[static_cast<std::size_t>(part.faces()(f, 2))]});
      faceToPolygon.push_back(polygons + part.faceToPolygon()[static_cast<std::size_t>(f)]);
      faceLabels.push_back(label);
    }
    polygons += part.numPolygons();
  }
  if (faces.empty()) throw InvalidInput(name + ": the part meshes have no faces");
  Mesh::Vertices v(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) v.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  Mesh::Faces f(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) f(static_cast<Eigen::Index>(i), k) = faces[i][static_cast<std::size_t>(k)];
  out.mesh = Mesh(std::move(v), std::move(f), std::move(faceToPolygon), name);
  out.labels.faceLabels = std::move(faceLabels);
  return out;
}

namespace {

constexpr int kMaxDepth = 200;

PartNetNode parseNode(const nlohmann::json& j, const std::string& fileName, const std::string& where, int depth) {
  if (depth > kMaxDepth)
    throw InvalidInput(fileName + ": the part tree is deeper than " + std::to_string(kMaxDepth) + " levels");
  if (!j.is_object()) throw InvalidInput(fileName + ": " + where + " is not an object");
  PartNetNode n;
  const auto id = j.find("id");
  if (id != j.end() && id->is_number_integer()) n.id = id->get<long long>();
  const std::string at = where + (n.id >= 0 ? " (id " + std::to_string(n.id) + ")" : std::string());
  const auto name = j.find("name");
  if (name == j.end() || !name->is_string() || name->get<std::string>().empty())
    throw InvalidInput(fileName + ": " + at + " has no \"name\"");
  n.name = name->get<std::string>();
  if (n.name.find('/') != std::string::npos)  // '/' joins the names of a path (partNetPartFiles)
    throw InvalidInput(fileName + ": the name '" + n.name + "' of " + at + " holds a '/'");
  const auto text = j.find("text");
  if (text != j.end() && text->is_string()) n.text = text->get<std::string>();
  const auto objs = j.find("objs");
  if (objs != j.end()) {
    if (!objs->is_array()) throw InvalidInput(fileName + ": \"objs\" of part '" + n.name + "' is not a list");
    for (const auto& o : *objs) {
      if (!o.is_string() || o.get<std::string>().empty())
        throw InvalidInput(fileName + ": \"objs\" of part '" + n.name + "' holds something other than a file name");
      n.objs.push_back(o.get<std::string>());
    }
  }
  const auto children = j.find("children");
  if (children != j.end()) {
    if (!children->is_array()) throw InvalidInput(fileName + ": \"children\" of part '" + n.name + "' is not a list");
    for (std::size_t c = 0; c < children->size(); ++c)
      n.children.push_back(
          parseNode((*children)[c], fileName, "child " + std::to_string(c) + " of part '" + n.name + "'", depth + 1));
  }
  return n;
}

struct LeafWalk {
  int level = 1;
  bool instances = false;
  fs::path objsFolder;
  std::vector<PartFile> out;
  std::map<std::string, std::string> owner;                            // piece -> the leaf that lists it
  std::map<std::string, std::vector<const PartNetNode*>> instancesOf;  // label -> its part nodes, in tree order
};

void collectLeaves(const PartNetNode& node, std::vector<const PartNetNode*>& path, LeafWalk& w) {
  path.push_back(&node);
  for (const PartNetNode& c : node.children) collectLeaves(c, path, w);
  if (node.children.empty()) {
    // The label: the names below the root (path[0]; a root without children is one part) down to `level`.
    const std::size_t first = path.size() > 1 ? 1 : 0;
    const std::size_t last =
        w.level > 0 ? std::min(path.size(), first + static_cast<std::size_t>(w.level)) : path.size();
    std::string label;
    for (std::size_t i = first; i < last; ++i) label += (label.empty() ? "" : "/") + path[i]->name;
    if (w.instances) {  // the part node at that depth is one instance: "leg", "leg 2", ... (as split-label names)
      std::vector<const PartNetNode*>& seen = w.instancesOf[label];
      const auto at = std::find(seen.begin(), seen.end(), path[last - 1]);
      const std::size_t k = static_cast<std::size_t>(at - seen.begin());
      if (at == seen.end()) seen.push_back(path[last - 1]);
      if (k > 0) label += " " + std::to_string(k + 1);
    }
    std::string leafName;  // the whole path, root included, for messages
    for (const PartNetNode* n : path) leafName += (leafName.empty() ? "" : "/") + n->name;
    for (const std::string& obj : node.objs) {
      const auto [it, added] = w.owner.try_emplace(obj, leafName);
      if (!added)
        throw InvalidInput("piece " + obj + " is listed by two parts: '" + it->second + "' and '" + leafName + "'");
      w.out.push_back({w.objsFolder / (obj + ".obj"), label});
    }
  }
  path.pop_back();
}

fs::path hierarchyFileOf(const fs::path& folder) {
  std::error_code ec;
  for (const char* n : {"result_after_merging.json", "result.json"})
    if (fs::is_regular_file(folder / n, ec)) return folder / n;
  return {};
}

// Throws InvalidInput when `file` already exists inside the PartNet shape folder `folder`. A new file there is fine.
void requireOutsidePartNetShape(const fs::path& folder, const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return;
  const fs::path rel = fs::weakly_canonical(file, ec).lexically_relative(fs::weakly_canonical(folder, ec));
  if (!rel.empty() && *rel.begin() != "..")
    throw InvalidInput(file.string() + " is a file of the PartNet folder " + folder.string() +
                       ": write the imported shape elsewhere");
}

// The mesh and its labels, each written atomically.
void writeImportedShape(const PartNetShape& shape, const fs::path& mesh, const fs::path& labels) {
  writeMesh(mesh, shape.parts.mesh);
  writeLabels(labels, shape.parts.mesh, shape.parts.labels);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

PartNetNode parsePartNetHierarchy(std::string_view data, const std::string& fileName) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data.begin(), data.end());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(fileName + ": not a PartNet part tree (not JSON: " + e.what() + ")");
  }
  if (j.is_object() && j.contains("name")) return parseNode(j, fileName, "the root", 0);  // a bare root
  if (!j.is_array() || j.empty())
    throw InvalidInput(fileName + ": not a PartNet part tree (expected a list whose first entry is the root part)");
  return parseNode(j[0], fileName, "the root", 0);
}

std::vector<PartFile> partNetPartFiles(const PartNetNode& root, const fs::path& objsFolder, int level, bool instances) {
  if (level < 0)
    throw InvalidInput("the part level must be 0 (the finest parts) or more, not " + std::to_string(level));
  LeafWalk w;
  w.level = level;
  w.instances = instances;
  w.objsFolder = objsFolder;
  std::vector<const PartNetNode*> path;
  collectLeaves(root, path, w);
  return std::move(w.out);
}

bool isPartNetShapeFolder(const fs::path& folder) { return !hierarchyFileOf(folder).empty(); }

fs::path importedLabelsPath(const fs::path& mesh) { return fs::path(mesh).replace_extension(".json"); }

std::string partNetCategory(const fs::path& folder) {
  try {
    const std::optional<std::string> data = readFileIfPresent(folder / "meta.json");
    if (!data) return {};
    const nlohmann::json j = nlohmann::json::parse(*data);
    const auto c = j.find("model_cat");
    return c != j.end() && c->is_string() ? c->get<std::string>() : std::string();
  } catch (const std::exception&) {
    return {};
  }
}

PartNetShape importPartNetShape(const fs::path& folder, const PartNetOptions& options, const RunControl& control) {
  PartNetShape shape;
  shape.hierarchyFile = options.hierarchy.empty() ? hierarchyFileOf(folder) : options.hierarchy;
  if (shape.hierarchyFile.empty())
    throw IoError(folder.string(), "no PartNet part tree here (result_after_merging.json or result.json)");
  const PartNetNode root = parsePartNetHierarchy(readFileToString(shape.hierarchyFile), shape.hierarchyFile.string());
  std::error_code ec;
  const fs::path objs = fs::is_directory(folder / "objs", ec) || !fs::is_directory(folder / "obj", ec)
                            ? folder / "objs"
                            : folder / "obj";  // the release calls it objs/; some copies obj/
  const std::vector<PartFile> parts = partNetPartFiles(root, objs, options.level, options.instances);
  if (parts.empty()) throw InvalidInput(shape.hierarchyFile.string() + ": no part lists a piece (\"objs\")");
  for (const PartFile& p : parts)
    if (!fs::is_regular_file(p.path, ec))
      throw IoError(p.path.string(),
                    "missing: the part '" + p.label + "' of " + shape.hierarchyFile.string() + " lists it");
  shape.category = partNetCategory(folder);
  std::vector<std::string> used;
  for (const PartFile& p : parts) used.push_back(p.path.filename().string());
  std::sort(used.begin(), used.end());
  if (fs::is_directory(objs, ec))
    for (const auto& e : fs::directory_iterator(objs, ec)) {
      const std::string n = e.path().filename().string();
      if (lowerExtension(e.path()) == ".obj" && !std::binary_search(used.begin(), used.end(), n))
        shape.unusedObjs.push_back(n);
    }
  std::sort(shape.unusedObjs.begin(), shape.unusedObjs.end());
  const std::string name = (folder.filename().empty() ? folder.parent_path() : folder).filename().string();
  shape.parts = mergePartMeshes(parts, name, options.merge, control);
  return shape;
}

PartNetShape importPartNetShapeAs(const fs::path& folder, const fs::path& mesh, const fs::path& labels,
                                  const PartNetOptions& options, const RunControl& control) {
  meshFormatFromPath(mesh);  // an unknown extension fails before any work
  const fs::path labelsPath = labels.empty() ? importedLabelsPath(mesh) : labels;
  if (sameFile(labelsPath, mesh) || labelsPath.lexically_normal() == mesh.lexically_normal())
    throw InvalidInput("the labels file " + labelsPath.string() + " is the mesh itself: give the labels another file");
  for (const fs::path& out : {mesh, labelsPath}) {
    if (!options.hierarchy.empty() && sameFile(out, options.hierarchy))
      throw InvalidInput(out.string() + " is the part tree read: write the imported shape elsewhere");
    requireOutsidePartNetShape(folder, out);
  }
  PartNetShape shape = importPartNetShape(folder, options, control);
  writeImportedShape(shape, mesh, labelsPath);
  return shape;
}

PartNetFolderReport importPartNetFolder(const fs::path& dataFolder, const fs::path& out, const std::string& extension,
                                        const std::string& category, const PartNetOptions& options,
                                        const RunControl& control) {
  if (extension != ".ply" && extension != ".off" && extension != ".obj" && extension != ".glb")
    throw InvalidInput("import the meshes as .ply, .off, .obj or .glb, not '" + extension + "'");
  std::error_code ec;
  if (!fs::is_directory(dataFolder, ec)) throw IoError(dataFolder.string(), "is not a folder");
  if (sameFile(out, dataFolder))
    throw InvalidInput("the output folder " + out.string() + " is the PartNet folder: choose another one");
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(dataFolder, ec))
    if (e.is_directory(ec) && isPartNetShapeFolder(e.path()) && !sameFile(e.path(), out)) folders.push_back(e.path());
  if (ec) throw IoError(dataFolder.string(), "cannot list the folder: " + ec.message());
  std::sort(folders.begin(), folders.end());
  PartNetFolderReport report;
  bool created = false;
  for (std::size_t i = 0; i < folders.size(); ++i) {
    const RunControl one = control.sub(static_cast<double>(i) / folders.size(), (i + 1.0) / folders.size());
    one.throwIfCancelled();
    const std::string name = folders[i].filename().string();
    if (!category.empty() && lower(partNetCategory(folders[i])) != lower(category)) {
      ++report.otherCategory;
      continue;
    }
    PartNetShape shape;
    try {  // a problem of this shape skips it; one of the output (below) ends the run
      PartNetOptions o = options;
      o.hierarchy.clear();  // every folder its own tree
      shape = importPartNetShape(folders[i], o, one);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& err) {
      report.skipped.emplace_back(name, err.what());
      continue;
    }
    if (!created) {
      createOutputFolder(out);
      created = true;
    }
    PartNetFolderReport::Shape s{name,
                                 out / (name + extension),
                                 importedLabelsPath(out / (name + extension)),
                                 shape.parts.mesh.numFaces(),
                                 shape.parts.labels.names,
                                 shape.unusedObjs.size()};
    writeImportedShape(shape, s.mesh, s.labels);
    report.written.push_back(std::move(s));
  }
  return report;
}

}  // namespace partscope
