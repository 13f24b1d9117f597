#pragma once
// Scoring a method's output folder against a labelled set: each shape's result is found by name in
// the folder (<name>.json, <name>_labels.txt, <name>.seg, as findLabelFile), and scored with eq. 4.12
// (area-weighted) under one matching of labels for the whole set (the thesis's protocol), one per
// shape, or by name. Used by `partscope-cli eval labels` and the app's set overview.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mesh/labels.h"
#include "mesh/shape_set.h"
#include "util/run_control.h"

namespace partscope {

enum class ResultMatching {
  Set,    // one best one-to-one matching of the results' labels (merged by name) to the truth's, for the set
  Shape,  // the best matching for each shape on its own
  Names,  // a result label matches the truth label of the same name
};

struct ResultShapeScore {
  std::string name;
  std::string resultFile;  // the file read; empty when there is none
  std::string problem;     // why it scores 0 (no or an unreadable result), or why it was not evaluated
  bool evaluated = false;  // the shape has a mesh and ground truth
  double accuracy = 0.0;   // eq. 4.12 in [0, 1] when evaluated
  double meanIou = 0.0;    // the mean part IoU under the same matching, over the set's vocabulary (meanPartIou)
  // The result as read (every face unlabelled when there is none); in Set mode its ids refer to
  // ResultFolderScores::resultVocabulary. Empty when !evaluated.
  Labeling result;
};

struct ResultFolderScores {
  ResultMatching matching = ResultMatching::Set;
  std::vector<ResultShapeScore> shapes;  // one per shape of the truth set, in its order
  int evaluated = 0;
  double mean = 0.0;              // mean accuracy over the evaluated shapes
  double meanIou = 0.0;           // mean of the shapes' mean IoU (the "instance mIoU" of ShapeNet part)
  Labeling resultVocabulary;      // Set mode: the result files' label names merged in order of appearance
  std::vector<int> foundToTruth;  // Set mode: result vocabulary id -> truth vocabulary id, or -1
};

// truth: loaded with its labels remapped to its vocabulary (loadShapeSet's default). Throws IoError
// (resultDir is not a folder), InvalidInput (no shape with a mesh and ground truth).
ResultFolderScores scoreResultFolder(const ShapeSet& truth, const std::filesystem::path& resultDir,
                                     ResultMatching matching);

// The results of a Set-mode scoring in the truth's label ids, to show them in the truth's colours: each
// result label becomes its matched truth label; an unmatched one keeps its name with " (unmatched)"
// appended, after the truth's labels. labels[k] belongs to scores.shapes[k] (nullopt when it was not
// evaluated). Pre: scores from scoreResultFolder(truth, ..., ResultMatching::Set). Throws InvalidInput.
struct ResultsInTruthLabels {
  std::vector<std::string> names;  // the truth's vocabulary, then the unmatched result labels
  std::vector<Rgb> colours;        // the truth's colours, then defaultLabelColour of the id
  std::vector<std::optional<Labeling>> labels;
};
ResultsInTruthLabels resultsInTruthLabels(const ShapeSet& truth, const ResultFolderScores& scores);

// Naming a result's labels in every file at once (`partscope-cli rename-labels`, the set overview's
// "Name the parts"): each result file found by name in resultDir for a mesh of shapesDir is checked
// against its mesh, keeps its own labels (and ids, unless two labels get one name and merge:
// renameLabels), and is written atomically as outDir/<name>.json. A mesh without a result file is not
// part of the result; one whose result is there but unusable (corrupt, a mesh that does not read, a
// name clash) is listed in skipped with the reason. Nothing is written over the results or beside the
// meshes. Throws InvalidInput (outDir is resultDir or shapesDir), IoError (resultDir is not a folder,
// outDir cannot be created or written), Cancelled.
struct RenamedResultFile {
  std::filesystem::path from, to;
};
struct RenameResultFolderReport {
  std::vector<RenamedResultFile> written;                    // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;  // shape name, why
  std::vector<std::string> unusedNames;                      // OLD names that no result file has
};
RenameResultFolderReport renameResultFolder(const std::filesystem::path& shapesDir,
                                            const std::filesystem::path& resultDir,
                                            const std::vector<std::pair<std::string, std::string>>& renames,
                                            const std::filesystem::path& outDir, const RunControl& control = {});

}  // namespace partscope
