#pragma once
// The partscope-cli command framework: a tiny argument parser and a registry of commands. Each
// pipeline adds one cli_<area>.cpp that registers its commands with PARTSCOPE_CLI_COMMAND.
// Exit status: 0 success, 1 bad input or usage (message on stderr naming the file), 2 internal.
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace partscope::cli {

// Thrown for wrong usage (unknown option, missing argument): exit status 1 with the usage text.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // flags: options that take no value (e.g. "json"); every other --name takes one value.
  Args(std::vector<std::string> raw, std::vector<std::string> flags);
  const std::vector<std::string>& positional() const { return m_positional; }
  // The i-th positional argument, or UsageError naming what was expected.
  const std::string& positional(std::size_t i, const char* what) const;
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;  // repeated options
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  long long intValue(const std::string& name, long long fallback) const;
  // intValue that must fit an int (UsageError otherwise: 4294967298 must not become 2).
  int int32Value(const std::string& name, int fallback) const;
  double doubleValue(const std::string& name, double fallback) const;
  // --name as comma-separated numbers ("0.1,0.5,2") or integers ("3,17,4"); empty when absent. UsageError naming the
  // option for an empty or malformed item; ranges are the caller's to check.
  std::vector<double> doubleList(const std::string& name) const;
  std::vector<long long> intList(const std::string& name) const;
  // UsageError for any option not in `known` (call after reading all options).
  void rejectUnknown(const std::vector<std::string>& known) const;

 private:
  std::vector<std::string> m_positional;
  std::multimap<std::string, std::string> m_options;
  std::vector<std::string> m_flags;
};

// The value of an option with a fixed set of names: `fallback` when absent, else the value paired
// with its name; any other name is a UsageError "--name must be a, b or c" (names in the given order).
template <typename T>
T choice(const Args& args, const std::string& name, const std::string& fallback,
         const std::vector<std::pair<std::string, T>>& choices) {
  const std::string given = args.valueOr(name, fallback);
  for (const auto& [text, value] : choices)
    if (text == given) return value;
  std::string names;
  for (std::size_t k = 0; k < choices.size(); ++k)
    names += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  throw UsageError("--" + name + " must be " + names);
}

// Terminal columns of UTF-8 text: 2 for East Asian wide characters, 0 for combining marks and
// continuation bytes, 1 otherwise (invalid bytes count 1 each).
int displayWidth(const std::string& utf8);
// text followed by spaces up to `width` display columns (nothing added when it is wider): a table cell
// that lines up for names such as "brille_ü" or "眼镜", where printf's %-20s counts bytes.
std::string padRight(const std::string& text, int width);

struct Command {
  std::string name;                // "info", or two words for a sub-command: "eval coseg"
  std::string usage;               // one line: "info MESH [--labels FILE] [--json]"
  std::string summary;             // one sentence
  std::vector<std::string> flags;  // options without a value
  std::function<int(const Args&)> run;
};

std::map<std::string, Command>& registry();
struct Registrar {
  explicit Registrar(Command c);
};

// A usage line broken into lines of at most `width` columns where it can be: only at the spaces outside
// brackets, so "[--guided [--guidance propagate|nearest]]" stays whole (a longer group gets a line of its
// own). The lines after the first are indented by `indent` spaces. No trailing newline.
std::string wrapUsage(const std::string& usage, std::size_t width, std::size_t indent);

// Writes a JSON document (pretty, 2 spaces) to stdout.
void printJson(const std::string& json);
// The shapes a folder command passed over (name, why), one line each on stderr.
void printSkipped(const std::vector<std::pair<std::string, std::string>>& skipped);

// UsageError when the output file of `option` is one of the inputs (the same file, by
// std::filesystem::equivalent): writing it would replace an input, or score a result against itself.
void rejectOutputOverInputs(const std::string& option, const std::string& output,
                            const std::vector<std::string>& inputs);

}  // namespace partscope::cli

#define PARTSCOPE_CLI_CAT2(a, b) a##b
#define PARTSCOPE_CLI_CAT(a, b) PARTSCOPE_CLI_CAT2(a, b)
#define PARTSCOPE_CLI_COMMAND(...)                                                   \
  static const ::partscope::cli::Registrar PARTSCOPE_CLI_CAT(kRegistrar, __LINE__) { \
    ::partscope::cli::Command { __VA_ARGS__ }                                        \
  }
