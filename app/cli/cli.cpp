#include "cli.h"

#include <algorithm>
#include <charconv>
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

void Args::rejectUnknown(const std::vector<std::string>& known) const {
  for (const auto& [k, v] : m_options)
    if (std::find(known.begin(), known.end(), k) == known.end()) throw UsageError("unknown option --" + k);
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

void rejectOutputOverInputs(const std::string& option, const std::string& output,
                            const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (sameFile(output, in))
      throw UsageError(option + " " + output + " is an input of this command (" + in + "); it would be replaced");
}

}  // namespace partscope::cli
