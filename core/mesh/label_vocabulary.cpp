#include "mesh/label_vocabulary.h"

#include <nlohmann/json.hpp>
#include <set>

#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_number.h"

namespace partscope {

namespace {
constexpr const char* kFormatTag = "partscope-vocabulary";
constexpr int kVersion = 1;
}  // namespace

LabelVocabulary vocabularyFromLabeling(const Labeling& labels) {
  LabelVocabulary v;
  for (int i = 0; i < labels.numLabels(); ++i)
    v.labels.push_back({labels.names[static_cast<std::size_t>(i)], labels.colours[static_cast<std::size_t>(i)]});
  return v;
}

LabelVocabulary parseLabelVocabulary(std::string_view data, const std::string& fileName) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data.begin(), data.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(fileName, std::string("invalid JSON: ") + e.what(), -1, static_cast<std::int64_t>(e.byte));
  } catch (const nlohmann::json::exception& e) {  // a number that overflows a double
    throw IoError(fileName, std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"] != kFormatTag) {
    // Say what the file looks like: a label file given where a vocabulary is expected is a
    // likely mistake.
    const bool labelFile = j.is_object() && j.value("format", nlohmann::json()) == "partscope-labels";
    throw IoError(fileName, labelFile
                                ? "is a PartScope label file, not a label vocabulary"
                                : "not a PartScope label vocabulary (missing \"format\": \"partscope-vocabulary\")");
  }
  int version = 0;
  if (!j.contains("version") || !j["version"].is_number_integer() || !jsonToInt(j["version"], version))
    throw IoError(fileName, "\"version\" must be an integer" +
                                (j.contains("version") ? " (found " + jsonShown(j["version"]) + ")" : std::string()));
  if (version > kVersion)
    throw IoError(fileName, "vocabulary version " + std::to_string(version) + " is newer than this PartScope (1)");
  if (version < 1) throw IoError(fileName, "invalid vocabulary version " + std::to_string(version));
  if (!j.contains("labels") || !j["labels"].is_array()) throw IoError(fileName, "\"labels\" must be an array");
  LabelVocabulary out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < j["labels"].size(); ++i) {
    const auto& l = j["labels"][i];
    const std::string where = "label " + std::to_string(i + 1);
    if (!l.is_object()) throw IoError(fileName, where + " is not an object");
    if (!l.contains("name") || !l["name"].is_string() || l["name"].get<std::string>().empty())
      throw IoError(fileName, where + " has no name (a non-empty string)");
    VocabularyLabel v;
    v.name = l["name"].get<std::string>();
    if (!seen.insert(v.name).second) throw IoError(fileName, "label name '" + v.name + "' is listed twice");
    // "color" as written; "colour" as PartScope's label files spell it. Absent: the default
    // colour of the label's position.
    const char* key = l.contains("color") ? "color" : (l.contains("colour") ? "colour" : nullptr);
    if (key) {
      if (!l[key].is_string()) throw IoError(fileName, where + " ('" + v.name + "'): colour must be \"#rrggbb\"");
      try {
        v.colour = colourFromHex(l[key].get<std::string>());
      } catch (const InvalidInput& e) {
        throw IoError(fileName, where + " ('" + v.name + "'): " + e.what());
      }
    } else {
      v.colour = defaultLabelColour(static_cast<int>(i));
    }
    out.labels.push_back(std::move(v));
  }
  return out;
}

std::string labelVocabularyToJson(const LabelVocabulary& vocabulary) {
  nlohmann::ordered_json j;
  j["format"] = kFormatTag;
  j["version"] = kVersion;
  j["labels"] = nlohmann::ordered_json::array();
  std::set<std::string> seen;
  for (const auto& l : vocabulary.labels) {
    if (l.name.empty()) throw InvalidInput("label vocabulary: a label has an empty name");
    if (!seen.insert(l.name).second) throw InvalidInput("label vocabulary: name '" + l.name + "' is used twice");
    nlohmann::ordered_json e;
    e["name"] = l.name;
    e["color"] = colourToHex(l.colour);
    j["labels"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

LabelVocabulary readLabelVocabulary(const std::filesystem::path& path) {
  return parseLabelVocabulary(readFileToString(path), path.string());
}

void writeLabelVocabulary(const std::filesystem::path& path, const LabelVocabulary& vocabulary) {
  writeTextFileAtomically(path, labelVocabularyToJson(vocabulary));
}

VocabularyMergeResult mergeVocabulary(const Labeling& labels, const LabelVocabulary& vocabulary) {
  VocabularyMergeResult r;
  r.labels = labels;
  for (const auto& v : vocabulary.labels) {
    const int id = r.labels.findLabel(v.name);
    if (id >= 0) {
      Rgb& c = r.labels.colours[static_cast<std::size_t>(id)];
      if (c != v.colour) {
        c = v.colour;
        ++r.recoloured;
      }
    } else {
      r.labels.names.push_back(v.name);
      r.labels.colours.push_back(v.colour);
      ++r.added;
    }
  }
  return r;
}

}  // namespace partscope
