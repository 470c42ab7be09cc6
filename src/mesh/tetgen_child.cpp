#include "tetgen_child.h"

#include "text_scanner.h"

#include <tetgen.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfem::mesh {
namespace {

constexpr int kExitRejected = 3;  // the child caught TetGen's error code and wrote it

void writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w <= 0) ::_exit(1);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

void fillInput(const std::vector<double>& xyz, const std::vector<int>& tri, tetgenio& in) {
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(xyz.size() / 3);
  in.pointlist = new REAL[xyz.size()];  // owned and freed by tetgenio
  std::copy(xyz.begin(), xyz.end(), in.pointlist);
  in.numberoffacets = static_cast<int>(tri.size() / 3);
  in.facetlist = new tetgenio::facet[static_cast<std::size_t>(in.numberoffacets)];
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) facet.polygonlist[0].vertexlist[k] = tri[3 * static_cast<std::size_t>(f) + k];
  }
}

[[noreturn]] void child(int fd, const std::vector<double>& xyz, const std::vector<int>& tri, const std::string& switches) {
  tetgenio in, out;
  fillInput(xyz, tri, in);
  tetgenbehavior b;
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  try {
    if (!b.parse_commandline(sw.data())) ::_exit(2);
    tetrahedralize(&b, &in, &out);
  } catch (int code) {
    writeAll(fd, &code, sizeof code);
    ::_exit(kExitRejected);
  }
  const std::int64_t np = out.numberofpoints, nt = out.numberoftetrahedra;
  writeAll(fd, &np, sizeof np);
  writeAll(fd, out.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(np));
  writeAll(fd, &nt, sizeof nt);
  for (std::int64_t t = 0; t < nt; ++t) writeAll(fd, out.tetrahedronlist + t * out.numberofcorners, 4 * sizeof(int));
  ::_exit(0);
}

// Everything the child writes, until it closes the pipe or the deadline passes (then it is killed).
std::string drain(int fd, pid_t pid, int timeoutSeconds, bool& timedOut) {
  std::string bytes;
  char buf[1 << 16];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) == 0) {
      ::kill(pid, SIGKILL);
      timedOut = true;
      return bytes;
    }
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r <= 0) return bytes;
    bytes.append(buf, static_cast<std::size_t>(r));
  }
}

TetgenOutput parse(const std::string& bytes, const std::string& file) {
  TetgenOutput o;
  std::size_t at = 0;
  const auto take = [&](void* dst, std::size_t n) {
    if (n > bytes.size() - at) throwAt(file, 0, "TetGen child sent a truncated result");
    if (n == 0) return;
    std::memcpy(dst, bytes.data() + at, n);
    at += n;
  };
  std::int64_t np = 0, nt = 0;
  take(&np, sizeof np);
  if (np < 0 || static_cast<std::uint64_t>(np) > bytes.size() / 24) throwAt(file, 0, "TetGen child sent a bad point count");
  o.xyz.resize(3 * static_cast<std::size_t>(np));
  take(o.xyz.data(), o.xyz.size() * sizeof(double));
  take(&nt, sizeof nt);
  if (nt < 0 || static_cast<std::uint64_t>(nt) > bytes.size() / 16) throwAt(file, 0, "TetGen child sent a bad tet count");
  o.tets.resize(static_cast<std::size_t>(nt));
  take(o.tets.data(), o.tets.size() * sizeof(o.tets[0]));
  return o;
}

}  // namespace

TetgenOutput runTetgen(const std::vector<double>& xyz, const std::vector<int>& triangles, const std::string& switches,
                       const std::string& file, int timeoutSeconds) {
  int fds[2];
  if (::pipe(fds) != 0) throwAt(file, 0, "cannot create a pipe for TetGen");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throwAt(file, 0, "cannot fork a process for TetGen");
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], xyz, triangles, switches);
  }
  ::close(fds[1]);
  bool timedOut = false;
  const std::string bytes = drain(fds[0], pid, timeoutSeconds, timedOut);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (timedOut) throwAt(file, 0, "TetGen ran longer than " + std::to_string(timeoutSeconds) + " s (stopped)");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return parse(bytes, file);
  std::string why = "crashed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitRejected && bytes.size() >= sizeof(int)) {
    int code = 0;
    std::memcpy(&code, bytes.data(), sizeof code);
    why = "rejected the surface (code " + std::to_string(code) + ")";
  } else if (WIFSIGNALED(status)) {
    why = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  }
  throwAt(file, 0, "TetGen " + why + " on switches " + switches +
                       ": the surface is probably open, self-intersecting or touching itself");
}

}  // namespace mfem::mesh
