#pragma once
// Label vocabularies: the palette of a dataset (label names and colours, no faces) in a small
// JSON file, so every shape of a dataset is labelled with the same names and colours:
//   {"format": "partscope-vocabulary", "version": 1,
//    "labels": [{"name": "head", "color": "#e6194b"}, ...]}
// Loading a vocabulary into a labeling merges by name: existing label ids (and so their faces)
// stay, their colours follow the vocabulary, names new to the labeling are appended.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/labels.h"

namespace partscope {

struct VocabularyLabel {
  std::string name;  // non-empty, unique within a vocabulary
  Rgb colour{};      // display colour
};

struct LabelVocabulary {
  std::vector<VocabularyLabel> labels;  // in file order
};

// The names and colours of a labeling, in id order.
LabelVocabulary vocabularyFromLabeling(const Labeling& labels);

// Parses a vocabulary file's contents. Throws IoError naming fileName: not JSON, not a PartScope
// vocabulary (format tag), a newer version, labels missing or not an array, an entry without a
// non-empty string name, a colour that is not "#rrggbb", a name listed twice.
// Threading: pure function.
LabelVocabulary parseLabelVocabulary(std::string_view data, const std::string& fileName);

// The file contents (pretty-printed JSON, "format" first). Throws InvalidInput for an empty or
// repeated name (such a vocabulary could not be read back).
std::string labelVocabularyToJson(const LabelVocabulary& vocabulary);

// Reads / writes a vocabulary file; the write is atomic (writeFileAtomically). Throw IoError
// (reading: as parseLabelVocabulary; writing: folder not writable), InvalidInput (as above).
LabelVocabulary readLabelVocabulary(const std::filesystem::path& path);
void writeLabelVocabulary(const std::filesystem::path& path, const LabelVocabulary& vocabulary);

struct VocabularyMergeResult {
  Labeling labels;     // the merged labeling (faceLabels identical to the input's)
  int added = 0;       // vocabulary names appended as new label ids
  int recoloured = 0;  // existing labels whose colour changed
};

// Merges a vocabulary into a labeling by exact name: a label whose name is in the vocabulary
// keeps its id and takes the vocabulary's colour; vocabulary names not in the labeling are
// appended in vocabulary order; labels not in the vocabulary are kept unchanged. Face labels are
// never changed. Pre: vocabulary names unique (as parseLabelVocabulary guarantees).
// Threading: pure function.
VocabularyMergeResult mergeVocabulary(const Labeling& labels, const LabelVocabulary& vocabulary);

}  // namespace partscope
