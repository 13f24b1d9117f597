// partscope-cli: every PartScope pipeline for scripting, tests and benchmarks.
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "util/errors.h"

using namespace partscope;

static void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: partscope-cli COMMAND [ARGS...]\n\ncommands:\n");
  for (const auto& [name, c] : cli::registry()) std::fprintf(out, "  %-60s %s\n", c.usage.c_str(), c.summary.c_str());
  std::fprintf(out, "\nExit status: 0 success, 1 bad input or usage, 2 internal error.\n");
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
      std::printf("usage: partscope-cli %s\n%s\n", cmd->usage.c_str(), cmd->summary.c_str());
      return 0;
    }
  try {
    const cli::Args parsed(rest, cmd->flags);
    return cmd->run(parsed);
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "partscope-cli %s: %s\nusage: partscope-cli %s\n", cmd->name.c_str(), e.what(),
                 cmd->usage.c_str());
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
