#include "eval/result_folder.h"

#include <algorithm>

#include "eval/label_comparison.h"
#include "eval/labeling_accuracy.h"
#include "eval/segmentation_metrics.h"
#include "util/errors.h"

namespace partscope {

ResultFolderScores scoreResultFolder(const ShapeSet& truth, const std::filesystem::path& resultDir,
                                     ResultMatching matching) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(resultDir, ec)) throw IoError(resultDir.string(), "is not a folder");
  ResultFolderScores out;
  out.matching = matching;
  std::vector<std::size_t> evaluated;  // indices into truth.shapes / out.shapes
  for (const ShapeEntry& e : truth.shapes) {
    ResultShapeScore row;
    row.name = e.name;
    if (!e.loaded || !e.labels) {
      row.problem = !e.loaded ? "skipped: " + e.error : "skipped: no ground-truth label file";
      out.shapes.push_back(std::move(row));
      continue;
    }
    row.evaluated = true;
    row.result = Labeling::unlabelled(e.mesh.numFaces());  // no result: every face wrong
    if (const auto file = findLabelFile(resultDir / e.meshPath.filename())) {
      row.resultFile = file->string();
      try {
        row.result = readLabels(*file, e.mesh);
      } catch (const Error& err) {
        row.problem = std::string("scored 0: ") + err.what();
      }
    } else {
      row.problem = "scored 0: no result file for this shape in " + resultDir.string();
    }
    if (matching == ResultMatching::Set) {
      Labeling& r = row.result;
      for (const std::string& n : r.names) out.resultVocabulary.labelId(n);  // in the file's order
      for (int& l : r.faceLabels)
        if (l >= 0) l = out.resultVocabulary.labelId(r.names[static_cast<std::size_t>(l)]);
    }
    evaluated.push_back(out.shapes.size());
    out.shapes.push_back(std::move(row));
  }
  if (evaluated.empty()) throw InvalidInput("no shape of " + truth.folder.string() + " has a mesh and ground truth");
  // Every result of the set refers to the merged vocabulary (names and colours of the first file).
  if (matching == ResultMatching::Set)
    for (std::size_t k : evaluated) {
      out.shapes[k].result.names = out.resultVocabulary.names;
      out.shapes[k].result.colours = out.resultVocabulary.colours;
    }
  std::vector<double> scores, ious;
  std::size_t t = 0;
  const int numParts = static_cast<int>(truth.vocabulary.size());
  auto truthOf = [&](std::size_t k) -> const ShapeEntry& { return truth.shapes[k]; };
  if (matching == ResultMatching::Set) {
    std::vector<LabeledShapeView> views;
    for (std::size_t k : evaluated)
      views.push_back({&truthOf(k).mesh.faceAreas(), &out.shapes[k].result.faceLabels, &truthOf(k).labels->faceLabels});
    const SetAccuracyResult acc =
        setLabelingAccuracy(views, out.resultVocabulary.numLabels(), static_cast<int>(truth.vocabulary.size()));
    scores = acc.perShape;
    out.foundToTruth = acc.foundToTruth;
    for (const LabeledShapeView& v : views)
      ious.push_back(numParts == 0 ? 0.0 : meanPartIou(*v.faceAreas, *v.found, *v.truth, numParts, out.foundToTruth));
  } else {
    for (std::size_t k : evaluated) {
      Labeling reference = *truthOf(k).labels;  // ids in the set's vocabulary
      reference.names = truth.vocabulary;
      reference.colours = truth.vocabularyColours;
      const LabelComparisonResult c =
          compareLabelings(truthOf(k).mesh, out.shapes[k].result, reference,
                           {matching == ResultMatching::Names ? LabelMatching::ByName : LabelMatching::Best});
      scores.push_back(c.agreement);
      ious.push_back(c.meanIou);
    }
  }
  double sum = 0.0, iouSum = 0.0;
  for (std::size_t k : evaluated) {
    out.shapes[k].meanIou = ious[t];
    out.shapes[k].accuracy = scores[t++];
    sum += out.shapes[k].accuracy;
    iouSum += out.shapes[k].meanIou;
  }
  out.evaluated = static_cast<int>(evaluated.size());
  out.mean = sum / static_cast<double>(evaluated.size());
  out.meanIou = iouSum / static_cast<double>(evaluated.size());
  return out;
}

ResultsInTruthLabels resultsInTruthLabels(const ShapeSet& truth, const ResultFolderScores& scores) {
  if (scores.matching != ResultMatching::Set ||
      scores.foundToTruth.size() != static_cast<std::size_t>(scores.resultVocabulary.numLabels()) ||
      scores.shapes.size() != truth.shapes.size())
    throw InvalidInput("resultsInTruthLabels: scores of a set-mode scoring of this set required");
  ResultsInTruthLabels out;
  out.names = truth.vocabulary;
  out.colours = truth.vocabularyColours;
  out.colours.resize(out.names.size(), Rgb{128, 128, 128});
  std::vector<int> map(scores.foundToTruth.size());
  for (std::size_t k = 0; k < map.size(); ++k) {
    map[k] = scores.foundToTruth[k];
    if (map[k] < 0) {
      map[k] = static_cast<int>(out.names.size());
      out.names.push_back(scores.resultVocabulary.names[k] + " (unmatched)");
      out.colours.push_back(defaultLabelColour(map[k]));
    }
  }
  for (const ResultShapeScore& s : scores.shapes) {
    if (!s.evaluated) {
      out.labels.emplace_back();
      continue;
    }
    Labeling l = s.result;
    for (int& f : l.faceLabels)
      if (f >= 0) f = map[static_cast<std::size_t>(f)];
    l.names = out.names;
    l.colours = out.colours;
    out.labels.push_back(std::move(l));
  }
  return out;
}

RenameResultFolderReport renameResultFolder(const std::filesystem::path& shapesDir,
                                            const std::filesystem::path& resultDir,
                                            const std::vector<std::pair<std::string, std::string>>& renames,
                                            const std::filesystem::path& outDir, const RunControl& control) {
  if (resultDir.empty()) throw InvalidInput("rename-labels: no result folder given");
  RenameResultFolderReport report;
  std::vector<std::string> used;
  report.skipped = rewriteLabelledFolder(
      shapesDir, resultDir, outDir, "rename-labels", "writing renamed labels",
      [&](const ShapeEntry& e) {
        for (const std::string& n : e.labels->names) used.push_back(n);
        Labeling renamed = renameLabels(*e.labels, renames);
        report.written.push_back({*e.labelPath, outDir / (e.name + ".json")});
        return renamed;
      },
      control);
  for (const auto& [from, to] : renames)
    if (std::find(used.begin(), used.end(), from) == used.end()) report.unusedNames.push_back(from);
  return report;
}

}  // namespace partscope
