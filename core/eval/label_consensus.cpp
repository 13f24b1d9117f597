#include "eval/label_consensus.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

#include "eval/labeling_accuracy.h"
#include "mesh/label_growth.h"
#include "mesh/shape_set.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The names a label gets when its file has none (.seg: "0", "1", ...) or a co-segmentation gives it ("part0").
bool isPlaceholderName(const std::string& name) {
  std::string_view digits(name);
  if (digits.starts_with("part")) digits.remove_prefix(4);
  if (digits.starts_with('-')) digits.remove_prefix(1);
  return !digits.empty() &&
         std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string shapeName(const std::vector<ConsensusInput>& shapes, std::size_t i) {
  const std::string& n = shapes[i].mesh ? shapes[i].mesh->name() : std::string();
  return "shape " + std::to_string(i) + (n.empty() ? std::string() : " (" + n + ")");
}

// Everything the vote needs, in each source's label ids merged by name over the set.
struct Sources {
  int count = 0;
  std::vector<std::vector<std::string>> names;  // per source
  std::vector<std::vector<Rgb>> colours;
  std::vector<std::vector<std::vector<int>>> faces;  // [shape][source]: per face its source label (empty: none)
  std::vector<std::vector<double>> usedArea;         // [source][label]: area weight over the set (> 0 = used)
};

Sources gatherSources(const std::vector<ConsensusInput>& shapes, const std::vector<Eigen::VectorXd>& weights) {
  Sources s;
  s.count = static_cast<int>(shapes.front().labelings.size());
  s.names.resize(static_cast<std::size_t>(s.count));
  s.colours.resize(static_cast<std::size_t>(s.count));
  s.usedArea.resize(static_cast<std::size_t>(s.count));
  s.faces.resize(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    s.faces[i].resize(static_cast<std::size_t>(s.count));
    for (int src = 0; src < s.count; ++src) {
      const Labeling* l = shapes[i].labelings[static_cast<std::size_t>(src)];
      if (!l) continue;
      auto& names = s.names[static_cast<std::size_t>(src)];
      std::vector<int> toSource(static_cast<std::size_t>(l->numLabels()));
      for (int k = 0; k < l->numLabels(); ++k) {
        const std::string& name = l->names[static_cast<std::size_t>(k)];
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
          names.push_back(name);
          s.colours[static_cast<std::size_t>(src)].push_back(l->colours[static_cast<std::size_t>(k)]);
          s.usedArea[static_cast<std::size_t>(src)].push_back(0.0);
          it = names.end() - 1;
        }
        toSource[static_cast<std::size_t>(k)] = static_cast<int>(it - names.begin());
      }
      std::vector<int>& out = s.faces[i][static_cast<std::size_t>(src)];
      out.resize(l->faceLabels.size());
      for (std::size_t f = 0; f < out.size(); ++f) {
        const int k = l->faceLabels[f];
        out[f] = k < 0 ? kUnlabelled : toSource[static_cast<std::size_t>(k)];
        if (out[f] >= 0)
          s.usedArea[static_cast<std::size_t>(src)][static_cast<std::size_t>(out[f])] +=
              weights[i][static_cast<Eigen::Index>(f)];
      }
    }
  }
  return s;
}

// Names are matched as they are unless they are the placeholders of unnamed labels, or another labeling puts most of
// its labelled area under names the first does not have (another vocabulary). A labeling that only adds a part or
// leaves one out (an annotator who never used "engine") still goes by name.
bool namesCarryMeaning(const Sources& s) {
  const auto& first = s.names.front();
  if (std::all_of(first.begin(), first.end(), isPlaceholderName)) return false;
  for (int src = 1; src < s.count; ++src) {
    double shared = 0.0, total = 0.0;
    for (std::size_t k = 0; k < s.names[static_cast<std::size_t>(src)].size(); ++k) {
      const double a = s.usedArea[static_cast<std::size_t>(src)][k];
      total += a;
      if (std::find(first.begin(), first.end(), s.names[static_cast<std::size_t>(src)][k]) != first.end()) shared += a;
    }
    if (shared < 0.5 * total) return false;
  }
  return true;
}

// The one-to-one matching of a source's labels (rows) to consensus labels (columns) that maximises the matched
// overlap; a pair without common area stays unmatched.
std::vector<int> bestMatch(const Eigen::MatrixXd& overlap) {
  std::vector<int> map(static_cast<std::size_t>(overlap.rows()), -1);
  if (overlap.rows() == 0 || overlap.cols() == 0) return map;
  const AssignmentResult a = hungarianMaximize(overlap);
  for (Eigen::Index r = 0; r < overlap.rows(); ++r) {
    const int c = a.rowToColumn[static_cast<std::size_t>(r)];
    if (c >= 0 && overlap(r, c) > 0.0) map[static_cast<std::size_t>(r)] = c;
  }
  return map;
}

// The overlap of source a's labels (rows) with source b's (columns) over the shapes both label (setLabelOverlap: each
// shape weighing the same); shared: how many shapes that is.
Eigen::MatrixXd sourceOverlap(const Sources& src, const std::vector<ConsensusInput>& shapes, int a, int b,
                              int* shared = nullptr) {
  std::vector<LabeledShapeView> views;
  for (std::size_t i = 0; i < src.faces.size(); ++i) {
    const auto &x = src.faces[i][static_cast<std::size_t>(a)], &y = src.faces[i][static_cast<std::size_t>(b)];
    if (!x.empty() && !y.empty()) views.push_back({&shapes[i].mesh->faceAreas(), &x, &y});
  }
  if (shared) *shared = static_cast<int>(views.size());
  return setLabelOverlap(views, static_cast<int>(src.names[static_cast<std::size_t>(a)].size()),
                         static_cast<int>(src.names[static_cast<std::size_t>(b)].size()));
}

std::string uniqueName(const std::vector<std::string>& names, const std::string& wanted) {
  std::string name = wanted;
  for (int k = 2; std::find(names.begin(), names.end(), name) != names.end(); ++k)
    name = wanted + " " + std::to_string(k);
  return name;
}

}  // namespace

LabelConsensusResult computeLabelConsensus(const std::vector<ConsensusInput>& shapes,
                                           const LabelConsensusOptions& options, const RunControl& control) {
  if (shapes.empty()) throw InvalidInput("label consensus: no shape");
  const std::size_t numSources = shapes.front().labelings.size();
  if (numSources < 2) throw InvalidInput("label consensus: at least two labelings are needed");
  if (options.minVotes < 0 || options.minVotes > static_cast<int>(numSources))
    throw InvalidInput("label consensus: the votes a label needs must be 0 (a majority) or 1 to " +
                       std::to_string(numSources) + " (the labelings given)");
  std::vector<Eigen::VectorXd> weights(shapes.size());  // per face: area / shape area
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const ConsensusInput& in = shapes[i];
    if (!in.mesh) throw InvalidInput("label consensus: " + shapeName(shapes, i) + " has no mesh");
    if (in.labelings.size() != numSources)
      throw InvalidInput("label consensus: " + shapeName(shapes, i) + " has " + std::to_string(in.labelings.size()) +
                         " labelings, the first shape " + std::to_string(numSources));
    for (std::size_t s = 0; s < numSources; ++s) {
      if (!in.labelings[s]) continue;
      try {
        validateLabeling(*in.labelings[s], *in.mesh);
      } catch (const InvalidInput& e) {
        throw InvalidInput("label consensus: " + shapeName(shapes, i) + ", labeling " + std::to_string(s + 1) + ": " +
                           e.what());
      }
    }
    const double total = in.mesh->faceAreas().sum();
    weights[i] =
        total > 0.0 ? Eigen::VectorXd(in.mesh->faceAreas() / total) : Eigen::VectorXd::Zero(in.mesh->numFaces());
  }
  const Sources src = gatherSources(shapes, weights);
  const int S = src.count;

  LabelConsensusResult r;
  r.matchingUsed = options.matching;
  if (r.matchingUsed == LabelMatching::Auto)
    r.matchingUsed = namesCarryMeaning(src) ? LabelMatching::ByName : LabelMatching::Best;
  r.sourceLabels = src.names;
  r.sourceToConsensus.resize(static_cast<std::size_t>(S));

  if (r.matchingUsed == LabelMatching::ByName) {
    for (int s = 0; s < S; ++s)
      for (std::size_t k = 0; k < src.names[static_cast<std::size_t>(s)].size(); ++k) {
        const std::string& name = src.names[static_cast<std::size_t>(s)][k];
        auto it = std::find(r.names.begin(), r.names.end(), name);
        if (it == r.names.end()) {
          r.names.push_back(name);
          r.colours.push_back(src.colours[static_cast<std::size_t>(s)][k]);
          it = r.names.end() - 1;
        }
        r.sourceToConsensus[static_cast<std::size_t>(s)].push_back(static_cast<int>(it - r.names.begin()));
      }
  } else {
    // The reference is the labeling that agrees best with the others (the largest sum of its best-matching
    // agreements with each; ties: the earlier one), so one poor labeling given first does not decide how the others
    // are matched; the first labeling's names are given back after the vote (below).
    std::vector<double> agreement(static_cast<std::size_t>(S), 0.0);
    for (int a = 0; a < S; ++a)
      for (int b = a + 1; b < S; ++b) {
        int shared = 0;
        const Eigen::MatrixXd o = sourceOverlap(src, shapes, a, b, &shared);
        if (shared == 0 || o.size() == 0) continue;
        const double g = hungarianMaximize(o).total / shared;
        agreement[static_cast<std::size_t>(a)] += g;
        agreement[static_cast<std::size_t>(b)] += g;
      }
    const int reference = static_cast<int>(std::max_element(agreement.begin(), agreement.end()) - agreement.begin());
    std::vector<int> order = {reference};
    for (int s = 0; s < S; ++s)
      if (s != reference) order.push_back(s);
    // Each source against the reference's labels and the labels earlier sources added. A consensus label is defined
    // by the faces of one source's label, so the overlap of source s's label a with consensus label k is the weight
    // of the faces where s gives a and k's source gives k's label.
    std::vector<std::pair<int, int>> definedBy;  // per consensus label: (source, its label)
    for (std::size_t k = 0; k < src.names[static_cast<std::size_t>(reference)].size(); ++k) {
      r.names.push_back(src.names[static_cast<std::size_t>(reference)][k]);
      r.colours.push_back(src.colours[static_cast<std::size_t>(reference)][k]);
      definedBy.emplace_back(reference, static_cast<int>(k));
      r.sourceToConsensus[static_cast<std::size_t>(reference)].push_back(static_cast<int>(k));
    }
    for (std::size_t p = 1; p < order.size(); ++p) {
      const int s = order[p];
      const auto& names = src.names[static_cast<std::size_t>(s)];
      Eigen::MatrixXd overlap =
          Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), static_cast<Eigen::Index>(definedBy.size()));
      for (std::size_t q = 0; q < p; ++q) {
        const int d = order[q];
        const Eigen::MatrixXd o = sourceOverlap(src, shapes, s, d);
        for (std::size_t k = 0; k < definedBy.size(); ++k)
          if (definedBy[k].first == d) overlap.col(static_cast<Eigen::Index>(k)) += o.col(definedBy[k].second);
      }
      std::vector<int> map = bestMatch(overlap);
      for (std::size_t a = 0; a < names.size(); ++a) {
        if (map[a] >= 0 || !(src.usedArea[static_cast<std::size_t>(s)][a] > 0.0)) continue;
        map[a] = static_cast<int>(r.names.size());
        r.names.push_back(uniqueName(r.names, names[a]));
        r.colours.push_back(defaultLabelColour(static_cast<int>(r.names.size()) - 1));
        definedBy.emplace_back(s, static_cast<int>(a));
      }
      r.sourceToConsensus[static_cast<std::size_t>(s)] = std::move(map);
    }
  }

  r.shapes.assign(shapes.size(), ConsensusShape{});
  // The vote per shape and face (-1 none) for the matching, with the shape's votes and disputed faces.
  std::vector<std::vector<int>> vote(shapes.size());
  const RunControl progress = control.sub(0.5, 1.0);
  const int candidates = static_cast<int>(r.names.size());  // "none" is slot `candidates`
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    progress.checkpoint(i, shapes.size(), "consensus");
    const int nf = shapes[i].mesh->numFaces();
    int present = 0;
    for (int s = 0; s < S; ++s) present += shapes[i].labelings[static_cast<std::size_t>(s)] != nullptr;
    const int need = options.minVotes > 0 ? options.minVotes : present / 2 + 1;
    vote[i].assign(static_cast<std::size_t>(nf), kUnlabelled);
    ConsensusShape& out = r.shapes[i];
    out.sources = present;
    out.votes.assign(static_cast<std::size_t>(nf), 0);
    out.disputed.assign(static_cast<std::size_t>(nf), 0);
    std::vector<int> count(static_cast<std::size_t>(candidates + 1)), first(static_cast<std::size_t>(candidates + 1));
    for (int f = 0; f < nf; ++f) {
      std::fill(count.begin(), count.end(), 0);
      std::fill(first.begin(), first.end(), S);
      for (int s = 0; s < S; ++s) {
        const auto& labels = src.faces[i][static_cast<std::size_t>(s)];
        if (labels.empty()) continue;
        const int l = labels[static_cast<std::size_t>(f)];
        const int c = l < 0 ? -1 : r.sourceToConsensus[static_cast<std::size_t>(s)][static_cast<std::size_t>(l)];
        const std::size_t slot = c < 0 ? static_cast<std::size_t>(candidates) : static_cast<std::size_t>(c);
        ++count[slot];
        first[slot] = std::min(first[slot], s);
      }
      std::size_t best = 0;
      for (std::size_t c = 1; c < count.size(); ++c)
        if (count[c] > count[best] || (count[c] == count[best] && first[c] < first[best])) best = c;
      const bool agreed = count[best] >= need && present > 0;
      if (agreed && best < static_cast<std::size_t>(candidates))
        vote[i][static_cast<std::size_t>(f)] = static_cast<int>(best);
      out.votes[static_cast<std::size_t>(f)] = count[best];
      const double w = weights[i][f];
      if (!agreed && present > 0) {
        out.disputed[static_cast<std::size_t>(f)] = 1;
        ++out.disputedFaces;
        out.disputedArea += w;
      }
      if (present > 0 && count[best] == present) out.unanimousArea += w;
    }
  }

  // Keep the labels some face has; the ids shift down in order.
  std::vector<char> used(r.names.size(), 0);
  for (const auto& v : vote)
    for (int l : v)
      if (l >= 0) used[static_cast<std::size_t>(l)] = 1;
  std::vector<int> renumber(r.names.size(), -1);
  std::vector<std::string> names;
  std::vector<Rgb> colours;
  for (std::size_t k = 0; k < r.names.size(); ++k)
    if (used[k]) {
      renumber[k] = static_cast<int>(names.size());
      names.push_back(r.names[k]);
      colours.push_back(r.colours[k]);
    }
  r.names = std::move(names);
  r.colours = std::move(colours);
  for (auto& map : r.sourceToConsensus)
    for (int& c : map)
      if (c >= 0) c = renumber[static_cast<std::size_t>(c)];
  const int K = static_cast<int>(r.names.size());
  if (r.matchingUsed == LabelMatching::Best) {
    // The first labeling's names and colours for the labels matched to it (the reference's, or the adding
    // labeling's, for the others, made unique).
    std::vector<char> fromFirst(r.names.size(), 0);
    const std::vector<int>& first = r.sourceToConsensus.front();
    for (std::size_t a = 0; a < first.size(); ++a)
      if (first[a] >= 0) {
        r.names[static_cast<std::size_t>(first[a])] = src.names.front()[a];
        r.colours[static_cast<std::size_t>(first[a])] = src.colours.front()[a];
        fromFirst[static_cast<std::size_t>(first[a])] = 1;
      }
    for (std::size_t k = 0; k < r.names.size(); ++k) {
      if (fromFirst[k]) continue;
      std::vector<std::string> others = r.names;
      others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
      r.names[k] = uniqueName(others, r.names[k]);
    }
  }

  // Agreement, kappa (categories: the K labels and none), and the labelings.
  std::vector<double> sumAgreement(static_cast<std::size_t>(S), 0.0);
  std::vector<int> shapesOf(static_cast<std::size_t>(S), 0);
  std::vector<double> setShare(static_cast<std::size_t>(K + 1), 0.0);
  double setObserved = 0.0;
  int kappaShapes = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    ConsensusShape& out = r.shapes[i];
    const int nf = shapes[i].mesh->numFaces();
    for (int& l : vote[i])
      if (l >= 0) l = renumber[static_cast<std::size_t>(l)];
    double labelledArea = 0.0;
    std::vector<double> agreeing(static_cast<std::size_t>(S), 0.0);
    std::vector<double> share(static_cast<std::size_t>(K + 1), 0.0);
    double observed = 0.0, weight = 0.0;
    std::vector<int> count(static_cast<std::size_t>(K + 1));
    const int n = out.sources;
    for (int f = 0; f < nf; ++f) {
      const double w = weights[i][f];
      const int c = vote[i][static_cast<std::size_t>(f)];
      if (c >= 0) labelledArea += w;
      std::fill(count.begin(), count.end(), 0);
      for (int s = 0; s < S; ++s) {
        const auto& labels = src.faces[i][static_cast<std::size_t>(s)];
        if (labels.empty()) continue;
        const int l = labels[static_cast<std::size_t>(f)];
        const int m = l < 0 ? -1 : r.sourceToConsensus[static_cast<std::size_t>(s)][static_cast<std::size_t>(l)];
        if (c >= 0 && m == c) agreeing[static_cast<std::size_t>(s)] += w;
        ++count[m < 0 ? static_cast<std::size_t>(K) : static_cast<std::size_t>(m)];
      }
      if (n < 2) continue;
      double pairs = 0.0;
      for (std::size_t j = 0; j < count.size(); ++j) {
        pairs += static_cast<double>(count[j]) * (count[j] - 1);
        share[j] += w * count[j] / n;
      }
      observed += w * pairs / (static_cast<double>(n) * (n - 1));
      weight += w;
    }
    out.sourceAgreement.assign(static_cast<std::size_t>(S), -1.0);
    for (int s = 0; s < S; ++s) {
      if (src.faces[i][static_cast<std::size_t>(s)].empty()) continue;
      const double a = labelledArea > 0.0 ? agreeing[static_cast<std::size_t>(s)] / labelledArea : 0.0;
      out.sourceAgreement[static_cast<std::size_t>(s)] = a;
      sumAgreement[static_cast<std::size_t>(s)] += a;
      ++shapesOf[static_cast<std::size_t>(s)];
    }
    out.kappa = kNaN;
    if (weight > 0.0) {
      double expected = 0.0;
      for (std::size_t j = 0; j < share.size(); ++j) expected += (share[j] / weight) * (share[j] / weight);
      if (expected < 1.0 - 1e-12) out.kappa = (observed / weight - expected) / (1.0 - expected);
      for (std::size_t j = 0; j < share.size(); ++j) setShare[j] += share[j] / weight;
      setObserved += observed / weight;
      ++kappaShapes;
    }

    out.labels.names = r.names;
    out.labels.colours = r.colours;
    out.labels.faceLabels = vote[i];
    if (options.fillDisputed && out.disputedFaces > 0) {
      // Disputed faces are the only targets: faces the vote leaves unlabelled take a label (K) that gives nothing.
      std::vector<int> seeds = vote[i];
      for (int f = 0; f < nf; ++f)
        if (seeds[static_cast<std::size_t>(f)] < 0 && !out.disputed[static_cast<std::size_t>(f)])
          seeds[static_cast<std::size_t>(f)] = K;
      LabelGrowthOptions fill;
      fill.rings = -1;
      fill.noSourceLabels = {K};
      std::vector<int> filled = fillUnlabelled(*shapes[i].mesh, seeds, fill).labels;
      for (int f = 0; f < nf; ++f) {
        int& l = filled[static_cast<std::size_t>(f)];
        if (l == K) l = kUnlabelled;
        if (out.disputed[static_cast<std::size_t>(f)] && l >= 0) ++out.filledFaces;
      }
      out.labels.faceLabels = std::move(filled);
    }
  }
  r.sourceAgreement.assign(static_cast<std::size_t>(S), 0.0);
  for (int s = 0; s < S; ++s)
    if (shapesOf[static_cast<std::size_t>(s)] > 0)
      r.sourceAgreement[static_cast<std::size_t>(s)] =
          sumAgreement[static_cast<std::size_t>(s)] / shapesOf[static_cast<std::size_t>(s)];
  r.kappa = kNaN;
  if (kappaShapes > 0) {
    double expected = 0.0;
    for (double p : setShare) expected += (p / kappaShapes) * (p / kappaShapes);
    if (expected < 1.0 - 1e-12) r.kappa = (setObserved / kappaShapes - expected) / (1.0 - expected);
  }
  control.checkpoint(1, 1, "consensus");
  return r;
}

FolderConsensusReport consensusOfFolders(const fs::path& shapesDir, const std::vector<fs::path>& sourceDirs,
                                         const fs::path& outDir, const LabelConsensusOptions& options,
                                         const RunControl& control) {
  const std::string what = "consensus-labels";
  if (sourceDirs.size() < 2) throw InvalidInput(what + ": at least two folders of labelings are needed");
  for (const fs::path& dir : sourceDirs) requireOutputOutsideInputs(shapesDir, dir, outDir, what);
  ShapeSetOptions load;
  load.loadLabels = false;
  const ShapeSet set = loadShapeSet(shapesDir, load, control.sub(0.0, 0.3));

  FolderConsensusReport report;
  std::vector<std::vector<std::optional<Labeling>>> labelings;  // per usable shape, per source (none: no usable file)
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < set.shapes.size(); ++i) {
    const ShapeEntry& e = set.shapes[i];
    control.checkpoint(i, set.shapes.size(), "reading labelings");
    if (!e.loaded) {
      report.skipped.emplace_back(e.name, e.error);
      continue;
    }
    std::vector<std::optional<Labeling>> mine(sourceDirs.size());
    int count = 0;
    for (std::size_t s = 0; s < sourceDirs.size(); ++s) {
      const auto file = sameFile(sourceDirs[s], shapesDir) ? findLabelFile(e.meshPath)
                                                           : findLabelFile(sourceDirs[s] / e.meshPath.filename());
      if (!file) continue;
      try {
        mine[s] = readLabels(*file, e.mesh);
        ++count;
      } catch (const Error& err) {
        report.problems.emplace_back(e.name, file->string() + ": " + err.what());
      }
    }
    if (count < 2) {
      report.skipped.emplace_back(
          e.name, count == 0 ? "no labeling in any of the folders"
                             : "a labeling in only one of the " + std::to_string(sourceDirs.size()) + " folders");
      continue;
    }
    labelings.push_back(std::move(mine));
    entries.push_back(i);
  }
  if (entries.empty()) throw InvalidInput(what + ": no mesh of " + shapesDir.string() + " has two labelings");
  std::vector<ConsensusInput> input(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    input[k].mesh = &set.shapes[entries[k]].mesh;
    for (const std::optional<Labeling>& l : labelings[k]) input[k].labelings.push_back(l ? &*l : nullptr);
  }
  const LabelConsensusResult c = computeLabelConsensus(input, options, control.sub(0.3, 0.9));
  createOutputFolder(outDir);
  const RunControl writing = control.sub(0.9, 1.0);
  report.matchingUsed = c.matchingUsed;
  report.names = c.names;
  report.sourceAgreement = c.sourceAgreement;
  report.kappa = c.kappa;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    writing.checkpoint(k, entries.size(), "writing");
    const ShapeEntry& e = set.shapes[entries[k]];
    const ConsensusShape& sh = c.shapes[k];
    ConsensusShapeReport line;
    line.name = e.name;
    line.out = outDir / (e.name + ".json");
    writeLabels(line.out, e.mesh, sh.labels);
    line.sources = sh.sources;
    line.disputedArea = sh.disputedArea;
    line.unanimousArea = sh.unanimousArea;
    line.kappa = sh.kappa;
    line.sourceAgreement = sh.sourceAgreement;
    report.shapes.push_back(std::move(line));
  }
  return report;
}

}  // namespace partscope
