// partscope-cli partial / eval partial / eval retrieval: bilateral maps for partial matching
// (thesis chapter 5): point correspondence between two shapes, its error against ground truth
// (eq. 5.4, Figure 5.8), and shape retrieval with signatures of bilateral maps (eq. 5.5, Table 5.1).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <tbb/parallel_for.h>
#include <vector>

#include "cli.h"
#include "mesh/mesh_io.h"
#include "methods/partial/bilateral.h"
#include "methods/partial/partial_eval.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A ground-truth vertex map: one 0-based vertex id of B per line, one line per vertex of A.
std::vector<int> readVertexMap(const fs::path& path, int verticesA, int verticesB) {
  std::ifstream in(path);
  if (!in) throw IoError(path.string(), "cannot open the vertex map");
  std::vector<int> map;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ss(line);
    long long v = 0;
    std::string rest;
    if (!(ss >> v) || (ss >> rest)) {  // one whole number per line ("3 4" and "1.5" are not vertex ids)
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      throw IoError(path.string(), "not a vertex id: '" + line + "'", lineNo);
    }
    if (v < 0 || v >= verticesB)
      throw IoError(path.string(),
                    "vertex " + std::to_string(v) + " out of range (the second mesh has " + std::to_string(verticesB) +
                        " vertices)",
                    lineNo);
    map.push_back(static_cast<int>(v));
  }
  if (static_cast<int>(map.size()) != verticesA)
    throw IoError(path.string(), std::to_string(map.size()) + " entries for " + std::to_string(verticesA) +
                                     " vertices of the first mesh");
  return map;
}

PartialMatchOptions matchOptionsFrom(const Args& args) {
  PartialMatchOptions o;
  o.descriptor = choice<PartialMatchOptions::Descriptor>(args, "descriptor", "bilateral",
                                                         {{"bilateral", PartialMatchOptions::Descriptor::Bilateral},
                                                          {"geodesic", PartialMatchOptions::Descriptor::GeodesicMap}});
  o.geodesicExtent = args.doubleValue("extent", o.geodesicExtent);
  o.features = args.int32Value("features", o.features);
  o.map.width = args.doubleValue("width", o.map.width);
  o.map.bins = args.int32Value("bins", o.map.bins);
  o.seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  if (o.features < 3) throw UsageError("--features must be >= 3");
  if (!(o.geodesicExtent > 0.0 && o.geodesicExtent <= 1.0)) throw UsageError("--extent must be in (0, 1]");
  if (!(o.map.width > 0.0)) throw UsageError("--width must be > 0");
  if (o.map.bins < 1) throw UsageError("--bins must be >= 1");
  return o;
}

struct ErrorSummary {
  std::size_t matches = 0;
  double mean = 0.0, p70 = 0.0;
  std::vector<double> thresholds{0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5};
  std::vector<double> within;  // fraction of matches with error <= threshold
};

ErrorSummary summarise(std::vector<double> errors) {
  errors.erase(std::remove_if(errors.begin(), errors.end(), [](double e) { return !std::isfinite(e); }), errors.end());
  ErrorSummary s;
  s.matches = errors.size();
  s.within.assign(s.thresholds.size(), 0.0);
  if (errors.empty()) return s;
  std::sort(errors.begin(), errors.end());
  s.mean = std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size();
  // The error below which 70% of the matches lie (the thesis quotes this point of Figure 5.8).
  s.p70 = errors[std::min(errors.size() - 1, static_cast<std::size_t>(std::ceil(0.7 * errors.size())) - 1)];
  for (std::size_t k = 0; k < s.thresholds.size(); ++k)
    s.within[k] =
        static_cast<double>(std::upper_bound(errors.begin(), errors.end(), s.thresholds[k]) - errors.begin()) /
        errors.size();
  return s;
}

nlohmann::json summaryJson(const ErrorSummary& s) {
  nlohmann::json w = nlohmann::json::object();
  for (std::size_t k = 0; k < s.thresholds.size(); ++k) {
    char key[16];
    std::snprintf(key, sizeof key, "%.2f", s.thresholds[k]);
    w[key] = s.within[k];
  }
  return {{"matches", s.matches}, {"mean_error", s.mean}, {"error_at_70_percent", s.p70}, {"fraction_within", w}};
}

nlohmann::json matchJson(const PartialMatchResult& r, const std::vector<double>* errors) {
  nlohmann::json m = nlohmann::json::array();
  for (std::size_t k = 0; k < r.matches.size(); ++k) {
    const PointMatch& p = r.matches[k];
    nlohmann::json e = {{"face_a", p.faceA}, {"face_b", p.faceB}, {"votes", p.votes}, {"consistency", p.consistency}};
    if (errors) e["error"] = std::isfinite((*errors)[k]) ? nlohmann::json((*errors)[k]) : nlohmann::json();
    m.push_back(e);
  }
  return m;
}

int runPartial(const Args& args) {
  args.rejectUnknown({"out", "descriptor", "extent", "features", "width", "bins", "seed", "truth", "json"});
  const fs::path pa = args.positional(0, "MESH_A"), pb = args.positional(1, "MESH_B");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE.json is required");
  const PartialMatchOptions o = matchOptionsFrom(args);
  std::vector<std::string> inputs{pa.string(), pb.string()};
  if (const auto t = args.value("truth")) inputs.push_back(*t);
  rejectOutputOverInputs("--out", *out, inputs);
  const auto t0 = Clock::now();
  const Mesh a = readMesh(pa), b = readMesh(pb);
  const PartialMatchResult r = matchPartial(a, b, o);
  nlohmann::json j = {
      {"mesh_a", pa.string()},
      {"mesh_b", pb.string()},
      {"descriptor", o.descriptor == PartialMatchOptions::Descriptor::Bilateral ? "bilateral" : "geodesic"},
      {"features", o.features},
      {"bins", o.map.bins},
      {"width", o.map.width},
      {"extent", o.geodesicExtent},
      {"alpha", o.alpha},
      {"seed", o.seed},
      {"features_a", r.featuresA.faces},
      {"features_b", r.featuresB.faces},
      {"candidates", r.candidates.size()},
      {"descriptor_seconds", r.descriptorSeconds},
      {"match_seconds", r.matchSeconds}};
  std::vector<double> errors;
  if (const auto truth = args.value("truth")) {
    const std::vector<int> map = readVertexMap(*truth, a.numVertices(), b.numVertices());
    errors = matchErrors(a, b, r, map);
    j["truth"] = *truth;
    j["summary"] = summaryJson(summarise(errors));
  }
  j["matches"] = matchJson(r, args.value("truth") ? &errors : nullptr);
  j["seconds"] = since(t0);
  writeTextFileAtomically(*out, j.dump(2) + "\n");
  if (args.flag("json")) {
    printJson(j.dump());
  } else {
    std::printf("%zu matches (%zu candidates) between %s and %s in %.2f s; written to %s\n", r.matches.size(),
                r.candidates.size(), pa.filename().string().c_str(), pb.filename().string().c_str(), since(t0),
                out->c_str());
    if (j.contains("summary"))
      std::printf("  mean error %.3f, 70%% of matches within %.3f (units sqrt(area))\n",
                  j["summary"]["mean_error"].get<double>(), j["summary"]["error_at_70_percent"].get<double>());
  }
  return 0;
}

// Share of the sorted errors at or below x.
double shareWithin(const std::vector<double>& sorted, double x) {
  return sorted.empty() ? 0.0
                        : static_cast<double>(std::upper_bound(sorted.begin(), sorted.end(), x) - sorted.begin()) /
                              static_cast<double>(sorted.size());
}

// --csv FILE: error threshold 0 .. 0.6 (step 0.01) and the percentage of matches within it, one
// column per curve. --svg FILE: the same as a plot (solid lines: complete, dashed: cut).
void writeCurves(const Args& args, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& curves) {
  constexpr int kSteps = 60;
  constexpr double kStep = 0.01;
  if (const auto csv = args.value("csv")) {
    std::ostringstream o;
    o << "error";
    for (const std::string& n : names) o << ",\"" << n << "\"";
    o << "\n";
    for (int k = 0; k <= kSteps; ++k) {
      o << k * kStep;
      for (const auto& c : curves) o << "," << 100.0 * shareWithin(c, k * kStep);
      o << "\n";
    }
    writeTextFileAtomically(*csv, o.str());
  }
  if (const auto svg = args.value("svg")) {
    const int W = 760, H = 460, L = 60, R = 250, T = 30, B = 50;
    auto px = [&](double x) { return L + (W - L - R) * x / (kSteps * kStep); };
    auto py = [&](double y) { return H - B - (H - T - B) * y / 100.0; };
    const char* colours[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4", "#42d4f4"};
    std::ostringstream o;
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
    for (int k = 0; k <= 6; ++k) {
      const double x = px(k * 0.1);
      o << "<line x1='" << x << "' y1='" << py(0) << "' x2='" << x << "' y2='" << py(100)
        << "' stroke='#ddd'/><text x='" << x - 8 << "' y='" << py(0) + 16 << "'>" << k * 0.1 << "</text>\n";
    }
    for (int k = 0; k <= 5; ++k) {
      const double y = py(20.0 * k);
      o << "<line x1='" << px(0) << "' y1='" << y << "' x2='" << px(kSteps * kStep) << "' y2='" << y
        << "' stroke='#ddd'/><text x='" << L - 34 << "' y='" << y + 4 << "'>" << 20 * k << "%</text>\n";
    }
    o << "<text x='" << L << "' y='" << H - 12 << "'>geodesic error / sqrt(area) (eq. 5.4)</text>\n";
    o << "<text x='" << L << "' y='18'>share of matches with at most that error</text>\n";
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const bool cut = names[c].rfind("cut", 0) == 0;
      const char* colour = colours[(c % (curves.size() / 2 > 0 ? curves.size() / 2 : 1)) % 6];
      o << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << (c % 6 == 0 ? 2.5 : 1.5) << "'"
        << (cut ? " stroke-dasharray='6,4'" : "") << " points='";
      for (int k = 0; k <= kSteps; ++k)
        o << px(k * kStep) << "," << py(100.0 * shareWithin(curves[c], k * kStep)) << " ";
      o << "'/>\n";
      const double ly = T + 16.0 * static_cast<double>(c);
      o << "<line x1='" << W - R + 10 << "' y1='" << ly << "' x2='" << W - R + 40 << "' y2='" << ly << "' stroke='"
        << colour << "' stroke-width='2'" << (cut ? " stroke-dasharray='6,4'" : "") << "/><text x='" << W - R + 46
        << "' y='" << ly + 4 << "'>" << names[c] << "</text>\n";
    }
    o << "</svg>\n";
    writeTextFileAtomically(*svg, o.str());
  }
}

// One benchmark pair: A complete, B complete or with a part cut away, ground truth A -> B.
struct BenchPair {
  std::string name;
  const Mesh* a = nullptr;
  Mesh b;
  std::vector<int> truth;  // vertex of A -> vertex of B
};

int runEvalPartial(const Args& args) {
  args.rejectUnknown({"data", "pairs", "cut", "features", "seed", "json", "csv", "svg"});
  const fs::path data = args.valueOr("data", "../shared/data/misc/tosca-pyfm");
  const int maxPairs = args.int32Value("pairs", 30);
  const double cutFraction = args.doubleValue("cut", 0.15);
  const int features = args.int32Value("features", 50);
  const std::uint64_t seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  if (maxPairs < 1) throw UsageError("--pairs must be >= 1");
  if (!(cutFraction > 0.0 && cutFraction < 1.0)) throw UsageError("--cut must be in (0, 1)");
  const fs::path camel = data / "camel_gallop";
  if (!fs::is_directory(camel / "maps")) throw IoError(camel.string(), "no camel_gallop/maps folder here (see --data)");
  const auto t0 = Clock::now();
  // The ten poses and the maps between them ("A_to_B", 1-based pose numbers).
  std::vector<Mesh> poses;
  for (int k = 1; k <= 10; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "camel-gallop-%02d.off", k);
    poses.push_back(readMesh(camel / name));
  }
  std::vector<std::pair<int, int>> mapPairs;
  for (const auto& e : fs::directory_iterator(camel / "maps")) {
    const std::string n = e.path().filename().string();
    const auto us = n.find("_to_");
    if (us == std::string::npos) continue;
    mapPairs.emplace_back(std::stoi(n.substr(0, us)), std::stoi(n.substr(us + 4)));
  }
  std::sort(mapPairs.begin(), mapPairs.end());
  if (static_cast<int>(mapPairs.size()) > maxPairs) mapPairs.resize(static_cast<std::size_t>(maxPairs));
  std::vector<BenchPair> full, partial;
  for (const auto& [x, y] : mapPairs) {
    const Mesh& A = poses[static_cast<std::size_t>(x - 1)];
    const Mesh& B = poses[static_cast<std::size_t>(y - 1)];
    const std::vector<int> map = readVertexMap(camel / "maps" / (std::to_string(x) + "_to_" + std::to_string(y)),
                                               A.numVertices(), B.numVertices());
    const std::string name = std::to_string(x) + "->" + std::to_string(y);
    full.push_back({name, &A, B, map});
    // The cut depends on the target pose and the seed only (same part for every descriptor).
    PartialCut cut = cutGeodesicBall(B, cutFraction, seed + static_cast<std::uint64_t>(y));
    partial.push_back({name + " (cut)", &A, std::move(cut.mesh), composeVertexMaps(map, cut.vertexMap)});
  }
  // Descriptors: the bilateral map and the single-point geodesic map at the thesis's five scales.
  struct Variant {
    std::string name;
    PartialMatchOptions options;
  };
  std::vector<Variant> variants;
  {
    PartialMatchOptions o;
    o.features = features;
    o.seed = seed;
    variants.push_back({"bilateral", o});
    for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
      PartialMatchOptions g = o;
      g.descriptor = PartialMatchOptions::Descriptor::GeodesicMap;
      g.geodesicExtent = e;
      char n[32];
      std::snprintf(n, sizeof n, "geodesic map %.0f%%", 100 * e);
      variants.push_back({n, g});
    }
  }
  nlohmann::json report = {{"data", data.string()},
                           {"pairs", full.size()},
                           {"cut_fraction", cutFraction},
                           {"features", features},
                           {"seed", seed}};
  nlohmann::json sets = nlohmann::json::object();
  // Figure 5.8 curves: per set and descriptor, the sorted finite errors.
  std::vector<std::string> curveNames;
  std::vector<std::vector<double>> curves;
  for (int s = 0; s < 2; ++s) {
    const std::vector<BenchPair>& pairs = s == 0 ? full : partial;
    nlohmann::json setJson = nlohmann::json::object();
    // Feature points once per shape (the same points for every descriptor, as in the thesis).
    std::vector<FeatureSet> fa(pairs.size()), fb(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      fa[k] = sampleFeaturePoints(*pairs[k].a, features, seed);
      fb[k] = sampleFeaturePoints(pairs[k].b, features, seed);
    }
    for (const Variant& v : variants) {
      const auto tv = Clock::now();
      std::vector<double> errors;
      double descSeconds = 0.0;
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const PartialMatchResult r = matchPartial(*pairs[k].a, fa[k], pairs[k].b, fb[k], v.options);
        descSeconds += r.descriptorSeconds;
        const std::vector<double> e = matchErrors(*pairs[k].a, pairs[k].b, r, pairs[k].truth);
        errors.insert(errors.end(), e.begin(), e.end());
      }
      const ErrorSummary sum = summarise(errors);
      std::vector<double> finite;
      for (double e : errors)
        if (std::isfinite(e)) finite.push_back(e);
      std::sort(finite.begin(), finite.end());
      curveNames.push_back(std::string(s == 0 ? "complete" : "cut") + ": " + v.name);
      curves.push_back(std::move(finite));
      nlohmann::json vj = summaryJson(sum);
      vj["seconds"] = since(tv);
      vj["descriptor_seconds"] = descSeconds;
      setJson[v.name] = vj;
      if (!args.flag("json"))
        std::printf("%-9s %-18s matches %5zu  mean %.3f  70%% within %.3f  <=0.1: %5.1f%%  <=0.25: %5.1f%%  (%.1f s)\n",
                    s == 0 ? "complete" : "cut", v.name.c_str(), sum.matches, sum.mean, sum.p70, 100 * sum.within[1],
                    100 * sum.within[4], since(tv));
    }
    sets[s == 0 ? "complete" : "cut"] = setJson;
  }
  report["results"] = sets;
  report["seconds"] = since(t0);
  writeCurves(args, curveNames, curves);
  if (args.flag("json")) printJson(report.dump());
  return 0;
}

// Retrieval over a folder of class folders (e.g. labeledDb): every shape is a query against all
// the other complete shapes, once complete and once with a part cut away.
int runEvalRetrieval(const Args& args) {
  args.rejectUnknown({"features", "cut", "per-class", "seed", "json"});
  const fs::path root = args.positional(0, "DIR");
  const int features = args.int32Value("features", 20);
  const double cutFraction = args.doubleValue("cut", 0.15);
  const int perClass = args.int32Value("per-class", 1000000);
  const std::uint64_t seed = static_cast<std::uint64_t>(args.intValue("seed", 1));
  if (features < 2) throw UsageError("--features must be >= 2");
  if (!(cutFraction > 0.0 && cutFraction < 1.0)) throw UsageError("--cut must be in (0, 1)");
  if (perClass < 2) throw UsageError("--per-class must be >= 2");
  if (!fs::is_directory(root)) throw IoError(root.string(), "not a folder");
  const auto t0 = Clock::now();
  struct Shape {
    std::string name;
    int cls = 0;
    Mesh mesh, cut;
  };
  std::vector<Shape> shapes;
  std::vector<std::string> classes;
  std::vector<fs::path> classDirs;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory()) classDirs.push_back(e.path());
  std::sort(classDirs.begin(), classDirs.end());
  std::vector<std::string> skipped;
  for (const fs::path& c : classDirs) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(c))
      if (e.is_regular_file()) {
        try {
          meshFormatFromPath(e.path());
          files.push_back(e.path());
        } catch (const IoError&) {
        }
      }
    std::sort(files.begin(), files.end());
    if (static_cast<int>(files.size()) > perClass) files.resize(static_cast<std::size_t>(perClass));
    int added = 0;
    for (const fs::path& f : files) {
      try {
        Shape s;
        s.name = c.filename().string() + "/" + f.filename().string();
        s.cls = static_cast<int>(classes.size());
        s.mesh = readMesh(f);
        s.cut = cutGeodesicBall(s.mesh, cutFraction, seed).mesh;
        shapes.push_back(std::move(s));
        ++added;
      } catch (const std::exception& ex) {
        skipped.push_back(f.string() + ": " + ex.what());
      }
    }
    if (added > 0) classes.push_back(c.filename().string());
  }
  if (shapes.size() < 2) throw InvalidInput(root.string() + ": fewer than 2 readable shapes in class folders");
  const std::size_t N = shapes.size();
  struct Method {
    std::string name;
    bool bilateral;
  };
  const std::vector<Method> methods{{"bilateral", true}, {"geodesic map 100%", false}};
  nlohmann::json results = nlohmann::json::object();
  for (const Method& m : methods) {
    const auto tm = Clock::now();
    std::vector<ShapeSignature> full(N), cut(N);
    tbb::parallel_for(std::size_t(0), N, std::size_t(1), [&](std::size_t i) {
      if (m.bilateral) {
        full[i] = bilateralSignature(shapes[i].mesh, features, {}, seed);
        cut[i] = bilateralSignature(shapes[i].cut, features, {}, seed);
      } else {
        full[i] = geodesicMapSignature(shapes[i].mesh, features, 1.0, 20, seed);
        cut[i] = geodesicMapSignature(shapes[i].cut, features, 1.0, 20, seed);
      }
    });
    const double sigSeconds = since(tm);
    // Scores: eq. 5.5 of each (complete or cut) query against every other complete shape.
    Eigen::MatrixXd scoreFull = Eigen::MatrixXd::Constant(N, N, std::numeric_limits<double>::infinity());
    Eigen::MatrixXd scoreCut = scoreFull;
    tbb::parallel_for(std::size_t(0), N, std::size_t(1), [&](std::size_t q) {
      for (std::size_t t = 0; t < N; ++t) {
        if (t == q) continue;
        if (t > q) scoreFull(q, t) = signatureDistance(full[q], full[t]);
        scoreCut(q, t) = signatureDistance(cut[q], full[t]);
      }
    });
    for (std::size_t q = 0; q < N; ++q)
      for (std::size_t t = 0; t < q; ++t) scoreFull(q, t) = scoreFull(t, q);
    nlohmann::json mj = nlohmann::json::object();
    for (int kind = 0; kind < 2; ++kind) {
      const Eigen::MatrixXd& S = kind == 0 ? scoreFull : scoreCut;
      int hit3 = 0, hit5 = 0;
      double firstTier = 0.0;
      for (std::size_t q = 0; q < N; ++q) {
        std::vector<std::size_t> order;
        for (std::size_t t = 0; t < N; ++t)
          if (t != q) order.push_back(t);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return S(q, x) < S(q, y); });
        auto hitWithin = [&](std::size_t k) {
          for (std::size_t i = 0; i < std::min(k, order.size()); ++i)
            if (shapes[order[i]].cls == shapes[q].cls) return true;
          return false;
        };
        hit3 += hitWithin(3);
        hit5 += hitWithin(5);
        // First tier (Shilane et al. 2004): share of the class among the first |class| - 1 results.
        std::size_t same = 0;
        for (const Shape& s : shapes) same += s.cls == shapes[q].cls;
        std::size_t good = 0;
        for (std::size_t i = 0; i + 1 < same && i < order.size(); ++i) good += shapes[order[i]].cls == shapes[q].cls;
        firstTier += same > 1 ? static_cast<double>(good) / static_cast<double>(same - 1) : 0.0;
      }
      const double r3 = 100.0 * hit3 / N, r5 = 100.0 * hit5 / N, ft = 100.0 * firstTier / N;
      mj[kind == 0 ? "complete" : "cut"] = {{"top3_hit_rate", r3}, {"top5_hit_rate", r5}, {"first_tier", ft}};
      if (!args.flag("json"))
        std::printf("%-18s %-8s queries %zu  top-3 %.1f%%  top-5 %.1f%%  first tier %.1f%%\n", m.name.c_str(),
                    kind == 0 ? "complete" : "cut", N, r3, r5, ft);
    }
    mj["signature_seconds"] = sigSeconds;
    mj["seconds"] = since(tm);
    results[m.name] = mj;
  }
  nlohmann::json report = {{"folder", root.string()},     {"shapes", N},  {"classes", classes}, {"features", features},
                           {"cut_fraction", cutFraction}, {"seed", seed}, {"skipped", skipped}, {"results", results},
                           {"seconds", since(t0)}};
  if (args.flag("json")) printJson(report.dump());
  for (const auto& s : skipped)
    if (!args.flag("json")) std::printf("  skipped %s\n", s.c_str());
  return 0;
}

PARTSCOPE_CLI_COMMAND(
    "partial",
    "partial MESH_A MESH_B --out FILE.json [--descriptor bilateral|geodesic] [--extent E] "
    "[--features N] [--width W] [--bins B] [--seed N] [--truth VERTEXMAP] [--json]",
    "Point correspondence between two (possibly incomplete) shapes with bilateral maps (thesis ch. 5)", {"json"},
    runPartial);
PARTSCOPE_CLI_COMMAND(
    "eval partial",
    "eval partial [--data DIR] [--pairs N] [--cut F] [--features N] [--seed N] [--csv FILE] [--svg FILE] [--json]",
    "Correspondence error (eq. 5.4) of bilateral vs geodesic maps on the camel poses, complete and cut", {"json"},
    runEvalPartial);
PARTSCOPE_CLI_COMMAND(
    "eval retrieval", "eval retrieval DIR [--features N] [--cut F] [--per-class N] [--seed N] [--json]",
    "Shape retrieval with bilateral-map signatures (eq. 5.5): top-3/top-5 hit rates, complete and cut queries",
    {"json"}, runEvalRetrieval);

}  // namespace
}  // namespace partscope::cli
