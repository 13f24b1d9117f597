#pragma once
// Training the supervised model (thesis chapter 3) from folders of labelled shapes, and labelling
// a folder with it. Training works as
// `partscope-cli train` and the app's Tools > Train model do: every folder's shapes with a label
// file, labels merged by name into one vocabulary; with >= 4 shapes and gridSearch, a seeded 3/4
// learn the classifiers and the other 1/4 choose w_theta, w_l, w_eta (thesis 3.5 protocol inside
// the training set); otherwise every shape learns and the default weights are kept.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "descriptors/face_descriptors.h"
#include "methods/supervised/supervised.h"
#include "util/run_control.h"

namespace partscope {

struct FolderTrainingOptions {
  SupervisedTrainOptions train;  // seed, descriptors (and their cache folder), boosting, label context
  bool gridSearch = true;        // used only with >= 4 labelled shapes
  GridSearchOptions grid;
  std::vector<std::filesystem::path> exclude;  // mesh files left out (listed as skipped), e.g. the shape to label
};

struct FolderTrainingResult {
  SupervisedTrainResult trained;     // the model (weights from the grid search when it ran), warnings, seconds
  std::vector<std::string> skipped;  // "<mesh path>: <reason>" (failed to load, no label file)
  int shapes = 0;                    // labelled shapes used
  int learnShapes = 0;               // of which trained the classifiers
  int gridShapes = 0;                // of which chose the weights (0 = no grid search)
  std::optional<GridSearchResult> grid;
  double descriptorSeconds = 0.0, gridSeconds = 0.0, totalSeconds = 0.0;
  std::array<double, kNumDescriptorBlocks> blockSeconds{};  // per descriptor block, summed over shapes (0 = cached)
  std::array<int, kNumDescriptorBlocks> blockSize{};        // columns per block (0 = block off)
};

// Pre: >= 1 folder. One labelled shape is enough (the single-stage model of trainSupervised).
// Throws IoError (a folder that is not one), InvalidInput (no labelled shape, naming the folders
// and every skipped file with its reason; the trainer's own checks), Cancelled. Deterministic for
// train.seed.
// Threading: parallel inside; call from any thread.
FolderTrainingResult trainFromFolders(const std::vector<std::filesystem::path>& folders,
                                      const FolderTrainingOptions& options = {}, const RunControl& control = {});

// A labeling's face labels as ids of the model's labels, by name; faces whose label the model lacks
// become kUnlabelled (they count as wrong in eq. 4.12).
std::vector<int> labelsInModelIds(const SupervisedModel& model, const Labeling& labels);

// Labelling a whole folder with a model (`partscope-cli label MODEL DIR`, Tools > Label folder with
// model): per mesh of `folder`, descriptors (model.descriptors, cached in descriptorCache when not
// empty), p(l | D_f) and the single-shape graph cut, written atomically to outDir/<stem>.json (the
// layout of a co-segmentation result, so the app's Apply result reads either). A mesh with a label
// file beside it is scored against it (eq. 4.12, label names; names the model lacks count as wrong).
struct FolderLabelingShape {
  std::string name;  // file stem
  std::filesystem::path meshPath;
  std::filesystem::path output;  // written file (empty when skipped)
  std::string status = "ok";     // or why the mesh was skipped (names the file)
  int faces = 0;
  std::optional<std::filesystem::path> truthPath;  // label file beside the mesh
  std::optional<double> accuracy;                  // against it, fraction
  std::string truthProblem;                        // why that file could not be read (then not scored)
};
struct FolderLabelingResult {
  std::vector<FolderLabelingShape> shapes;  // listMeshFiles order
  int labelled = 0, scored = 0;
  double meanAccuracy = 0.0;  // over the scored shapes, fraction
  double seconds = 0.0;
};
// Throws InvalidInput when outDir is the input folder (its label files would be overwritten), IoError (folder
// unreadable, outDir not creatable), Cancelled (between meshes: the files written so far are complete). A mesh that
// fails is reported, the others go on. Threading: parallel inside (descriptors); call from any thread.
FolderLabelingResult labelFolder(const SupervisedModel& model, const std::filesystem::path& folder,
                                 const std::filesystem::path& outDir, const std::filesystem::path& descriptorCache = {},
                                 const RunControl& control = {});

}  // namespace partscope
