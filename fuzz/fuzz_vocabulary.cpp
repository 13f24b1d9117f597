// libFuzzer target: parseLabelVocabulary (core/mesh/label_vocabulary.h). Contract checked: only
// partscope::Error escapes; an accepted vocabulary has unique non-empty names and survives a
// write/parse round trip unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string_view>

#include "mesh/label_vocabulary.h"
#include "util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view buffer(reinterpret_cast<const char*>(data), size);
  try {
    const partscope::LabelVocabulary v = partscope::parseLabelVocabulary(buffer, "fuzz-input");
    std::set<std::string> names;
    for (const auto& l : v.labels)
      if (l.name.empty() || !names.insert(l.name).second) std::abort();
    const partscope::LabelVocabulary back =
        partscope::parseLabelVocabulary(partscope::labelVocabularyToJson(v), "round-trip");
    if (back.labels.size() != v.labels.size()) std::abort();
    for (std::size_t i = 0; i < v.labels.size(); ++i)
      if (back.labels[i].name != v.labels[i].name || back.labels[i].colour != v.labels[i].colour) std::abort();
  } catch (const partscope::Error&) {
  }
  return 0;
}
