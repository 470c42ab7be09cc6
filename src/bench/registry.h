#pragma once
// Subcommands of meshless-bench. Each bench_<name>.cpp defines a function and registers it:
//   static const bool registered = mfem::bench::add("sim", "time one substep ...", &benchSim);
#include <map>
#include <string>
#include <vector>

namespace mfem::bench {

using Command = int (*)(const std::vector<std::string>& args);
struct Entry {
  std::string help;
  Command run;
};
std::map<std::string, Entry>& registry();
inline bool add(const std::string& name, const std::string& help, Command run) {
  registry()[name] = {help, run};
  return true;
}

}  // namespace mfem::bench
