// partscope-bench-segments: labelling whole segments with one click (core/methods/coseg/shape_segments.h: the app's
// Segments tool, `partscope-cli segments`) on the ground truth of the 240 labelled meshes of ../shared/data/labeledDb.
//
// Usage: partscope-bench-segments [--data DIR] [--big MESH]  (and --part split, --part similar: below)
//   Each shape is segmented alone (no set). Per shape and segmentation:
//   - clicks: its number of segments (one click each labels the whole shape);
//   - ceiling: the area-weighted accuracy when every segment gets its majority ground-truth label (the segment oracle
//     of the co-segmentation tables; faces without a truth label are left out);
//   - clicks to 90%: the fewest segment clicks that make 90% of the area correct from an unlabelled start (segments
//     taken by the area of their majority label, largest first, which is optimal), for the shapes whose ceiling
//     reaches 90%, with the share that does (a half's mean: over its classes with a shape that reaches 90%).
//   Compared: the angle-bounded fill (the F tool at its default 30 degrees, labels not used: one click per region the
//   sharp edges enclose) and the mean-shift segments over the grid bandwidth {0.06, 0.09, 0.12} x smallest segment
//   {1%, 3%} of the area, at most 50 segments, beside the co-segmentation's own setting (0.12, 3%, at most 30), the
//   reference. The face descriptors are computed once per shape (segmentShape with the default options), every
//   setting from them (resegmentShape).
//   Rule (pre-registered in docs/RESULTS.md, "Labelling whole segments with one click"): the default is the setting
//   with the highest mean ceiling over the dev-half classes (Ant, Chair, Cup, Hand, Octopus, Plier; class means
//   averaged) among those whose dev mean clicks are at most 1.5 x the reference's; ties go to fewer clicks. Every
//   setting is also reported on the held-out half.
//   Also the time of segmentShape (default options) on MESH subdivided once and twice (default bunny00.off of the CGAL
//   demo data), by stage, and of resegmentShape at the smallest segment 1%: what the app's Segments tool costs on a
//   large mesh, the first time and after another smallest segment in its options.
//
// partscope-bench-segments --part split [--data DIR] [--big MESH]: splitting the segments that straddle parts
//   (splitSegment, the Segments tool's Shift+click). A simulated annotator starts from the default segments (0.06,
//   3%, at most 50) and splits, once, every segment whose majority ground-truth label covers under 90% of its labelled
//   area (one click each), then clicks every segment: clicks = splits + segments after them, ceiling as above. Rows:
//   no split; the split grid bandwidth {0.06, 0.12, 0.25} (of the segment's own descriptor range) x smallest piece
//   {10%, 25%} of the segment (at most 8 pieces); and the uniformly finer segments the tool option gives (0.06, 1%, at
//   most 50), without splits. Rule (pre-registered in docs/RESULTS.md, "Splitting a segment that straddles two
//   parts"): the split default is the split setting with the highest dev ceiling among those whose dev clicks are at
//   most the uniformly finer setting's; ties go to fewer clicks. Also the time of splitting the largest segment of
//   MESH subdivided twice.
//
// partscope-bench-segments --part similar [--data DIR] [--big MESH]: Ctrl+click, a segment and the unlabelled segments
//   like it (similarSegments). A simulated annotator on the default segments (no splits): while a segment with
//   labelled truth area lacks its majority truth label, it takes the one whose majority label covers the most area;
//   unlabelled, it Ctrl+clicks it (it and the unlabelled segments like it take the label), labelled, it clicks it
//   alone. Clicks to the ceiling (every segment right) and to 90% of the labelled area (shapes whose ceiling reaches
//   90%). Rows: plain clicks only, the threshold grid {0.05, 0.10, 0.15, 0.20, 0.30, 0.40} of eq. 4.3, and (outside the
//   rule, added after the first run) every unlabelled segment taken as like, the baseline a threshold must beat. Rule
//   (pre-registered in docs/RESULTS.md, "Labelling a segment and the segments like it"): the default threshold has the
//   fewest dev clicks to the ceiling; ties go to the smaller threshold. Also the time of similarSegments on MESH
//   subdivided twice.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench_support.h"
#include "descriptors/coseg_descriptors.h"
#include "mesh/mesh_io.h"
#include "mesh/selection.h"
#include "mesh/shape_set.h"
#include "methods/coseg/coseg_output.h"
#include "methods/coseg/shape_segments.h"

using namespace partscope;
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kDevClasses = {"Ant", "Chair", "Cup", "Hand", "Octopus", "Plier"};

struct Setting {
  std::string name;
  bool fill = false;
  ShapeSegmentOptions options;
};

// What one segmentation gives on one shape.
struct ShapeScore {
  int clicks = 0;
  double ceiling = 0.0;
  int clicksTo90 = -1;  // -1: the ceiling stays under 90%
};

// Per segment, the area of each ground-truth label on it (faces without a truth label left out).
std::vector<std::map<int, double>> truthAreas(const Mesh& m, const std::vector<int>& segments,
                                              const std::vector<int>& truth) {
  const int count = segments.empty() ? 0 : *std::max_element(segments.begin(), segments.end()) + 1;
  std::vector<std::map<int, double>> area(static_cast<std::size_t>(count));
  for (int f = 0; f < m.numFaces(); ++f)
    if (truth[static_cast<std::size_t>(f)] >= 0)
      area[static_cast<std::size_t>(segments[static_cast<std::size_t>(f)])][truth[static_cast<std::size_t>(f)]] +=
          m.faceAreas()[f];
  return area;
}

ShapeScore score(const Mesh& m, const std::vector<int>& segments, const std::vector<int>& truth) {
  ShapeScore s;
  s.clicks = segments.empty() ? 0 : *std::max_element(segments.begin(), segments.end()) + 1;
  s.ceiling = segmentOracleAccuracy(m, segments, truth);
  double total = 0.0;
  std::vector<double> gains;  // per segment, the area its majority label makes right
  for (const std::map<int, double>& byLabel : truthAreas(m, segments, truth)) {
    if (byLabel.empty()) continue;
    double best = 0.0;
    for (const auto& [label, a] : byLabel) {
      total += a;
      best = std::max(best, a);
    }
    gains.push_back(best);
  }
  std::sort(gains.rbegin(), gains.rend());
  double acc = 0.0;
  for (std::size_t k = 0; k < gains.size(); ++k) {
    acc += gains[k];
    if (acc >= 0.9 * total) {
      s.clicksTo90 = static_cast<int>(k) + 1;
      break;
    }
  }
  return s;
}

// The regions the angle-bounded fill encloses (sharp edges at its default threshold), as segment ids.
std::vector<int> fillRegions(const Mesh& m) {
  std::vector<int> seg(static_cast<std::size_t>(m.numFaces()), -1);
  int next = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    if (seg[static_cast<std::size_t>(f)] >= 0) continue;
    for (int g : angleBoundedFill(m, f, {})) seg[static_cast<std::size_t>(g)] = next;
    ++next;
  }
  return seg;
}

struct ClassScore {
  double clicks = 0.0, ceiling = 0.0, clicksTo90 = 0.0;
  int shapes = 0, reached = 0;
  void add(const ShapeScore& s) {
    clicks += s.clicks;
    ceiling += s.ceiling;
    ++shapes;
    if (s.clicksTo90 > 0) {
      clicksTo90 += s.clicksTo90;
      ++reached;
    }
  }
  double meanClicks() const { return shapes ? clicks / shapes : 0.0; }
  double meanCeiling() const { return shapes ? 100.0 * ceiling / shapes : 0.0; }
  double meanClicksTo90() const { return reached ? clicksTo90 / reached : 0.0; }
  double reachedShare() const { return shapes ? 100.0 * reached / shapes : 0.0; }
};

struct HalfScore {
  double clicks = 0.0, ceiling = 0.0, clicksTo90 = 0.0, reached = 0.0;
  int classes = 0, reachingClasses = 0;  // clicks to 90% is averaged over the classes with a shape that reaches it
};

HalfScore half(const std::vector<ClassScore>& perClass, const std::vector<std::string>& names, bool dev) {
  HalfScore h;
  for (std::size_t c = 0; c < perClass.size(); ++c) {
    if ((kDevClasses.count(names[c]) > 0) != dev || perClass[c].shapes == 0) continue;
    h.clicks += perClass[c].meanClicks();
    h.ceiling += perClass[c].meanCeiling();
    if (perClass[c].reached > 0) {
      h.clicksTo90 += perClass[c].meanClicksTo90();
      ++h.reachingClasses;
    }
    h.reached += perClass[c].reachedShare();
    ++h.classes;
  }
  if (h.classes > 0) {
    h.clicks /= h.classes;
    h.ceiling /= h.classes;
    h.reached /= h.classes;
  }
  if (h.reachingClasses > 0) h.clicksTo90 /= h.reachingClasses;
  return h;
}

// A table row's figures for the two halves: clicks, ceiling %, clicks to 90% (reached %).
std::string halfColumns(const HalfScore& dev, const HalfScore& held) {
  char row[160];
  std::snprintf(row, sizeof row, "%8.1f %8.2f %8.1f (%5.1f)               | %8.1f %8.2f %8.1f (%5.1f)", dev.clicks,
                dev.ceiling, dev.clicksTo90, dev.reached, held.clicks, held.ceiling, held.clicksTo90, held.reached);
  return row;
}

// The share of a segment's labelled area its majority truth label covers, per segment (1 for a segment without
// labelled faces).
std::vector<double> majorityShares(const Mesh& m, const std::vector<int>& segments, const std::vector<int>& truth) {
  std::vector<double> share;
  for (const std::map<int, double>& byLabel : truthAreas(m, segments, truth)) {
    double total = 0.0, best = 0.0;
    for (const auto& [label, a] : byLabel) {
      total += a;
      best = std::max(best, a);
    }
    share.push_back(total > 0.0 ? best / total : 1.0);
  }
  return share;
}

// Every loaded shape with a ground truth of every class folder, in order: onClass(name) before a class's shapes,
// onShape(entry, truth) for each. Returns the shapes seen.
template <class OnClass, class OnShape>
int forEachLabelledShape(const bench::DatasetBenchArgs& args, OnClass onClass, OnShape onShape) {
  int shapes = 0;
  for (const fs::path& dir : args.classes) {
    onClass(dir.filename().string());
    const ShapeSet set = bench::loadLabelledClass(dir);
    for (const ShapeEntry& e : set.shapes) {
      if (!e.loaded || !e.labels) continue;
      onShape(e, e.labels->faceLabels);
      ++shapes;
    }
  }
  return shapes;
}

int splitPart(const bench::DatasetBenchArgs& args) {
  struct SplitRow {
    std::string name;
    bool split = false;
    SegmentSplitOptions splitOptions;
    ShapeSegmentOptions base;
  };
  std::vector<SplitRow> rows;
  rows.push_back({"no split (0.06, 3%, <= 50)", false, {}, {}});
  for (double bw : {0.06, 0.12, 0.25})
    for (double piece : {0.10, 0.25}) {
      char name[64];
      std::snprintf(name, sizeof name, "split %.2f, pieces >= %.0f%%", bw, 100.0 * piece);
      SplitRow r{name, true, {}, {}};
      r.splitOptions.bandwidth = bw;
      r.splitOptions.minPieceArea = piece;
      r.splitOptions.maxPieces = 8;
      rows.push_back(r);
    }
  const int finer = static_cast<int>(rows.size());
  {
    SplitRow r{"uniformly finer (0.06, 1%, <= 50)", false, {}, {}};
    r.base.minSegmentArea = 0.01;
    rows.push_back(r);
  }
  const std::size_t nr = rows.size();
  std::vector<std::string> classNames;
  std::vector<std::vector<ClassScore>> perClass(nr);
  std::vector<double> splitsPerRow(nr, 0.0), splitSeconds(nr, 0.0);
  const auto newClass = [&](const std::string& name) {
    classNames.push_back(name);
    for (auto& c : perClass) c.emplace_back();
  };
  const int shapes = forEachLabelledShape(args, newClass, [&](const ShapeEntry& e, const std::vector<int>& truth) {
    const ShapeSegments first = segmentShape(e.mesh);
    for (std::size_t r = 0; r < nr; ++r) {
      ShapeSegments seg = rows[r].split ? first : resegmentShape(e.mesh, first, rows[r].base);
      int splits = 0;
      if (rows[r].split) {
        const std::vector<double> share = majorityShares(e.mesh, first.segments, truth);
        const auto t0 = std::chrono::steady_clock::now();
        for (int s = 0; s < first.count; ++s)
          if (share[static_cast<std::size_t>(s)] < 0.9) {
            seg = splitSegment(e.mesh, seg, s, rows[r].splitOptions);
            ++splits;
          }
        splitSeconds[r] += bench::secondsSince(t0);
      }
      ShapeScore sc = score(e.mesh, seg.segments, truth);
      sc.clicks += splits;
      if (sc.clicksTo90 > 0) sc.clicksTo90 += splits;
      splitsPerRow[r] += splits;
      perClass[r].back().add(sc);
    }
  });
  std::printf("partscope-bench-segments --part split: %d shapes in %zu classes of %s\n\n", shapes, classNames.size(),
              args.data.string().c_str());
  std::printf("%-34s | %-10s | %-44s | %-44s\n", "setting", "splits", "dev half: clicks, ceiling %, to 90% (reached %)",
              "held-out half: clicks, ceiling %, to 90% (reached %)");
  std::vector<HalfScore> dev(nr), held(nr);
  for (std::size_t r = 0; r < nr; ++r) {
    dev[r] = half(perClass[r], classNames, true);
    held[r] = half(perClass[r], classNames, false);
    std::printf("%-34s | %4.2f/shape | %s\n", rows[r].name.c_str(), splitsPerRow[r] / std::max(1, shapes),
                halfColumns(dev[r], held[r]).c_str());
  }
  int chosen = -1;
  for (std::size_t r = 1; r < nr; ++r) {
    if (!rows[r].split || dev[r].clicks > dev[finer].clicks) continue;
    if (chosen < 0 || dev[r].ceiling > dev[chosen].ceiling ||
        (dev[r].ceiling == dev[chosen].ceiling && dev[r].clicks < dev[chosen].clicks))
      chosen = static_cast<int>(r);
  }
  if (chosen < 0) {
    std::printf("\nno split setting is within the uniformly finer setting's dev clicks (%.1f)\n", dev[finer].clicks);
  } else {
    std::printf(
        "\nrule: highest dev ceiling with dev clicks <= %.1f (uniformly finer) -> %s (%.3f s of splits per "
        "shape)\n",
        dev[finer].clicks, rows[static_cast<std::size_t>(chosen)].name.c_str(),
        splitSeconds[static_cast<std::size_t>(chosen)] / std::max(1, shapes));
    std::printf("\nper class (chosen split | no split | uniformly finer): clicks, ceiling %%\n");
    for (std::size_t c = 0; c < classNames.size(); ++c) {
      std::printf("%-10s %-8s", classNames[c].c_str(), kDevClasses.count(classNames[c]) ? "dev" : "held-out");
      for (int r : {chosen, 0, finer}) {
        const ClassScore& k = perClass[static_cast<std::size_t>(r)][c];
        std::printf(" | %6.1f %6.2f", k.meanClicks(), k.meanCeiling());
      }
      std::printf("\n");
    }
  }
  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    const ShapeSegments r = segmentShape(fine);
    std::vector<int> size(static_cast<std::size_t>(r.count), 0);
    for (int s : r.segments) ++size[static_cast<std::size_t>(s)];
    const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    const SegmentSplitOptions o =
        chosen < 0 ? SegmentSplitOptions{} : rows[static_cast<std::size_t>(chosen)].splitOptions;
    const auto t0 = std::chrono::steady_clock::now();
    const ShapeSegments split = splitSegment(fine, r, largest, o);
    std::printf(
        "\nsplitSegment on %s subdivided 2 x (%d faces): its largest segment (%d faces) into %d pieces in "
        "%.2f s\n",
        args.big.filename().string().c_str(), fine.numFaces(), size[static_cast<std::size_t>(largest)],
        split.count - r.count + 1, bench::secondsSince(t0));
  }
  return 0;
}

// The simulated annotator of --part similar on one shape: clicks to every segment right and to 90% of the labelled
// area (-1: not reached). similar empty = plain clicks only.
struct SimilarClicks {
  int toCeiling = 0, to90 = -1;
};
SimilarClicks annotateWithSimilar(const std::vector<std::map<int, double>>& areas,
                                  const std::vector<std::vector<int>>& similar) {
  const std::size_t n = areas.size();
  std::vector<int> majority(n, -1), label(n, -1);
  std::vector<double> gain(n, 0.0);
  double total = 0.0;
  for (std::size_t s = 0; s < n; ++s)
    for (const auto& [l, a] : areas[s]) {
      total += a;
      if (a > gain[s]) {
        gain[s] = a;
        majority[s] = l;
      }
    }
  auto rightArea = [&] {
    double r = 0.0;
    for (std::size_t s = 0; s < n; ++s)
      if (label[s] >= 0)
        if (auto it = areas[s].find(label[s]); it != areas[s].end()) r += it->second;
    return r;
  };
  SimilarClicks c;
  for (;;) {
    int next = -1;  // the wrong segment whose majority label covers the most area (ties: the lower id)
    for (std::size_t s = 0; s < n; ++s)
      if (majority[s] >= 0 && label[s] != majority[s] && (next < 0 || gain[s] > gain[static_cast<std::size_t>(next)]))
        next = static_cast<int>(s);
    if (next < 0) break;
    const bool wasUnlabelled = label[static_cast<std::size_t>(next)] < 0;
    label[static_cast<std::size_t>(next)] = majority[static_cast<std::size_t>(next)];
    if (wasUnlabelled && !similar.empty())
      for (int t : similar[static_cast<std::size_t>(next)])
        if (label[static_cast<std::size_t>(t)] < 0)
          label[static_cast<std::size_t>(t)] = label[static_cast<std::size_t>(next)];
    ++c.toCeiling;
    if (c.to90 < 0 && rightArea() >= 0.9 * total) c.to90 = c.toCeiling;
  }
  return c;
}

int similarPart(const bench::DatasetBenchArgs& args) {
  // The grid, then one row outside the rule: every unlabelled segment is "like" (a Ctrl+click labels all of them), the
  // baseline that any threshold must beat for the likeness to matter.
  const std::vector<double> thresholds{0.05, 0.10, 0.15, 0.20, 0.30, 0.40, 1e9};
  const std::size_t grid = thresholds.size() - 1;
  const std::size_t nr = thresholds.size() + 1;  // row 0: plain clicks
  std::vector<std::string> classNames;
  // Per row and class, as the other parts score (clicks = clicks to the ceiling; the ceiling is not used here); and the
  // similar segments per segment.
  std::vector<std::vector<ClassScore>> sums(nr);
  std::vector<double> likePerSegment(nr, 0.0);
  double segmentsSeen = 0.0, seconds = 0.0;
  const int shapes = forEachLabelledShape(
      args,
      [&](const std::string& name) {
        classNames.push_back(name);
        for (auto& r : sums) r.emplace_back();
      },
      [&](const ShapeEntry& e, const std::vector<int>& truth) {
        const ShapeSegments seg = segmentShape(e.mesh);
        const std::vector<std::map<int, double>> areas = truthAreas(e.mesh, seg.segments, truth);
        segmentsSeen += seg.count;
        for (std::size_t r = 0; r < nr; ++r) {
          std::vector<std::vector<int>> like;
          if (r > 0) {
            SimilarSegmentOptions o;
            o.maxDissimilarity = thresholds[r - 1];
            const auto t0 = std::chrono::steady_clock::now();
            like = similarSegments(e.mesh, seg, o);
            seconds += bench::secondsSince(t0);
            for (const auto& v : like) likePerSegment[r] += static_cast<double>(v.size());
          }
          const SimilarClicks c = annotateWithSimilar(areas, like);
          sums[r].back().add({c.toCeiling, 0.0, c.to90});
        }
      });
  std::printf("partscope-bench-segments --part similar: %d shapes in %zu classes of %s (%.1f segments per shape)\n\n",
              shapes, classNames.size(), args.data.string().c_str(), segmentsSeen / std::max(1, shapes));
  std::printf("%-28s | %-14s | %-31s | %-31s\n", "clicks", "like/segment", "dev: to ceiling, to 90%",
              "held-out: to ceiling, to 90%");
  int chosen = -1;
  double chosenClicks = 0.0;
  for (std::size_t r = 0; r < nr; ++r) {
    char name[64];
    if (r == 0)
      std::snprintf(name, sizeof name, "plain clicks only");
    else if (r > grid)
      std::snprintf(name, sizeof name, "Ctrl+click, every segment");
    else
      std::snprintf(name, sizeof name, "Ctrl+click, eq. 4.3 <= %.2f", thresholds[r - 1]);
    const HalfScore dev = half(sums[r], classNames, true), held = half(sums[r], classNames, false);
    std::printf("%-28s | %14.2f | %14.1f %14.1f | %14.1f %14.1f\n", name,
                likePerSegment[r] / std::max(1.0, segmentsSeen), dev.clicks, dev.clicksTo90, held.clicks,
                held.clicksTo90);
    if (r > 0 && r <= grid && (chosen < 0 || dev.clicks < chosenClicks)) {
      chosen = static_cast<int>(r);
      chosenClicks = dev.clicks;
    }
  }
  std::printf("\nrule: fewest dev clicks to the ceiling -> %.2f (similarSegments: %.4f s per shape over the grid)\n",
              thresholds[static_cast<std::size_t>(chosen) - 1], seconds / std::max(1, shapes) / (nr - 1));
  std::printf("\nper class (plain | chosen): clicks to the ceiling, to 90%%\n");
  for (std::size_t c = 0; c < classNames.size(); ++c) {
    std::printf("%-10s %-8s", classNames[c].c_str(), kDevClasses.count(classNames[c]) ? "dev" : "held-out");
    for (std::size_t r : {std::size_t{0}, static_cast<std::size_t>(chosen)}) {
      const ClassScore& k = sums[r][c];
      std::printf(" | %6.1f ", k.meanClicks());
      if (k.reached > 0)
        std::printf("%6.1f", k.meanClicksTo90());
      else
        std::printf("     -");  // no shape of the class reaches 90%
    }
    std::printf("\n");
  }
  if (fs::exists(args.big)) {
    const Mesh fine = bench::subdivideMidpoints(bench::subdivideMidpoints(readMesh(args.big)));
    const ShapeSegments r = segmentShape(fine);
    SimilarSegmentOptions o;
    o.maxDissimilarity = thresholds[static_cast<std::size_t>(chosen) - 1];
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::vector<int>> like = similarSegments(fine, r, o);
    std::size_t pairs = 0;
    for (const auto& v : like) pairs += v.size();
    std::printf("\nsimilarSegments on %s subdivided 2 x (%d faces, %d segments): %.2f s, %zu similar pairs\n",
                args.big.filename().string().c_str(), fine.numFaces(), r.count, bench::secondsSince(t0), pairs / 2);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bench::DatasetBenchArgs args;
  std::string part;
  if (!bench::parseDatasetBenchArgs(argc, argv, args, [&](const std::string& a, const char* v) {
        if (a != "--part") return false;
        part = v;
        return true;
      }))
    return 1;
  if (part == "split") return splitPart(args);
  if (part == "similar") return similarPart(args);
  if (!part.empty()) {
    std::fprintf(stderr, "unknown part %s (split, similar, or none for the segmentation grid)\n", part.c_str());
    return 1;
  }

  std::vector<Setting> settings;
  settings.push_back({"fill 30 deg", true, {}});
  {
    Setting ref{"coseg (0.12, 3%, <= 30)", false, {}};
    ref.options.bandwidth = 0.12;
    ref.options.minSegmentArea = 0.03;
    ref.options.maxSegments = 30;
    settings.push_back(ref);
  }
  const int reference = 1;
  for (double bw : {0.06, 0.09, 0.12})
    for (double minArea : {0.01, 0.03}) {
      char name[64];
      std::snprintf(name, sizeof name, "%.2f, %.0f%%, <= 50", bw, 100.0 * minArea);
      Setting s{name, false, {}};
      s.options.bandwidth = bw;
      s.options.minSegmentArea = minArea;
      s.options.maxSegments = 50;
      settings.push_back(s);
    }
  const std::size_t ns = settings.size();

  std::vector<std::string> classNames;
  std::vector<std::vector<ClassScore>> perClass(ns);  // [setting][class]
  double firstSeconds = 0.0, otherSeconds = 0.0;
  const auto newClass = [&](const std::string& name) {
    classNames.push_back(name);
    for (auto& c : perClass) c.emplace_back();
  };
  const int shapes = forEachLabelledShape(args, newClass, [&](const ShapeEntry& e, const std::vector<int>& truth) {
    const auto t0 = std::chrono::steady_clock::now();
    const ShapeSegments first = segmentShape(e.mesh);  // the descriptors (and the default setting's segments)
    firstSeconds += bench::secondsSince(t0);
    for (std::size_t s = 0; s < ns; ++s) {
      const auto t1 = std::chrono::steady_clock::now();
      const std::vector<int> seg =
          settings[s].fill ? fillRegions(e.mesh) : resegmentShape(e.mesh, first, settings[s].options).segments;
      if (static_cast<int>(s) == reference) otherSeconds += bench::secondsSince(t1);
      perClass[s].back().add(score(e.mesh, seg, truth));
    }
  });

  std::printf("partscope-bench-segments: %d shapes in %zu classes of %s\n", shapes, classNames.size(),
              args.data.string().c_str());
  std::printf(
      "time per shape: segmentShape (the descriptors and the default segments) %.3f s, another setting from "
      "its descriptors (resegmentShape, the reference setting) %.3f s\n\n",
      firstSeconds / std::max(1, shapes), otherSeconds / std::max(1, shapes));
  std::printf("%-26s | %-44s | %-44s\n", "setting", "dev half: clicks, ceiling %, to 90% (reached %)",
              "held-out half: clicks, ceiling %, to 90% (reached %)");
  std::vector<HalfScore> dev(ns), held(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    dev[s] = half(perClass[s], classNames, true);
    held[s] = half(perClass[s], classNames, false);
    std::printf("%-26s | %s\n", settings[s].name.c_str(), halfColumns(dev[s], held[s]).c_str());
  }
  // The pre-registered rule, over the mean-shift settings of the grid (not the fill, not the reference row itself
  // unless it is in the grid).
  int chosen = -1;
  for (std::size_t s = 2; s < ns; ++s) {
    if (dev[s].clicks > 1.5 * dev[reference].clicks) continue;
    if (chosen < 0 || dev[s].ceiling > dev[chosen].ceiling ||
        (dev[s].ceiling == dev[chosen].ceiling && dev[s].clicks < dev[chosen].clicks))
      chosen = static_cast<int>(s);
  }
  if (fs::exists(args.big)) {
    Mesh fine = readMesh(args.big);
    for (int level = 1; level <= 2; ++level) {
      fine = bench::subdivideMidpoints(fine);
      std::string stages;
      double last = 0.0;
      const auto t0 = std::chrono::steady_clock::now();
      const RunControl control(
          [&](double fraction, std::string_view stage) {
            const double t = bench::secondsSince(t0);
            if (fraction >= 0.8 && last < 0.8) stages = " (descriptors " + std::to_string(t).substr(0, 5) + " s)";
            last = fraction;
          },
          nullptr, std::chrono::milliseconds(0));  // every report: the 80% mark must not be throttled away
      const ShapeSegments r = segmentShape(fine, {}, control);
      const double seconds = bench::secondsSince(t0);
      ShapeSegmentOptions smaller;
      smaller.minSegmentArea = 0.01;
      const auto t1 = std::chrono::steady_clock::now();
      const ShapeSegments again = resegmentShape(fine, r, smaller);
      std::printf(
          "segmentShape on %s subdivided %d x: %d faces, %d segments in %.2f s%s; at the smallest segment 1%% "
          "from its descriptors (resegmentShape) %d segments in %.2f s\n",
          args.big.filename().string().c_str(), level, fine.numFaces(), r.count, seconds, stages.c_str(), again.count,
          bench::secondsSince(t1));
    }
  }
  if (chosen < 0) {
    std::printf("\nno setting of the grid is within 1.5 x the reference's dev clicks (%.1f)\n", dev[reference].clicks);
    return 0;
  }
  std::printf("\nrule: highest dev ceiling with dev clicks <= 1.5 x %.1f = %.1f -> %s\n", dev[reference].clicks,
              1.5 * dev[reference].clicks, settings[static_cast<std::size_t>(chosen)].name.c_str());
  std::printf("\nper class (chosen setting | reference | fill): clicks, ceiling %%, clicks to 90%% (reached %%)\n");
  for (std::size_t c = 0; c < classNames.size(); ++c) {
    std::printf("%-10s %-8s", classNames[c].c_str(), kDevClasses.count(classNames[c]) ? "dev" : "held-out");
    for (int s : {chosen, reference, 0}) {
      const ClassScore& k = perClass[static_cast<std::size_t>(s)][c];
      if (k.reached > 0)
        std::printf(" | %6.1f %6.2f %5.1f (%5.1f)", k.meanClicks(), k.meanCeiling(), k.meanClicksTo90(),
                    k.reachedShare());
      else
        std::printf(" | %6.1f %6.2f     - (  0.0)", k.meanClicks(), k.meanCeiling());
    }
    std::printf("\n");
  }
  return 0;
}
