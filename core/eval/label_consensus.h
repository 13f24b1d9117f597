#pragma once
// The consensus of several labelings of the same shapes: per face, the label most of them give. For a set
// labelled by several annotators (crowd annotation, a second pass, an expert and two students) or by several
// automatic methods (models trained on different shapes, runs with other seeds), with how much they agree:
// per face the votes, per labeling its agreement with the consensus (eq. 4.12 with the consensus as the truth),
// and Fleiss' kappa (area-weighted), the chance-corrected agreement of several raters used for annotation sets.
//
// Labels are matched across the labelings by name (annotators with one vocabulary) or, for labelings whose ids
// and names are arbitrary (co-segmentation clusters, .seg files), by the best one-to-one matching of each labeling
// to a reference over the whole set (Hungarian method on the overlap, each face weighing area / shape area so every
// shape counts the same). The reference is the labeling that agrees best with the others, so one poor labeling
// does not decide how the rest are matched; the others follow in their order. A label that matches nothing of the
// reference (its labeling has more parts) becomes a consensus label of its own, which later labelings can match,
// so a part the reference lacks is not lost. The consensus labels take the names and colours of the first
// labeling's labels they are matched to.
//
// Voting: each labeling of the shape gives the face its (matched) label or none (unlabelled, or a label the
// matching left out); the face takes what most give when at least minVotes do (a strict majority by default), so
// with three labelings two agreeing decide. "None" can win, which leaves the face unlabelled. A face where nothing
// reaches minVotes is disputed: unlabelled, or with fillDisputed the label of the nearest agreed face along the
// surface (fillUnlabelled, so a label never jumps over a part). Ties between labels (only with a minVotes under a
// majority): the one given by the earliest labeling.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "eval/label_comparison.h"
#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct ConsensusInput {
  const Mesh* mesh = nullptr;
  // One per source (annotator, method), in the same order for every shape; nullptr = that source has no labeling
  // of this shape (it does not vote there).
  std::vector<const Labeling*> labelings;
};

struct LabelConsensusOptions {
  // Auto: ByName unless the first source's names are the placeholders of unnamed labels ("0", "1", ... of a .seg
  // file, "part0", ... of a co-segmentation) or another source puts most of its labelled area (area / shape area,
  // over the set) under names the first does not have; then Best.
  LabelMatching matching = LabelMatching::Auto;
  int minVotes = 0;           // a face takes the most given label when at least this many give it; 0 = a strict
                              // majority of the shape's labelings (floor(n / 2) + 1); >= 0
  bool fillDisputed = false;  // disputed faces take the nearest agreed label along the surface
};

struct ConsensusShape {
  Labeling labels;                      // the consensus, in the set's consensus vocabulary
  std::vector<int> votes;               // per face: the labelings giving it what it got (disputed: the most any got)
  std::vector<char> disputed;           // per face: 1 where nothing reached minVotes
  int sources = 0;                      // labelings of this shape
  int disputedFaces = 0;                // faces where nothing reached minVotes
  int filledFaces = 0;                  // of them, labelled by fillDisputed
  double unanimousArea = 0.0;           // share of the shape's area where every labeling gives the same, in [0, 1]
  double disputedArea = 0.0;            // share of the area that is disputed, in [0, 1]
  std::vector<double> sourceAgreement;  // per source: eq. 4.12 against the vote (before any fill) on the faces
                                        // it labels; -1 when the source has no labeling of the shape
  double kappa = 0.0;                   // Fleiss' kappa of the shape's labelings (categories: the consensus labels
                                        // and none); NaN when undefined (fewer than 2 labelings, or one category)
};

struct LabelConsensusResult {
  LabelMatching matchingUsed = LabelMatching::ByName;  // ByName or Best (Auto resolved)
  std::vector<std::string> names;                      // the consensus labels (the first source's, then the others')
  std::vector<Rgb> colours;
  std::vector<std::vector<std::string>> sourceLabels;  // per source: its label names over the set
  std::vector<std::vector<int>> sourceToConsensus;     // per source, per its label: the consensus label, or -1
  std::vector<ConsensusShape> shapes;                  // in the input's order
  std::vector<double> sourceAgreement;                 // per source: the mean of its per-shape agreement
  double kappa = 0.0;                                  // Fleiss' kappa over the set (each shape weighing the
                                                       // same); NaN when undefined
};

// Pre: at least one shape with a mesh; every shape has one entry per source, at least two sources; each labeling
// fits its mesh. Throws InvalidInput (naming the shape and source), Cancelled. Deterministic. Threading: pure.
LabelConsensusResult computeLabelConsensus(const std::vector<ConsensusInput>& shapes,
                                           const LabelConsensusOptions& options = {}, const RunControl& control = {});

// The consensus of the label files of several folders for the meshes of one folder (`partscope-cli
// consensus-labels DIR SOURCEDIR...`): each source's file of a mesh is found by name (findLabelFile; a source that
// is the meshes' folder means the label files beside the meshes); a shape needs two sources with a usable file, a
// source's file that cannot be read is named in the shape's problems and does not vote. Writes
// outDir/<name>.json atomically per shape (never beside the meshes or into a source folder). Throws InvalidInput
// (fewer than two sources, options, outDir is an input), IoError (a folder), Cancelled.
struct ConsensusShapeReport {
  std::string name;
  std::filesystem::path out;  // the file written
  int sources = 0;            // labelings that voted
  double disputedArea = 0.0;  // share of the area, in [0, 1]
  double unanimousArea = 0.0;
  double kappa = 0.0;                   // NaN when undefined
  std::vector<double> sourceAgreement;  // per source (-1: no labeling of the shape)
};
struct FolderConsensusReport {
  LabelMatching matchingUsed = LabelMatching::ByName;
  std::vector<std::string> names;                             // the consensus labels
  std::vector<ConsensusShapeReport> shapes;                   // in the shapes' order
  std::vector<std::pair<std::string, std::string>> skipped;   // shape name, why (fewer than two labelings)
  std::vector<std::pair<std::string, std::string>> problems;  // shape name, a source file that was not used and why
  std::vector<double> sourceAgreement;                        // per source, over the shapes written
  double kappa = 0.0;                                         // over the shapes written; NaN when undefined
};
FolderConsensusReport consensusOfFolders(const std::filesystem::path& shapesDir,
                                         const std::vector<std::filesystem::path>& sourceDirs,
                                         const std::filesystem::path& outDir, const LabelConsensusOptions& options = {},
                                         const RunControl& control = {});

}  // namespace partscope
