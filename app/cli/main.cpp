// partscope-cli: every PartScope pipeline for scripting, tests and benchmarks.
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "util/errors.h"

using namespace partscope;

// One line per command (its name and what it does); `partscope-cli COMMAND --help` gives its options.
static void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: partscope-cli COMMAND [ARGS...]\n\ncommands:\n");
  for (const auto& [name, c] : cli::registry()) std::fprintf(out, "  %-16s %s\n", name.c_str(), c.summary.c_str());
  std::fprintf(out,
               "\n`partscope-cli COMMAND --help` lists the arguments and options of a command.\n"
               "Exit status: 0 success, 1 bad input or usage, 2 internal error.\n");
}

// "usage: partscope-cli <the command's usage>", wrapped at 100 columns.
static std::string commandUsage(const cli::Command& c) {
  return cli::wrapUsage("usage: partscope-cli " + c.usage, 100, 8);
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  auto& reg = cli::registry();
  const cli::Command* cmd = nullptr;
  std::size_t used = 1;
  if (args.size() >= 2 && reg.count(args[0] + " " + args[1])) {
    cmd = &reg.at(args[0] + " " + args[1]);
    used = 2;
  } else if (reg.count(args[0])) {
    cmd = &reg.at(args[0]);
  }
  if (!cmd) {
    std::fprintf(stderr, "partscope-cli: unknown command '%s'\n\n", args[0].c_str());
    printUsage(stderr);
    return 1;
  }
  std::vector<std::string> rest(args.begin() + static_cast<std::ptrdiff_t>(used), args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::printf("%s\n\n%s\n", commandUsage(*cmd).c_str(), cmd->summary.c_str());
      return 0;
    }
  try {
    const cli::Args parsed(rest, cmd->flags);
    return cmd->run(parsed);
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "partscope-cli %s: %s\n%s\n", cmd->name.c_str(), e.what(), commandUsage(*cmd).c_str());
    return 1;
  } catch (const IoError& e) {
    std::fprintf(stderr, "partscope-cli %s: error: %s\n", cmd->name.c_str(), e.what());
    return 1;
  } catch (const InvalidInput& e) {
    std::fprintf(stderr, "partscope-cli %s: invalid input: %s\n", cmd->name.c_str(), e.what());
    return 1;
  } catch (const Cancelled&) {
    std::fprintf(stderr, "partscope-cli %s: cancelled\n", cmd->name.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "partscope-cli %s: internal error: %s\n", cmd->name.c_str(), e.what());
    return 2;
  }
}
