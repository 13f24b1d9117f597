#include "mesh/labels.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/export.h"
#include "mesh/mesh_io.h"
#include "mesh/text_scanner.h"
#include "mesh/vertex_labels.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_number.h"

namespace partscope {

namespace {
// 24 distinct colours (Kelly's + Tableau-like), chosen so neighbours in the list differ strongly.
constexpr Rgb kPalette[] = {{230, 25, 75},   {60, 180, 75},   {0, 130, 200},   {255, 225, 25},  {245, 130, 48},
                            {145, 30, 180},  {70, 240, 240},  {240, 50, 230},  {210, 245, 60},  {250, 190, 212},
                            {0, 128, 128},   {220, 190, 255}, {170, 110, 40},  {255, 250, 200}, {128, 0, 0},
                            {170, 255, 195}, {128, 128, 0},   {255, 215, 180}, {0, 0, 128},     {128, 128, 128},
                            {31, 119, 180},  {255, 127, 14},  {44, 160, 44},   {214, 39, 40}};
}  // namespace

Rgb defaultLabelColour(int id) {
  const int n = static_cast<int>(std::size(kPalette));
  return kPalette[((id % n) + n) % n];
}

std::vector<Rgb> faceColours(const Labeling& labels) {
  std::vector<Rgb> colours(labels.faceLabels.size(), Rgb{180, 180, 180});
  for (std::size_t f = 0; f < colours.size(); ++f)
    if (labels.faceLabels[f] >= 0) colours[f] = labels.colours[static_cast<std::size_t>(labels.faceLabels[f])];
  return colours;
}

std::string colourToHex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

Rgb colourFromHex(std::string_view hex) {
  if (hex.size() != 7 || hex[0] != '#') throw InvalidInput("colour '" + std::string(hex) + "' is not #rrggbb");
  Rgb c{};
  for (int i = 0; i < 3; ++i) {
    unsigned v = 0;
    for (int k = 0; k < 2; ++k) {
      const char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(hex[1 + 2 * i + k])));
      if (ch >= '0' && ch <= '9')
        v = v * 16 + static_cast<unsigned>(ch - '0');
      else if (ch >= 'a' && ch <= 'f')
        v = v * 16 + static_cast<unsigned>(ch - 'a' + 10);
      else
        throw InvalidInput("colour '" + std::string(hex) + "' is not #rrggbb");
    }
    c[i] = static_cast<std::uint8_t>(v);
  }
  return c;
}

int Labeling::findLabel(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

int Labeling::labelId(std::string_view name) {
  const int found = findLabel(name);
  if (found >= 0) return found;
  names.emplace_back(name);
  colours.push_back(defaultLabelColour(static_cast<int>(names.size()) - 1));
  return static_cast<int>(names.size()) - 1;
}

Labeling renameLabels(const Labeling& labels, const std::vector<std::pair<std::string, std::string>>& renames) {
  std::vector<std::string> newName = labels.names;
  std::vector<std::string> seen;
  for (const auto& [from, to] : renames) {
    if (std::find(seen.begin(), seen.end(), from) != seen.end())
      throw InvalidInput("label '" + from + "' is renamed twice");
    if (to.empty()) throw InvalidInput("label '" + from + "' cannot be renamed to an empty name");
    seen.push_back(from);
    for (std::size_t i = 0; i < labels.names.size(); ++i)
      if (labels.names[i] == from) newName[i] = to;
  }
  Labeling out;
  std::vector<int> map(labels.names.size(), kUnlabelled);
  for (std::size_t i = 0; i < labels.names.size(); ++i) {
    const int before = out.numLabels();
    map[i] = out.labelId(newName[i]);
    if (out.numLabels() > before && i < labels.colours.size()) out.colours.back() = labels.colours[i];
  }
  out.faceLabels = labels.faceLabels;
  for (int& f : out.faceLabels)
    if (f >= 0 && static_cast<std::size_t>(f) < map.size()) f = map[static_cast<std::size_t>(f)];
  return out;
}

Labeling Labeling::unlabelled(int numFaces) {
  Labeling l;
  l.faceLabels.assign(static_cast<std::size_t>(std::max(numFaces, 0)), kUnlabelled);
  return l;
}

LabelFormat labelFormatFromPath(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".seg") return LabelFormat::Seg;
  if (ext == ".txt") return LabelFormat::LabelsTxt;
  if (ext == ".json") return LabelFormat::Json;
  if (ext == ".ply") return LabelFormat::Ply;
  throw IoError(path.string(), "unknown label format '" + ext + "' (expected .seg, .txt, .json or .ply)");
}

void validateLabeling(const Labeling& labels, const Mesh& mesh) {
  if (labels.faceLabels.size() != static_cast<std::size_t>(mesh.numFaces()))
    throw InvalidInput("labels have " + std::to_string(labels.faceLabels.size()) + " faces but the mesh has " +
                       std::to_string(mesh.numFaces()));
  if (labels.colours.size() != labels.names.size())
    throw InvalidInput("labels have " + std::to_string(labels.names.size()) + " names but " +
                       std::to_string(labels.colours.size()) + " colours");
  for (std::size_t f = 0; f < labels.faceLabels.size(); ++f) {
    const int l = labels.faceLabels[f];
    if (l < kUnlabelled || l >= labels.numLabels())
      throw InvalidInput("face " + std::to_string(f) + " has label id " + std::to_string(l) + " but there are " +
                         std::to_string(labels.numLabels()) + " labels");
  }
}

namespace {

const char* const kVertexLabelHint =
    "; it has one label per vertex of the mesh: read it as vertex labels (partscope-cli vertex-labels, File > "
    "Load vertex labels)";

// For the error of a file that is a plain list of integer ids, one per vertex of the mesh: the hint above.
std::string vertexLabelHint(std::string_view data, const Mesh& mesh) {
  std::size_t count = 0;
  bool inToken = false;
  for (char c : data) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      inToken = false;
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '-') return {};
    if (!inToken) ++count;
    inToken = true;
  }
  return count == static_cast<std::size_t>(mesh.numVertices()) ? kVertexLabelHint : "";
}

}  // namespace

Labeling labelingFromPolygons(const Mesh& mesh, const std::vector<int>& polygonLabels,
                              const std::vector<std::string>& names, const std::string& fileName) {
  const auto m = static_cast<std::size_t>(mesh.numFaces());
  const auto p = static_cast<std::size_t>(mesh.numPolygons());
  if (polygonLabels.size() != p && polygonLabels.size() != m) {
    const std::string hint =
        polygonLabels.size() == static_cast<std::size_t>(mesh.numVertices()) ? kVertexLabelHint : "";
    throw IoError(fileName, "has " + std::to_string(polygonLabels.size()) + " labels but the mesh has " +
                                std::to_string(p) + " polygons (" + std::to_string(m) + " triangles)" + hint);
  }
  int maxId = -1;
  for (int l : polygonLabels) {
    if (l < kUnlabelled) throw IoError(fileName, "negative label id " + std::to_string(l));
    maxId = std::max(maxId, l);
  }
  if (maxId > 1000000) throw IoError(fileName, "label id " + std::to_string(maxId) + " is implausibly large");
  Labeling out;
  for (int i = 0; i <= maxId || i < static_cast<int>(names.size()); ++i) {
    out.names.push_back(i < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(i)] : std::to_string(i));
    out.colours.push_back(defaultLabelColour(i));
  }
  out.faceLabels.resize(m);
  const bool perPolygon = polygonLabels.size() == p;
  for (std::size_t f = 0; f < m; ++f)
    out.faceLabels[f] = polygonLabels[perPolygon ? static_cast<std::size_t>(mesh.faceToPolygon()[f]) : f];
  return out;
}

Labeling parseSegLabels(std::string_view data, const std::string& fileName, const Mesh& mesh) {
  TextScanner s(data, fileName);
  std::vector<int> values;
  values.reserve(static_cast<std::size_t>(mesh.numPolygons()));
  while (s.skipSpace()) {
    if (values.size() > static_cast<std::size_t>(std::max(mesh.numFaces(), mesh.numPolygons())))
      s.fail("more labels than the mesh has faces (" + std::to_string(mesh.numFaces()) + ")");
    const std::int64_t v = s.parseInt(s.rawToken(), "segment id");
    if (v < -1 || v > 1000000) s.fail("segment id " + std::to_string(v) + " out of range");
    values.push_back(static_cast<int>(v));
  }
  return labelingFromPolygons(mesh, values, {}, fileName);
}

Labeling parseLabelsTxt(std::string_view data, const std::string& fileName, const Mesh& mesh) {
  TextScanner s(data, fileName, '\0');
  const auto p = static_cast<std::int64_t>(mesh.numPolygons());
  std::vector<int> polygonLabels(static_cast<std::size_t>(p), kUnlabelled);
  std::vector<std::string> names;
  int current = -1;
  while (s.skipSpace()) {
    const std::size_t lineNo = s.line();
    const std::size_t lineStart = s.position();
    const std::string_view first = s.rawToken();
    const bool numeric = std::all_of(first.begin(), first.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+';
    });
    if (!numeric) {
      s.setPosition(lineStart);
      std::string name(s.restOfLine());
      if (std::find(names.begin(), names.end(), name) != names.end()) {
        current = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
      } else {
        names.push_back(name);
        current = static_cast<int>(names.size()) - 1;
      }
      continue;
    }
    if (current < 0) s.fail("face ids before the first label name" + vertexLabelHint(data, mesh));
    s.setPosition(lineStart);
    while (s.moreOnLine()) {
      const std::int64_t id = s.parseInt(s.rawToken(), "face id");
      if (id < 1 || id > p) s.fail("face id " + std::to_string(id) + " out of range 1.." + std::to_string(p));
      int& slot = polygonLabels[static_cast<std::size_t>(id - 1)];
      if (slot != kUnlabelled && slot != current)
        s.fail("face " + std::to_string(id) + " is listed under both '" + names[static_cast<std::size_t>(slot)] +
               "' and '" + names[static_cast<std::size_t>(current)] + "'");
      slot = current;
    }
    (void)lineNo;
  }
  return labelingFromPolygons(mesh, polygonLabels, names, fileName);
}

Labeling parseLabelJson(std::string_view data, const std::string& fileName, const Mesh& mesh) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data.begin(), data.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(fileName, std::string("invalid JSON: ") + e.what(), -1, static_cast<std::int64_t>(e.byte));
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range: a number that overflows a double
    throw IoError(fileName, std::string("invalid JSON: ") + e.what());
  }
  return labelingFromJson(j, fileName, mesh);
}

Labeling labelingFromJson(const nlohmann::json& j, const std::string& fileName, const Mesh& mesh) {
  try {
    if (!j.is_object() || j.value("format", std::string()) != "partscope-labels")
      throw IoError(fileName, "not a PartScope label file (missing \"format\": \"partscope-labels\")");
    const int version = jsonInt(j.at("version"), "\"version\"");
    if (version != 1)
      throw IoError(fileName, "label file version " + std::to_string(version) + " is newer than this PartScope (1)");
    Labeling out;
    for (const auto& l : j.at("labels")) {
      const int id = jsonInt(l.at("id"), "a label \"id\"");
      if (id != out.numLabels())
        throw IoError(fileName, "label ids must be 0, 1, 2, ... in order; found " + std::to_string(id));
      out.names.push_back(l.at("name").get<std::string>());
      out.colours.push_back(l.contains("colour") ? colourFromHex(l.at("colour").get<std::string>())
                                                 : defaultLabelColour(id));
    }
    // Labels per face, or per vertex (vertex_labels.h: the file says which it holds).
    const bool perVertex = !j.contains("face_labels") && j.contains("vertex_labels");
    const char* key = perVertex ? "vertex_labels" : "face_labels";
    const char* element = perVertex ? "vertex" : "face";
    const std::size_t count = static_cast<std::size_t>(perVertex ? mesh.numVertices() : mesh.numFaces());
    const auto& ids = j.at(key);
    if (!ids.is_array()) throw IoError(fileName, std::string("\"") + key + "\" must be an array");
    if (ids.size() != count)
      throw IoError(fileName, "has " + std::to_string(ids.size()) + " " + element + " labels but the mesh has " +
                                  std::to_string(count) + (perVertex ? " vertices" : " faces"));
    std::vector<int> values;
    values.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      int l = 0;
      if (!jsonToInt(ids[i], l) || l < kUnlabelled || l >= out.numLabels())
        throw IoError(fileName, std::string(element) + " " + std::to_string(i) + " has label id " + jsonShown(ids[i]) +
                                    " (there are " + std::to_string(out.numLabels()) + " labels)");
      values.push_back(l);
    }
    out.faceLabels = perVertex ? faceLabelsFromVertexLabels(mesh, values) : std::move(values);
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fileName, std::string("malformed label file: ") + e.what());
  } catch (const InvalidInput& e) {
    throw IoError(fileName, e.what());
  }
}

Labeling readLabels(const std::filesystem::path& path, const Mesh& mesh) {
  const LabelFormat format = labelFormatFromPath(path);
  if (format == LabelFormat::Ply) {
    MeshFile file = readMeshFile(path);
    if (file.mesh.numFaces() != mesh.numFaces())
      throw IoError(path.string(), "has " + std::to_string(file.mesh.numFaces()) + " faces but the mesh has " +
                                       std::to_string(mesh.numFaces()));
    if (file.polygonLabels.empty()) throw IoError(path.string(), "has no per-face 'label' property");
    return labelingFromPolygons(file.mesh, file.polygonLabels, file.labelNames, path.string());
  }
  const std::string data = readFileToString(path);
  switch (format) {
    case LabelFormat::Seg:
      return parseSegLabels(data, path.string(), mesh);
    case LabelFormat::LabelsTxt:
      return parseLabelsTxt(data, path.string(), mesh);
    case LabelFormat::Json:
      return parseLabelJson(data, path.string(), mesh);
    case LabelFormat::Ply:
      break;
  }
  throw IoError(path.string(), "unsupported label format");
}

std::string labelsToSeg(const Labeling& labels) {
  std::string out;
  out.reserve(labels.faceLabels.size() * 3);
  for (int l : labels.faceLabels) {
    out += std::to_string(l);
    out += '\n';
  }
  return out;
}

std::string labelsToTxt(const Labeling& labels) {
  std::vector<std::vector<int>> faces(static_cast<std::size_t>(labels.numLabels()));
  for (std::size_t f = 0; f < labels.faceLabels.size(); ++f)
    if (labels.faceLabels[f] >= 0)
      faces[static_cast<std::size_t>(labels.faceLabels[f])].push_back(static_cast<int>(f) + 1);
  std::string out;
  for (std::size_t l = 0; l < faces.size(); ++l) {
    if (faces[l].empty()) continue;
    out += labels.names[l] + "\n";
    for (std::size_t i = 0; i < faces[l].size(); ++i) {
      if (i) out += ' ';
      out += std::to_string(faces[l][i]);
    }
    out += '\n';
  }
  return out;
}

namespace {

// The fields of a PartScope label file but its per-face (or per-vertex) ids.
nlohmann::json labelFileJson(const Labeling& labels, const Mesh& mesh) {
  nlohmann::json j;
  j["format"] = "partscope-labels";
  j["version"] = 1;
  j["mesh"] = mesh.name();
  j["faces"] = mesh.numFaces();
  j["labels"] = nlohmann::json::array();
  for (int i = 0; i < labels.numLabels(); ++i)
    j["labels"].push_back({{"id", i},
                           {"name", labels.names[static_cast<std::size_t>(i)]},
                           {"colour", colourToHex(labels.colours[static_cast<std::size_t>(i)])}});
  return j;
}

}  // namespace

std::string labelsToJson(const Labeling& labels, const Mesh& mesh) {
  nlohmann::json j = labelFileJson(labels, mesh);
  j["face_labels"] = labels.faceLabels;
  return j.dump() + "\n";
}

std::string vertexLabelsToJson(const Labeling& labels, const Mesh& mesh, const std::vector<int>& vertexLabels) {
  nlohmann::json j = labelFileJson(labels, mesh);
  j["vertices"] = mesh.numVertices();
  j["vertex_labels"] = vertexLabels;
  return j.dump() + "\n";
}

void writeLabels(const std::filesystem::path& path, const Mesh& mesh, const Labeling& labels) {
  validateLabeling(labels, mesh);
  switch (labelFormatFromPath(path)) {
    case LabelFormat::Seg:
      writeTextFileAtomically(path, labelsToSeg(labels));
      return;
    case LabelFormat::LabelsTxt:
      if (static_cast<std::size_t>(mesh.numFaces()) != static_cast<std::size_t>(mesh.numPolygons()))
        throw IoError(path.string(),
                      "_labels.txt lists file faces; this mesh has polygons, write .json or .seg instead");
      writeTextFileAtomically(path, labelsToTxt(labels));
      return;
    case LabelFormat::Json:
      writeTextFileAtomically(path, labelsToJson(labels, mesh));
      return;
    case LabelFormat::Ply: {
      MeshWriteOptions o;
      o.format = MeshFormat::Ply;
      o.faceLabels = &labels.faceLabels;
      const std::vector<Rgb> colours = faceColours(labels);
      o.faceColours = &colours;
      writeMesh(path, mesh, o);
      return;
    }
  }
}

LabelStatistics computeLabelStatistics(const Mesh& mesh, const Labeling& labels, bool countPieces) {
  validateLabeling(labels, mesh);
  LabelStatistics st;
  st.labels.resize(static_cast<std::size_t>(labels.numLabels()));
  for (int i = 0; i < labels.numLabels(); ++i)
    st.labels[static_cast<std::size_t>(i)].name = labels.names[static_cast<std::size_t>(i)];
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const int l = labels.faceLabels[static_cast<std::size_t>(f)];
    if (l < 0) {
      ++st.unlabelledFaces;
      st.unlabelledArea += mesh.faceAreas()[f];
    } else {
      ++st.labels[static_cast<std::size_t>(l)].faces;
      st.labels[static_cast<std::size_t>(l)].area += mesh.faceAreas()[f];
    }
  }
  if (!countPieces) return st;
  int n = 0;
  const std::vector<int> seg = labelSegments(mesh, labels.faceLabels, &n);
  std::vector<char> counted(static_cast<std::size_t>(n), 0);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    if (counted[seg[f]]) continue;
    counted[seg[f]] = 1;
    const int l = labels.faceLabels[static_cast<std::size_t>(f)];
    ++(l < 0 ? st.unlabelledPieces : st.labels[static_cast<std::size_t>(l)].pieces);
  }
  return st;
}

}  // namespace partscope
