// meshless-bench SUBCOMMAND [args]: timing tables for the README and the evidence report.
#include "bench/registry.h"

#include <cstdio>

namespace mfem::bench {
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> commands;
  return commands;
}
}  // namespace mfem::bench

int main(int argc, char** argv) {
  auto& commands = mfem::bench::registry();
  const std::string name = argc > 1 ? argv[1] : "";
  const auto it = commands.find(name);
  if (it == commands.end()) {
    std::fprintf(stderr, "usage: meshless-bench COMMAND [options]\ncommands:\n");
    for (const auto& [n, e] : commands) std::fprintf(stderr, "  %-8s %s\n", n.c_str(), e.help.c_str());
    return name == "--help" || name == "-h" ? 0 : 2;
  }
  try {
    return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {  // a failed solve, an unreadable mesh: said, not an abort
    std::fprintf(stderr, "meshless-bench %s: %s\n", name.c_str(), e.what());
    return 1;
  }
}
