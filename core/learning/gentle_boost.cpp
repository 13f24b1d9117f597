// GentleBoost with regression stumps [Friedman, Hastie, Tibshirani 2000, Algorithm 4].
//
// Performance decisions: every feature column is argsorted once before the first round (the field
// notes record a 10x slowdown in an implementation that re-sorted per round); a round is then one
// linear scan per feature with running weighted sums, O(N) per feature, run in parallel over
// features. Each feature's scan is sequential and the per-feature winners are reduced in feature
// order, so the model is bit-identical for any thread count. The scan reads only sorted ids, a
// "values differ" flag and (w, w y) pairs, never the feature values: 30K x 100 x 100 rounds went
// from 10.4 s (gathering values and weights separately) to 4.5 s (2 shared cores, load ~11).
#include "learning/gentle_boost.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <limits>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <string>

#include "util/errors.h"

namespace partscope {
namespace {

constexpr const char* kBinaryMagic = "partscope-gentleboost";
constexpr const char* kMultiMagic = "partscope-gentleboost-multiclass";
constexpr int kFormatVersion = 1;
const std::string kStreamName = "<GentleBoost model>";

void validateOptions(const GentleBoostOptions& o) {
  if (o.rounds < 1) throw InvalidInput("GentleBoost: rounds must be >= 1");
  if (!(o.shrinkage > 0.0 && o.shrinkage <= 1.0)) throw InvalidInput("GentleBoost: shrinkage must be in (0, 1]");
  if (o.maxFeaturesSampled < 0) throw InvalidInput("GentleBoost: maxFeaturesSampled must be >= 0");
}

void validateData(const Eigen::MatrixXd& X, std::size_t numLabels, const std::vector<double>& sampleWeights) {
  if (X.rows() < 1 || X.cols() < 1) throw InvalidInput("GentleBoost: need at least one sample and one feature");
  if (X.rows() >= std::numeric_limits<std::uint32_t>::max()) throw InvalidInput("GentleBoost: too many samples");
  if (numLabels != static_cast<std::size_t>(X.rows()))
    throw InvalidInput("GentleBoost: labels must have one entry per sample (row of X)");
  if (!X.allFinite()) throw InvalidInput("GentleBoost: features must be finite (Inf/NaN found)");
  if (!sampleWeights.empty()) {
    if (sampleWeights.size() != static_cast<std::size_t>(X.rows()))
      throw InvalidInput("GentleBoost: sampleWeights must be empty or one per sample");
    for (double w : sampleWeights)
      if (!std::isfinite(w) || w < 0.0) throw InvalidInput("GentleBoost: sample weights must be finite and >= 0");
  }
}

struct Split {
  double gain = -1.0;        // any real split has gain >= 0
  std::size_t position = 0;  // split between sorted positions position and position + 1
  double left = 0.0, right = 0.0;
  bool valid = false;
};

// A threshold t with a <= t < b, so "x <= t" puts a left and b right.
double thresholdBetween(double a, double b) {
  double t = a / 2.0 + b / 2.0;  // no overflow for huge magnitudes
  if (!(t >= a && t < b)) t = a;
  return t;
}

// Argsorted columns and, per sorted position k, whether a threshold fits between positions k and
// k + 1 (values differ), computed once. The flag array keeps the feature values out of the
// per-round scan: the scan gathers only the (w, w y) pair of each sample.
struct Presorted {
  std::vector<std::vector<std::uint32_t>> order;
  std::vector<std::vector<std::uint8_t>> canSplit;
};

Presorted presort(const Eigen::MatrixXd& X) {
  const int n = static_cast<int>(X.rows()), p = static_cast<int>(X.cols());
  Presorted s;
  s.order.resize(p);
  s.canSplit.resize(p);
  tbb::parallel_for(0, p, [&](int j) {
    std::vector<std::uint32_t>& o = s.order[j];
    o.resize(n);
    std::iota(o.begin(), o.end(), 0u);
    const double* col = X.col(j).data();
    std::stable_sort(o.begin(), o.end(), [col](std::uint32_t a, std::uint32_t b) { return col[a] < col[b]; });
    std::vector<std::uint8_t>& c = s.canSplit[j];
    c.assign(n, 0);
    for (int k = 0; k + 1 < n; ++k) c[k] = col[o[k + 1]] > col[o[k]];
  });
  return s;
}

struct WeightPair {
  double w, wy;
};

// Weighted least-squares stump on one feature: maximises S_l^2 / W_l + S_r^2 / W_r (equivalently
// minimises sum w (y - f)^2) with S = sum w y, W = sum w on each side.
Split bestSplit(const std::vector<std::uint32_t>& order, const std::vector<std::uint8_t>& canSplit,
                const std::vector<WeightPair>& weights, double W, double WY) {
  Split best;
  const std::size_t n = order.size();
  // Sides lighter than this are treated as empty: W - Sw is a difference of sums and its rounding
  // residue must not act as a tiny denominator.
  const double minSide = 1e-12 * W;
  double sw = 0.0, swy = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const WeightPair& e = weights[order[k]];
    sw += e.w;
    swy += e.wy;
    if (!canSplit[k]) continue;  // no threshold separates equal values
    const double wl = sw, wr = W - sw;
    if (wl <= minSide || wr <= minSide) continue;
    const double sr = WY - swy;
    // gain = swy^2 / wl + sr^2 / wr = num / den, compared as num > best * den (den > 0): no
    // division in the inner loop (30K samples x 100 features x 100 rounds: 4.5 s -> 3.2 s).
    const double num = swy * swy * wr + sr * sr * wl, den = wl * wr;
    if (num > best.gain * den) {
      best.gain = num / den;
      best.position = k;
      best.left = std::clamp(swy / wl, -1.0, 1.0);
      best.right = std::clamp(sr / wr, -1.0, 1.0);
      best.valid = true;
    }
  }
  return best;
}

std::vector<double> initialWeights(const std::vector<int>& y, const std::vector<double>& sampleWeights, bool balance) {
  const std::size_t n = y.size();
  std::vector<double> w(n);
  double pos = 0.0, neg = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = sampleWeights.empty() ? 1.0 : sampleWeights[i];
    (y[i] > 0 ? pos : neg) += w[i];
  }
  if (!(pos > 0.0) || !(neg > 0.0)) throw InvalidInput("GentleBoost: both classes need samples with positive weight");
  for (std::size_t i = 0; i < n; ++i) w[i] /= balance ? 2.0 * (y[i] > 0 ? pos : neg) : pos + neg;
  return w;
}

GentleBoostClassifier trainBinary(const Eigen::MatrixXd& X, const std::vector<int>& y, const Presorted& sorted,
                                  const GentleBoostOptions& o, const std::vector<double>& sampleWeights,
                                  std::uint64_t seed, const RunControl& control) {
  const int n = static_cast<int>(X.rows()), p = static_cast<int>(X.cols());
  std::vector<double> w = initialWeights(y, sampleWeights, o.balanceClasses);
  std::vector<WeightPair> weights(n);
  std::vector<int> features(p);
  std::iota(features.begin(), features.end(), 0);
  const int sampled = (o.maxFeaturesSampled > 0 && o.maxFeaturesSampled < p) ? o.maxFeaturesSampled : p;
  std::mt19937_64 rng(seed);
  std::vector<int> round(sampled);
  std::vector<Split> splits(sampled);
  std::vector<RegressionStump> stumps;
  stumps.reserve(o.rounds);

  for (int m = 0; m < o.rounds; ++m) {
    control.checkpoint(m, o.rounds, "GentleBoost");
    if (sampled < p) {
      // Partial Fisher-Yates on a fresh identity permutation: the subset depends on the seed only.
      std::iota(features.begin(), features.end(), 0);
      for (int k = 0; k < sampled; ++k) {
        std::uniform_int_distribution<int> pick(k, p - 1);
        std::swap(features[k], features[pick(rng)]);
      }
      std::copy(features.begin(), features.begin() + sampled, round.begin());
      std::sort(round.begin(), round.end());  // ties resolve to the lowest feature id
    } else {
      std::copy(features.begin(), features.end(), round.begin());
    }
    double W = 0.0, WY = 0.0;
    for (int i = 0; i < n; ++i) {
      weights[i] = {w[i], w[i] * y[i]};
      W += w[i];
      WY += weights[i].wy;
    }
    tbb::parallel_for(tbb::blocked_range<int>(0, sampled), [&](const tbb::blocked_range<int>& r) {
      for (int k = r.begin(); k != r.end(); ++k)
        splits[k] = bestSplit(sorted.order[round[k]], sorted.canSplit[round[k]], weights, W, WY);
    });
    RegressionStump stump;
    const Split* winner = nullptr;
    for (int k = 0; k < sampled; ++k)
      if (splits[k].valid && (winner == nullptr || splits[k].gain > winner->gain)) {
        winner = &splits[k];
        stump.feature = round[k];
      }
    if (winner != nullptr) {
      const std::vector<std::uint32_t>& ord = sorted.order[stump.feature];
      const double* x = X.col(stump.feature).data();
      stump.threshold = thresholdBetween(x[ord[winner->position]], x[ord[winner->position + 1]]);
      stump.left = o.shrinkage * winner->left;
      stump.right = o.shrinkage * winner->right;
    } else {
      // Every sampled feature is constant over the weighted samples: the best stump is the
      // weighted mean (threshold irrelevant as left == right).
      stump.feature = round.front();
      stump.threshold = 0.0;
      stump.left = stump.right = o.shrinkage * std::clamp(WY / W, -1.0, 1.0);
    }
    // Gentle AdaBoost update w_i <- w_i exp(-y_i f(x_i)), renormalised so weights never overflow
    // (|f| <= 1, so one round changes a weight by at most e^2).
    const double* col = X.col(stump.feature).data();
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double f = col[i] <= stump.threshold ? stump.left : stump.right;
      w[i] *= std::exp(-y[i] * f);
      total += w[i];
    }
    if (!(total > 0.0) || !std::isfinite(total)) throw SolverError("GentleBoost: sample weights degenerated");
    for (double& wi : w) wi /= total;
    stumps.push_back(stump);
  }
  control.checkpoint(o.rounds, o.rounds, "GentleBoost");
  return GentleBoostClassifier(p, std::move(stumps));
}

// --- serialisation helpers ---

std::string readToken(std::istream& in, const char* what) {
  std::string token;
  if (!(in >> token)) throw IoError(kStreamName, std::string("unexpected end of input, expected ") + what);
  return token;
}

void expectToken(std::istream& in, const std::string& expected) {
  const std::string token = readToken(in, expected.c_str());
  if (token != expected) throw IoError(kStreamName, "expected '" + expected + "', found '" + token + "'");
}

double readDouble(std::istream& in, const char* what) {
  const std::string token = readToken(in, what);
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || std::isnan(value))
    throw IoError(kStreamName, std::string("malformed number for ") + what + ": '" + token + "'");
  return value;
}

long long readInt(std::istream& in, const char* what, long long lo, long long hi) {
  const std::string token = readToken(in, what);
  char* end = nullptr;
  const long long value = std::strtoll(token.c_str(), &end, 10);
  if (end == token.c_str() || *end != '\0' || value < lo || value > hi)
    throw IoError(kStreamName, std::string("bad ") + what + ": '" + token + "'");
  return value;
}

void writeDouble(std::ostream& out, double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(17);  // max_digits10: strtod reads back the identical double
  s << v;
  out << s.str();
}

}  // namespace

GentleBoostClassifier::GentleBoostClassifier(int numFeatures, std::vector<RegressionStump> stumps)
    : m_numFeatures(numFeatures), m_stumps(std::move(stumps)) {
  if (numFeatures < 1) throw InvalidInput("GentleBoostClassifier: numFeatures must be >= 1");
  for (const RegressionStump& s : m_stumps) {
    if (s.feature < 0 || s.feature >= numFeatures)
      throw InvalidInput("GentleBoostClassifier: stump feature out of range");
    if (std::isnan(s.threshold) || !std::isfinite(s.left) || !std::isfinite(s.right))
      throw InvalidInput("GentleBoostClassifier: stump values must be finite");
  }
}

double GentleBoostClassifier::confidence(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != m_numFeatures)
    throw InvalidInput("GentleBoost: expected " + std::to_string(m_numFeatures) + " features, got " +
                       std::to_string(x.size()));
  double f = 0.0;
  for (const RegressionStump& s : m_stumps) f += x[s.feature] <= s.threshold ? s.left : s.right;
  return f;
}

Eigen::VectorXd GentleBoostClassifier::confidences(const Eigen::MatrixXd& X) const {
  if (X.cols() != m_numFeatures)
    throw InvalidInput("GentleBoost: expected " + std::to_string(m_numFeatures) + " feature columns, got " +
                       std::to_string(X.cols()));
  const Eigen::Index n = X.rows();
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n);
  // Stump-major inside a block of rows: reads one contiguous column per stump.
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1024), [&](const tbb::blocked_range<Eigen::Index>& r) {
    for (const RegressionStump& s : m_stumps) {
      const double* col = X.col(s.feature).data();
      for (Eigen::Index i = r.begin(); i != r.end(); ++i) F[i] += col[i] <= s.threshold ? s.left : s.right;
    }
  });
  return F;
}

void GentleBoostClassifier::save(std::ostream& out) const {
  out << kBinaryMagic << ' ' << kFormatVersion << '\n';
  out << "features " << m_numFeatures << '\n';
  out << "stumps " << m_stumps.size() << '\n';
  for (const RegressionStump& s : m_stumps) {
    out << s.feature << ' ';
    writeDouble(out, s.threshold);
    out << ' ';
    writeDouble(out, s.left);
    out << ' ';
    writeDouble(out, s.right);
    out << '\n';
  }
  out << "end\n";
  if (!out) throw IoError(kStreamName, "write failed");
}

GentleBoostClassifier GentleBoostClassifier::load(std::istream& in) {
  expectToken(in, kBinaryMagic);
  const long long version = readInt(in, "format version", 0, std::numeric_limits<int>::max());
  if (version != kFormatVersion)
    throw IoError(kStreamName, "unsupported GentleBoost format version " + std::to_string(version));
  expectToken(in, "features");
  const int numFeatures = static_cast<int>(readInt(in, "feature count", 1, std::numeric_limits<int>::max()));
  expectToken(in, "stumps");
  const long long count = readInt(in, "stump count", 0, std::numeric_limits<int>::max());
  std::vector<RegressionStump> stumps;
  stumps.reserve(static_cast<std::size_t>(std::min<long long>(count, 1 << 16)));  // untrusted count
  for (long long m = 0; m < count; ++m) {
    RegressionStump s;
    s.feature = static_cast<int>(readInt(in, "stump feature", 0, numFeatures - 1));
    s.threshold = readDouble(in, "stump threshold");
    s.left = readDouble(in, "stump value");
    s.right = readDouble(in, "stump value");
    if (!std::isfinite(s.left) || !std::isfinite(s.right)) throw IoError(kStreamName, "non-finite stump value");
    stumps.push_back(s);
  }
  expectToken(in, "end");
  return GentleBoostClassifier(numFeatures, std::move(stumps));
}

GentleBoostClassifier trainGentleBoost(const Eigen::MatrixXd& X, const std::vector<int>& labels,
                                       const GentleBoostOptions& options, const std::vector<double>& sampleWeights,
                                       const RunControl& control) {
  validateOptions(options);
  validateData(X, labels.size(), sampleWeights);
  for (int l : labels)
    if (l != -1 && l != 1) throw InvalidInput("GentleBoost: binary labels must be -1 or +1");
  const auto order = presort(X);
  return trainBinary(X, labels, order, options, sampleWeights, options.seed, control);
}

MultiClassGentleBoost::MultiClassGentleBoost(std::vector<GentleBoostClassifier> perClass)
    : m_models(std::move(perClass)) {
  if (m_models.empty()) throw InvalidInput("MultiClassGentleBoost: need at least one class model");
  for (const auto& m : m_models)
    if (m.numFeatures() != m_models.front().numFeatures())
      throw InvalidInput("MultiClassGentleBoost: class models disagree on the feature count");
}

Eigen::MatrixXd MultiClassGentleBoost::confidences(const Eigen::MatrixXd& X) const {
  if (m_models.empty()) throw InvalidInput("MultiClassGentleBoost: empty model");
  Eigen::MatrixXd F(X.rows(), numClasses());
  for (int k = 0; k < numClasses(); ++k) F.col(k) = m_models[k].confidences(X);
  return F;
}

Eigen::MatrixXd MultiClassGentleBoost::probabilities(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd P = 2.0 * confidences(X);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const double mx = P.row(i).maxCoeff();
    P.row(i) = (P.row(i).array() - mx).exp();
    P.row(i) /= P.row(i).sum();  // >= 1 (the max term is exp(0))
  }
  return P;
}

std::vector<int> MultiClassGentleBoost::predict(const Eigen::MatrixXd& X) const {
  const Eigen::MatrixXd F = confidences(X);
  std::vector<int> out(F.rows());
  for (Eigen::Index i = 0; i < F.rows(); ++i) {
    int best = 0;
    for (int k = 1; k < F.cols(); ++k)
      if (F(i, k) > F(i, best)) best = k;
    out[i] = best;
  }
  return out;
}

void MultiClassGentleBoost::save(std::ostream& out) const {
  out << kMultiMagic << ' ' << kFormatVersion << '\n';
  out << "classes " << m_models.size() << '\n';
  for (const auto& m : m_models) m.save(out);
  if (!out) throw IoError(kStreamName, "write failed");
}

MultiClassGentleBoost MultiClassGentleBoost::load(std::istream& in) {
  expectToken(in, kMultiMagic);
  const long long version = readInt(in, "format version", 0, std::numeric_limits<int>::max());
  if (version != kFormatVersion)
    throw IoError(kStreamName, "unsupported GentleBoost multi-class format version " + std::to_string(version));
  expectToken(in, "classes");
  const long long k = readInt(in, "class count", 1, 1 << 20);
  std::vector<GentleBoostClassifier> models;
  for (long long c = 0; c < k; ++c) models.push_back(GentleBoostClassifier::load(in));
  try {
    return MultiClassGentleBoost(std::move(models));
  } catch (const InvalidInput& e) {
    throw IoError(kStreamName, e.what());
  }
}

MultiClassGentleBoost trainMultiClassGentleBoost(const Eigen::MatrixXd& X, const std::vector<int>& labels,
                                                 int numClasses, const GentleBoostOptions& options,
                                                 const std::vector<double>& sampleWeights, const RunControl& control) {
  validateOptions(options);
  validateData(X, labels.size(), sampleWeights);
  int maxLabel = -1;
  for (int l : labels) {
    if (l < 0) throw InvalidInput("GentleBoost: class ids must be >= 0");
    maxLabel = std::max(maxLabel, l);
  }
  if (numClasses <= 0) numClasses = maxLabel + 1;
  if (maxLabel >= numClasses) throw InvalidInput("GentleBoost: class id >= numClasses");
  if (numClasses < 2) throw InvalidInput("GentleBoost: need at least two classes");
  const auto order = presort(X);  // shared by every one-vs-rest model
  std::vector<GentleBoostClassifier> models;
  std::vector<int> y(labels.size());
  for (int k = 0; k < numClasses; ++k) {
    double pos = 0.0, neg = 0.0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      y[i] = labels[i] == k ? 1 : -1;
      (y[i] > 0 ? pos : neg) += sampleWeights.empty() ? 1.0 : sampleWeights[i];
    }
    if (!(pos > 0.0) || !(neg > 0.0)) {
      // No (weighted) sample inside or outside class k: a constant answer at the lowest (or
      // highest) confidence any trained model can reach (each stump is within [-nu, nu]).
      const double bound = options.rounds * options.shrinkage * (pos > 0.0 ? 1.0 : -1.0);
      models.emplace_back(static_cast<int>(X.cols()), std::vector<RegressionStump>{{0, 0.0, bound, bound}});
      continue;
    }
    const RunControl sub = control.sub(double(k) / numClasses, double(k + 1) / numClasses);
    models.push_back(
        trainBinary(X, y, order, options, sampleWeights, options.seed + static_cast<std::uint64_t>(k), sub));
  }
  return MultiClassGentleBoost(std::move(models));
}

}  // namespace partscope
