#include "methods/supervised/train_folders.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "eval/correspondence_accuracy.h"
#include "mesh/mesh_io.h"
#include "mesh/shape_set.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

FolderTrainingResult trainFromFolders(const std::vector<std::filesystem::path>& folders,
                                      const FolderTrainingOptions& options, const RunControl& control) {
  if (folders.empty()) throw InvalidInput("train: no folder given");
  const auto t0 = Clock::now();
  FolderTrainingResult out;
  // Every folder's shapes, labels remapped by name into one vocabulary.
  std::vector<std::string> vocab;
  std::vector<ShapeEntry> shapes;
  std::vector<Labeling> labels;
  std::string folderList;
  for (const auto& dir : folders) {
    folderList += (folderList.empty() ? "" : ", ") + dir.string();
    ShapeSetOptions so;
    so.onlyLabelled = true;  // unlabelled meshes are not training data: do not read them
    ShapeSet set = loadShapeSet(dir, so);
    for (ShapeEntry& e : set.shapes) {
      if (std::any_of(options.exclude.begin(), options.exclude.end(),
                      [&](const std::filesystem::path& x) { return sameFile(x, e.meshPath); })) {
        out.skipped.push_back(e.meshPath.string() + ": left out");
        continue;
      }
      if (!e.loaded) {  // unreadable, or no label file (onlyLabelled)
        out.skipped.push_back(e.meshPath.string() + ": " + e.error);
        continue;
      }
      Labeling l = *e.labels;
      for (int& id : l.faceLabels) {
        if (id < 0) continue;
        const std::string& name = set.vocabulary[static_cast<std::size_t>(id)];
        auto it = std::find(vocab.begin(), vocab.end(), name);
        if (it == vocab.end()) {
          vocab.push_back(name);
          it = vocab.end() - 1;
        }
        id = static_cast<int>(it - vocab.begin());
      }
      labels.push_back(std::move(l));
      shapes.push_back(std::move(e));
    }
  }
  for (Labeling& l : labels) {  // the ids now index the merged vocabulary: so must the names
    l.names = vocab;
    l.colours.clear();
    for (std::size_t k = 0; k < vocab.size(); ++k) l.colours.push_back(defaultLabelColour(static_cast<int>(k)));
  }
  if (shapes.empty()) {
    std::string why;
    for (const auto& k : out.skipped) why += "; skipped " + k;
    throw InvalidInput("train: no labelled shape could be loaded from " + folderList +
                       " (a shape needs a label file next to its mesh" + why + ")");
  }
  control.throwIfCancelled();
  // Thesis protocol inside the training set: 3/4 learn the classifiers, 1/4 choose the weights.
  std::vector<int> order(shapes.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(options.train.seed);
  std::shuffle(order.begin(), order.end(), rng);
  const bool grid = options.gridSearch && shapes.size() >= 4;
  const std::size_t nLearn = grid ? std::max<std::size_t>(2, (3 * shapes.size() + 2) / 4) : shapes.size();
  const SupervisedTrainOptions& o = options.train;
  std::vector<FaceDescriptors> desc(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i)
    desc[i] = computeFaceDescriptors(shapes[i].mesh, o.descriptors,
                                     control.sub(0.5 * i / shapes.size(), 0.5 * (i + 1) / shapes.size()));
  out.descriptorSeconds = since(t0);
  for (const auto& d : desc)
    for (int b = 0; b < kNumDescriptorBlocks; ++b) out.blockSeconds[b] += d.seconds[b];
  out.blockSize = desc.front().blockSize;
  std::vector<TrainingShape> ts;
  std::vector<FaceDescriptors> tdesc;
  for (std::size_t k = 0; k < nLearn; ++k) {
    ts.push_back({shapes[order[k]].name, &shapes[order[k]].mesh, &labels[order[k]]});
    tdesc.push_back(desc[order[k]]);
  }
  out.trained = trainSupervised(ts, vocab, o, std::move(tdesc), control.sub(0.5, 0.85));
  out.shapes = static_cast<int>(shapes.size());
  out.learnShapes = static_cast<int>(nLearn);
  if (grid) {
    const auto tg = Clock::now();
    SupervisedModel& model = out.trained.model;
    std::vector<Labeling> truths;
    truths.reserve(shapes.size());  // ValidationShape keeps pointers into it
    std::vector<ValidationShape> vs;
    for (std::size_t k = nLearn; k < shapes.size(); ++k) {
      truths.push_back(modelLabeling(model, labelsInModelIds(model, labels[order[k]])));
      vs.push_back({&shapes[order[k]].mesh, &truths.back(), desc[order[k]]});
    }
    out.grid = gridSearchWeights(model, vs, options.grid, control.sub(0.85, 1.0));
    model.weights = out.grid->best;
    out.gridShapes = static_cast<int>(vs.size());
    out.gridSeconds = since(tg);
  }
  out.totalSeconds = since(t0);
  return out;
}

std::vector<int> labelsInModelIds(const SupervisedModel& model, const Labeling& labels) {
  std::vector<int> out(labels.faceLabels.size(), kUnlabelled);
  for (std::size_t f = 0; f < out.size(); ++f) {
    const int id = labels.faceLabels[f];
    if (id < 0 || id >= labels.numLabels()) continue;
    const auto it = std::find(model.labels.begin(), model.labels.end(), labels.names[static_cast<std::size_t>(id)]);
    out[f] = it == model.labels.end() ? kUnlabelled : static_cast<int>(it - model.labels.begin());
  }
  return out;
}

FolderLabelingResult labelFolder(const SupervisedModel& model, const std::filesystem::path& folder,
                                 const std::filesystem::path& outDir, const std::filesystem::path& descriptorCache,
                                 const RunControl& control) {
  namespace fs = std::filesystem;
  const auto t0 = Clock::now();
  requireOutputOutsideFolder(folder, outDir, "label folder");
  const std::vector<fs::path> meshes = listMeshFiles(folder);  // IoError: not a folder
  createOutputFolder(outDir);
  FolderLabelingResult out;
  double sum = 0.0;
  const std::vector<std::string> clashes = sameStemProblems(meshes);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    control.throwIfCancelled();
    FolderLabelingShape s;
    s.meshPath = meshes[i];
    s.name = meshes[i].stem().string();
    if (!clashes[i].empty()) {
      s.status = "skipped: " + clashes[i];
      out.shapes.push_back(std::move(s));
      continue;
    }
    try {
      const Mesh mesh = readMesh(meshes[i]);
      s.faces = mesh.numFaces();
      const std::vector<int> labels =
          labelMeshWithModel(model, mesh, descriptorCache,
                             control.sub(static_cast<double>(i) / meshes.size(), (i + 1.0) / meshes.size()))
              .labels;
      const fs::path file = outDir / (s.name + ".json");
      writeLabels(file, mesh, modelLabeling(model, labels));
      s.output = file;
      ++out.labelled;
      if ((s.truthPath = findLabelFile(meshes[i]))) {
        try {  // a bad label file beside the mesh is reported; the labels written stand
          const Labeling truth = readLabels(*s.truthPath, mesh);
          if (std::none_of(truth.faceLabels.begin(), truth.faceLabels.end(), [](int l) { return l >= 0; })) {
            s.truthProblem = s.truthPath->string() + ": no face is labelled";
          } else {
            s.accuracy = supervisedLabelingAccuracy(mesh, labels, labelsInModelIds(model, truth));
            sum += *s.accuracy;
            ++out.scored;
          }
        } catch (const std::exception& e) {
          s.truthProblem = e.what();
        }
      }
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      s.status = std::string("skipped: ") + e.what();
    }
    out.shapes.push_back(std::move(s));
  }
  if (out.scored > 0) out.meanAccuracy = sum / out.scored;
  out.seconds = since(t0);
  return out;
}

}  // namespace partscope
