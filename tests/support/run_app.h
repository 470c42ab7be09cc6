#pragma once
// Runs the real meshless-fem binary (MFEM_APP_EXE, defined by the test target) through a shell and
// collects its exit status and output, for the CLI tests (tests/app, tests/robustness/cli).
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace mfem::test {

struct RunResult {
  int status = -1;      // exit status
  std::string output;   // stdout and stderr together
};

// prefix goes before the binary (e.g. "xvfb-run -a ").
inline RunResult runApp(const std::string& args, const std::string& prefix = "") {
  const std::string command = prefix + "'" MFEM_APP_EXE "' " + args + " 2>&1";
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace mfem::test
