#include "cli.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cstdio>
#include <iostream>

#include "util/atomic_file.h"

namespace partscope::cli {

Args::Args(std::vector<std::string> raw, std::vector<std::string> flags) : m_flags(std::move(flags)) {
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& a = raw[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), val;
      const auto eq = name.find('=');
      const bool isFlag = std::find(m_flags.begin(), m_flags.end(), name) != m_flags.end();
      if (eq != std::string::npos) {
        val = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else if (isFlag) {
        val = "1";
      } else {
        if (i + 1 >= raw.size()) throw UsageError("option --" + name + " needs a value");
        val = raw[++i];
      }
      m_options.emplace(name, val);
    } else {
      m_positional.push_back(a);
    }
  }
}

const std::string& Args::positional(std::size_t i, const char* what) const {
  if (i >= m_positional.size()) throw UsageError(std::string("missing argument ") + what);
  return m_positional[i];
}

bool Args::flag(const std::string& name) const { return m_options.count(name) > 0; }

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = m_options.find(name);
  if (it == m_options.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::values(const std::string& name) const {
  std::vector<std::string> out;
  auto [b, e] = m_options.equal_range(name);
  for (auto it = b; it != e; ++it) out.push_back(it->second);
  return out;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

long long Args::intValue(const std::string& name, long long fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  long long out = 0;
  const auto r = std::from_chars(v->data(), v->data() + v->size(), out);
  if (r.ec != std::errc() || r.ptr != v->data() + v->size())
    throw UsageError("--" + name + " expects an integer, got '" + *v + "'");
  return out;
}

int Args::int32Value(const std::string& name, int fallback) const {
  const long long v = intValue(name, fallback);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw UsageError("--" + name + " expects an integer between " + std::to_string(std::numeric_limits<int>::min()) +
                     " and " + std::to_string(std::numeric_limits<int>::max()) + ", got '" + *value(name) + "'");
  return static_cast<int>(v);
}

double Args::doubleValue(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing");
    return d;
  } catch (const std::exception&) {
    throw UsageError("--" + name + " expects a number, got '" + *v + "'");
  }
}

namespace {
// The items of a comma-separated list, empty ones kept ("1,,2" has three).
std::vector<std::string> commaItems(const std::string& text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    items.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return items;
}
}  // namespace

std::vector<double> Args::doubleList(const std::string& name) const {
  std::vector<double> out;
  const auto v = value(name);
  if (!v) return out;
  for (const std::string& item : commaItems(*v)) {
    std::size_t used = 0;
    try {
      out.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size())
      throw UsageError("--" + name + " expects comma-separated numbers, got '" + *v + "'");
  }
  return out;
}

std::vector<long long> Args::intList(const std::string& name) const {
  std::vector<long long> out;
  const auto v = value(name);
  if (!v) return out;
  for (const std::string& item : commaItems(*v)) {
    long long x = 0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size())
      throw UsageError("--" + name + " expects comma-separated integers, got '" + *v + "'");
    out.push_back(x);
  }
  return out;
}

namespace {
// Levenshtein distance between two option names (short strings; O(|a| |b|)).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

// The message names the options the command takes (in the order given, each once), and the nearest of them
// when one is within two edits or begins with what was typed (--segment-feature, --label): a typo is then one
// look away from its fix instead of a trip to the README.
void Args::rejectUnknown(const std::vector<std::string>& known) const {
  for (const auto& [k, v] : m_options) {
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string nearest;
    std::size_t best = 3;  // more than two edits: no suggestion
    std::vector<std::string> listed;
    for (const std::string& option : known) {
      if (std::find(listed.begin(), listed.end(), option) != listed.end()) continue;
      listed.push_back(option);
      const std::size_t d = option.rfind(k, 0) == 0 ? 1 : editDistance(k, option);
      if (d < best) {
        best = d;
        nearest = option;
      }
    }
    std::string message = "unknown option --" + k;
    if (!nearest.empty()) message += " (did you mean --" + nearest + "?)";
    if (listed.empty()) {
      message += "; this command takes no options";
    } else {
      message += "; the options are";
      for (std::size_t i = 0; i < listed.size(); ++i) message += (i ? ", --" : " --") + listed[i];
    }
    throw UsageError(message);
  }
}

std::string wrapUsage(const std::string& usage, std::size_t width, std::size_t indent) {
  // Split into the pieces between spaces at bracket depth 0.
  std::vector<std::string> pieces;
  std::string piece;
  int depth = 0;
  for (char c : usage) {
    if (c == ' ' && depth == 0) {
      if (!piece.empty()) pieces.push_back(piece);
      piece.clear();
      continue;
    }
    if (c == '[') ++depth;
    if (c == ']' && depth > 0) --depth;
    piece += c;
  }
  if (!piece.empty()) pieces.push_back(piece);
  std::string out, line;
  for (const std::string& p : pieces) {
    if (!line.empty() && line.size() + 1 + p.size() > width) {
      out += line + "\n";
      line = std::string(indent, ' ');
    } else if (!line.empty() && line.find_first_not_of(' ') != std::string::npos) {
      line += ' ';
    }
    line += p;
  }
  return out + line;
}

int displayWidth(const std::string& utf8) {
  int width = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + static_cast<std::size_t>(len) > utf8.size()) {  // invalid or cut: one column a byte
      ++width;
      ++i;
      continue;
    }
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    bool valid = true;
    for (int k = 1; k < len; ++k) {
      const auto t = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
      valid = valid && (t >> 6) == 0x2;
      cp = (cp << 6) | (t & 0x3F);
    }
    if (!valid) {
      ++width;
      ++i;
      continue;
    }
    i += static_cast<std::size_t>(len);
    const bool combining = (cp >= 0x0300 && cp <= 0x036F) || (cp >= 0x1AB0 && cp <= 0x1AFF) ||
                           (cp >= 0x20D0 && cp <= 0x20FF) || (cp >= 0xFE20 && cp <= 0xFE2F);
    const bool wide =
        (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) || (cp >= 0xAC00 && cp <= 0xD7A3) ||
        (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
        (cp >= 0xFFE0 && cp <= 0xFFE6) || (cp >= 0x1F300 && cp <= 0x1F64F) || (cp >= 0x20000 && cp <= 0x3FFFD);
    width += combining ? 0 : wide ? 2 : 1;
  }
  return width;
}

std::string padRight(const std::string& text, int width) {
  const int w = displayWidth(text);
  return w >= width ? text : text + std::string(static_cast<std::size_t>(width - w), ' ');
}

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

Registrar::Registrar(Command c) { registry().emplace(c.name, std::move(c)); }

void printJson(const std::string& json) {
  std::fwrite(json.data(), 1, json.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void printSkipped(const std::vector<std::pair<std::string, std::string>>& skipped) {
  for (const auto& [name, why] : skipped) std::fprintf(stderr, "%s: skipped: %s\n", name.c_str(), why.c_str());
}

void rejectOutputOverInputs(const std::string& option, const std::string& output,
                            const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (sameFile(output, in))
      throw UsageError(option + " " + output + " is an input of this command (" + in + "); it would be replaced");
}

}  // namespace partscope::cli
