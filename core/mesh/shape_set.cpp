#include "mesh/shape_set.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>

#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {
namespace fs = std::filesystem;

int ShapeSet::numLoaded() const {
  return static_cast<int>(std::count_if(shapes.begin(), shapes.end(), [](const ShapeEntry& s) { return s.loaded; }));
}

namespace {
// The first `bytes` bytes of a file (fewer when it is shorter; empty when it cannot be read).
std::string readFileStart(const fs::path& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string data(bytes, '\0');
  in.read(data.data(), static_cast<std::streamsize>(bytes));
  data.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return data;
}

// The colour a label new to the vocabulary gets: the file's, unless an earlier label of the vocabulary
// has it (files without stored colours give every label the default colour of its id in that file,
// so "engine", id 2 in one file, would share "stabilizer"'s colour, id 2 in the first). Then the
// first palette colour no label has yet (or the file's, when all are taken). colours.back() is the
// new label's own slot and does not count.
Rgb distinctColour(const std::vector<Rgb>& colours, const Rgb& wanted) {
  const auto earlier = [&](const Rgb& c) {
    return std::find(colours.begin(), colours.end() - 1, c) != colours.end() - 1;
  };
  if (!earlier(wanted)) return wanted;
  for (int id = 0; id < 24; ++id)
    if (!earlier(defaultLabelColour(id))) return defaultLabelColour(id);
  return wanted;
}
}  // namespace

std::optional<fs::path> findLabelFile(const fs::path& meshPath) {
  const fs::path dir = meshPath.parent_path();
  const std::string stem = meshPath.stem().string();
  for (const std::string& candidate : {stem + ".json", stem + "_labels.txt", stem + ".seg", stem + ".labels.json"}) {
    std::error_code ec;
    const fs::path p = dir / candidate;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return std::nullopt;
}

std::vector<fs::path> listMeshFiles(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IoError(folder.string(), "is not a folder");
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = lowerExtension(e.path());
    if (ext == ".off" || ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".gltf" || ext == ".glb") {
      // A .ply with per-face labels next to a mesh of the same stem is that mesh's label file, not a
      // shape. A .ply without labels is a mesh: it is listed, and sameStemProblems reports the clash.
      if (ext == ".ply") {
        bool beside = false;
        for (const char* other : {".off", ".obj", ".stl", ".gltf", ".glb"}) {
          fs::path p = e.path();
          p.replace_extension(other);
          if (fs::exists(p, ec)) beside = true;
        }
        if (beside && plyHeaderHasFaceLabels(readFileStart(e.path(), 64 * 1024))) continue;
      }
      out.push_back(e.path());
    }
  }
  if (ec) throw IoError(folder.string(), "cannot list folder: " + ec.message());
  // Natural order: numeric stems sort by value (1, 2, 10), others by name.
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) {
    const std::string sa = a.stem().string(), sb = b.stem().string();
    const bool na = !sa.empty() && std::all_of(sa.begin(), sa.end(), ::isdigit);
    const bool nb = !sb.empty() && std::all_of(sb.begin(), sb.end(), ::isdigit);
    if (na && nb && sa.size() != sb.size()) return sa.size() < sb.size();
    return a.filename() < b.filename();
  });
  return out;
}

void requireOutputOutsideFolder(const fs::path& folder, const fs::path& out, const std::string& what) {
  if (sameFile(out, folder))
    throw InvalidInput(what + ": the output folder " + out.string() +
                       " is the input folder; the label files next to the meshes would be overwritten");
}

void requireOutputOutsideInputs(const fs::path& folder, const fs::path& labelsFolder, const fs::path& out,
                                const std::string& what) {
  std::error_code ec;
  if (!labelsFolder.empty() && !fs::is_directory(labelsFolder, ec))
    throw IoError(labelsFolder.string(), "is not a folder");
  requireOutputOutsideFolder(folder, out, what);
  if (!labelsFolder.empty() && sameFile(out, labelsFolder))
    throw InvalidInput(what + ": the output folder is the labels folder " + labelsFolder.string() +
                       ": choose another one (the label files stay as they are)");
}

std::vector<std::pair<std::string, std::string>> rewriteLabelledFolder(
    const fs::path& folder, const fs::path& labelsFolder, const fs::path& out, const std::string& what,
    const std::string& stage, const std::function<Labeling(const ShapeEntry&)>& rewrite, const RunControl& control) {
  return writeLabelledFolder(
      folder, labelsFolder, out, what, stage,
      [&](const ShapeEntry& e) { writeLabels(out / (e.name + ".json"), e.mesh, rewrite(e)); }, control);
}

std::vector<std::pair<std::string, std::string>> writeLabelledFolder(
    const fs::path& folder, const fs::path& labelsFolder, const fs::path& out, const std::string& what,
    const std::string& stage, const std::function<void(const ShapeEntry&)>& write, const RunControl& control) {
  requireOutputOutsideInputs(folder, labelsFolder, out, what);
  const LabelledShapes in = loadLabelledShapes(folder, labelsFolder, control.sub(0.0, 0.5));
  if (in.set.shapes.empty()) return in.unusable;
  createOutputFolder(out);
  const RunControl writing = control.sub(0.5, 1.0);
  for (std::size_t i = 0; i < in.set.shapes.size(); ++i) {
    const ShapeEntry& e = in.set.shapes[i];
    writing.checkpoint(i, in.set.shapes.size(), stage);
    write(e);
  }
  return in.unusable;
}

std::vector<std::string> sameStemProblems(const std::vector<fs::path>& files) {
  std::map<fs::path, std::vector<std::size_t>> byStem;  // stem -> the files of that stem, in the folder's order
  for (std::size_t i = 0; i < files.size(); ++i) byStem[files[i].stem()].push_back(i);
  std::vector<std::string> problems(files.size());
  for (const auto& [stem, named] : byStem) {
    if (named.size() < 2) continue;
    std::string list;
    for (std::size_t k = 0; k < named.size(); ++k)
      list += (k == 0 ? "" : k + 1 == named.size() ? " and " : ", ") + files[named[k]].filename().string();
    const bool two = named.size() == 2;
    const std::string problem = list + " have the same name: they would share their label file and outputs, so " +
                                (two ? "neither" : "none") + " is used; rename " + (two ? "one" : "all but one");
    for (std::size_t i : named) problems[i] = problem;
  }
  return problems;
}

ShapeSet loadShapeSet(const fs::path& folder, const ShapeSetOptions& options, const RunControl& control) {
  ShapeSet set;
  set.folder = folder;
  const auto files = listMeshFiles(folder);
  auto labelFileOf = [&](const fs::path& mesh) {
    return options.labelsFolder.empty() ? findLabelFile(mesh) : findLabelFile(options.labelsFolder / mesh.filename());
  };
  const std::string missingLabels = options.labelsFolder.empty()
                                        ? "no label file found next to it"
                                        : "no label file for it in " + options.labelsFolder.string();
  Labeling vocabulary;
  std::vector<std::string> clashes = sameStemProblems(files);
  for (std::size_t i = 0; i < files.size(); ++i) {
    control.checkpoint(i, files.size(), "loading shapes");
    ShapeEntry e;
    e.name = files[i].stem().string();
    e.meshPath = files[i];
    if (!clashes[i].empty()) {
      e.error = std::move(clashes[i]);
      set.shapes.push_back(std::move(e));
      continue;
    }
    if (options.loadLabels && options.onlyLabelled) {
      e.labelPath = labelFileOf(files[i]);
      if (!e.labelPath) {
        e.error = missingLabels;
        set.shapes.push_back(std::move(e));
        continue;
      }
    }
    try {
      e.mesh = readMesh(files[i]);
      if (options.loadLabels) {
        if (!options.onlyLabelled) e.labelPath = labelFileOf(files[i]);
        std::optional<Labeling> read;
        if (e.labelPath) {
          if (options.badLabelsSkipShape) {
            read = readLabels(*e.labelPath, e.mesh);
          } else {
            try {
              read = readLabels(*e.labelPath, e.mesh);
            } catch (const Error& err) {
              e.labelError = err.what();
            }
          }
        }
        if (read) {
          Labeling l = std::move(*read);
          if (options.remapToVocabulary) {
            std::vector<int> map(static_cast<std::size_t>(l.numLabels()));
            for (int k = 0; k < l.numLabels(); ++k) {
              const std::size_t before = vocabulary.names.size();
              map[static_cast<std::size_t>(k)] = vocabulary.labelId(l.names[static_cast<std::size_t>(k)]);
              if (vocabulary.names.size() > before && l.colours.size() > static_cast<std::size_t>(k))
                vocabulary.colours.back() = distinctColour(vocabulary.colours, l.colours[static_cast<std::size_t>(k)]);
            }
            for (int& f : l.faceLabels)
              if (f >= 0) f = map[static_cast<std::size_t>(f)];
            l.names = vocabulary.names;
            l.colours = vocabulary.colours;
          }
          e.labels = std::move(l);
        }
      }
      e.loaded = true;
    } catch (const Error& err) {
      e.loaded = false;
      e.error = err.what();
      e.mesh = Mesh();
      e.labels.reset();
    }
    set.shapes.push_back(std::move(e));
  }
  // Later shapes may have added labels: give every labelling the full vocabulary.
  if (options.remapToVocabulary)
    for (auto& s : set.shapes)
      if (s.labels) {
        s.labels->names = vocabulary.names;
        s.labels->colours = vocabulary.colours;
      }
  set.vocabulary = vocabulary.names;
  set.vocabularyColours = vocabulary.colours;
  control.checkpoint(files.size(), files.size(), "loading shapes");
  return set;
}

LabelledShapes loadLabelledShapes(const fs::path& folder, const fs::path& labelsFolder, const RunControl& control) {
  ShapeSetOptions o;
  o.labelsFolder = labelsFolder;
  o.onlyLabelled = true;
  o.remapToVocabulary = false;  // each file keeps its own labels
  LabelledShapes out;
  out.set = loadShapeSet(folder, o, control);
  std::vector<ShapeEntry> loaded;
  for (ShapeEntry& e : out.set.shapes) {
    if (e.loaded) {
      loaded.push_back(std::move(e));
      continue;
    }
    // A name clash is reported before the label file is looked for, so look for it here.
    const fs::path where = labelsFolder.empty() ? e.meshPath : labelsFolder / e.meshPath.filename();
    if (e.labelPath || findLabelFile(where)) out.unusable.emplace_back(e.name, e.error);
  }
  out.set.shapes = std::move(loaded);
  return out;
}

}  // namespace partscope
