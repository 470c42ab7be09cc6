// Hostile files that claim more than they hold: each must be refused quickly with a MeshError
// naming the file, without allocating what the file claims. Every case runs loadMesh in a forked
// child, which reports its peak RSS (getrusage) and the error text back through a pipe.
#include "bomb_files.h"
#include "load_mesh.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfem::test {
namespace {

// A refused file may cost its own bytes plus the reader's bookkeeping, never what it claims.
// 256 MiB is far below every claim here (>= 512 MiB) and far above the few MiB a refusal needs.
constexpr long kMaxPeakRssGrowthBytes = 256L << 20;
// Refusal must not depend on the claimed size: generous for a loaded 2-core machine under ASan.
constexpr double kMaxSeconds = 10.0;

struct ChildResult {
  bool exited = false;     // the child returned normally (no signal)
  std::string error;       // MeshError text, "" when the file loaded
  long peakRssGrowth = 0;  // bytes
  double seconds = 0;
};

long peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss * 1024L;  // Linux reports KiB
}

ChildResult loadInChild(const std::filesystem::path& file) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const long before = peakRssBytes();
    std::string text = "ok";
    try {
      mesh::loadMesh(file);
    } catch (const mesh::MeshError& e) {
      text = std::string("E") + e.what();
    } catch (const std::exception& e) {
      text = std::string("X") + e.what();
    }
    const std::string out = std::to_string(peakRssBytes() - before) + "\n" + text;
    (void)!write(fds[1], out.data(), out.size());
    _exit(0);
  }
  close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ChildResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exited = WIFEXITED(status) && !got.empty();
  const std::size_t nl = got.find('\n');
  if (!r.exited || nl == std::string::npos) return r;
  r.peakRssGrowth = std::stol(got.substr(0, nl));
  const std::string text = got.substr(nl + 1);
  r.error = text.starts_with("E") ? text.substr(1) : "[" + text + "]";
  return r;
}

void expectRefusedCheaply(const std::filesystem::path& file, const std::string& reasonPart) {
  const ChildResult r = loadInChild(file);
  ASSERT_TRUE(r.exited) << file << ": the loader crashed";
  auto node = file;  // a TetGen pair may be refused for its .node half, named in the message
  node.replace_extension(".node");
  const bool named = r.error.starts_with(file.string() + ":") || r.error.starts_with(node.string() + ":");
  EXPECT_TRUE(named) << "no file:line in: " << r.error;
  EXPECT_NE(r.error.find(reasonPart), std::string::npos) << r.error;
  EXPECT_LT(r.peakRssGrowth, kMaxPeakRssGrowthBytes) << file << ": " << r.error;
  EXPECT_LT(r.seconds, kMaxSeconds) << file;
}

TEST(Limits, HeadersClaimingTwoToThe31VerticesAreRefused) {
  TempDir dir("limits");
  for (const HugeClaim& c : hugeVertexClaims()) {
    SCOPED_TRACE(c.name);
    expectRefusedCheaply(dir.write(c.name, c.bytes), c.reasonPart);
  }
}

TEST(Limits, TwoGigabyteSparseFileIsRefusedBeforeReading) {
  TempDir dir("limits");
  const auto file = dir.path() / "huge_line.tet";
  { std::ofstream(file) << "tet 4 1\n0 0 0 "; }
  std::filesystem::resize_file(file, std::uintmax_t{2} << 30);  // sparse: no 2 GB written
  expectRefusedCheaply(file, "bytes this loader accepts");
}

TEST(Limits, OverlongLineIsRefusedWithItsLine) {
  TempDir dir("limits");
  const std::string line(4u << 20, '7');  // one 4 MiB token, a line longer than any reader accepts
  const auto file = dir.write("long_line.tet", "tet 4 1\n" + line + "\n");
  const ChildResult r = loadInChild(file);
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.error.rfind(file.string() + ":2:", 0), 0u) << r.error;
}

TEST(Limits, ZlibBombInsideVtuIsRefused) {
  TempDir dir("limits");
  for (const HugeClaim& c : vtuZlibBombs()) {
    SCOPED_TRACE(c.name);
    expectRefusedCheaply(dir.write(c.name, c.bytes), c.reasonPart);
  }
}

}  // namespace
}  // namespace mfem::test
