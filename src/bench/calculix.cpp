#include "bench/calculix.h"

#include "mesh/file_bytes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <sys/wait.h>  // WIFEXITED, WEXITSTATUS

namespace mfem::bench {
namespace {

// The whole load in the first increment: the organs' and beams' sags converge in one Newton
// increment of 4-6 iterations, and ccx halves the increment by itself when one does not.
constexpr double kFirstIncrement = 1.0;

// C3D10 node order after the corners 1-4: edges 1-2, 2-3, 3-1, 1-4, 2-4, 3-4 (CalculiX manual).
constexpr int kEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};

void writeInput(const mesh::TetMesh& mesh, const sim::Settings& s, const std::vector<std::uint8_t>& fixed,
                const std::filesystem::path& file, Element element) {
  const bool quadratic = element == Element::C3D10;
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out.precision(14);  // ccx reads at most 20 characters a number
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> midNode;  // edge -> node number
  std::vector<glm::dvec3> nodes = mesh.position;
  std::vector<std::array<std::size_t, 10>> elements;
  for (const glm::uvec4& t : mesh.tets) {
    std::array<std::size_t, 10> e{};
    for (int k = 0; k < 4; ++k) e[k] = t[k] + 1;
    for (int k = 0; k < (quadratic ? 6 : 0); ++k) {
      const std::uint32_t a = t[kEdges[k][0]], b = t[kEdges[k][1]];
      const std::pair<std::uint32_t, std::uint32_t> key{std::min(a, b), std::max(a, b)};
      auto [it, added] = midNode.try_emplace(key, nodes.size() + 1);
      if (added) nodes.push_back(0.5 * (mesh.position[a] + mesh.position[b]));
      e[4 + k] = it->second;
    }
    elements.push_back(e);
  }
  out << "*HEADING\nmeshless-fem static reference\n*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < nodes.size(); ++i)
    out << i + 1 << ", " << nodes[i].x << ", " << nodes[i].y << ", " << nodes[i].z << '\n';
  out << "*ELEMENT, TYPE=" << (quadratic ? "C3D10" : "C3D4") << ", ELSET=EALL\n";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    out << i + 1;
    for (std::size_t k = 0; k < (quadratic ? 10u : 4u); ++k) out << (k == 7 ? ",\n" : ", ") << elements[i][k];
    out << '\n';
  }
  // The mid-edge nodes between two clamped vertices are clamped too (the edge between two fixed
  // points does not move), and so is any mid-edge node inside a fixed box of the settings.
  out << "*NSET, NSET=FIX\n";
  int column = 0;
  const auto fix = [&](std::size_t node) { out << node << (++column % 8 == 0 ? ",\n" : ", "); };
  for (std::size_t i = 0; i < fixed.size(); ++i)
    if (fixed[i]) fix(i + 1);
  const auto inFixedBox = [&](const glm::dvec3& p) {
    for (const sim::Box& b : s.fixed)
      if (glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max))) return true;
    return false;
  };
  for (const auto& [edge, node] : midNode)
    if ((fixed[edge.first] && fixed[edge.second]) || inFixedBox(nodes[node - 1])) fix(node);
  if (column == 0) throw std::runtime_error(file.string() + ": no fixed point (a free body has no static answer)");
  out << "\n*BOUNDARY\nFIX, 1, 3\n*MATERIAL, NAME=TISSUE\n*ELASTIC\n"
      << s.material.E << ", " << s.material.nu << "\n*DENSITY\n" << s.material.density
      << "\n*SOLID SECTION, ELSET=EALL, MATERIAL=TISSUE\n*STEP, NLGEOM, INC=1000\n*STATIC\n" << kFirstIncrement << ", 1.0, 1e-6, 1.0\n";
  const double g = glm::length(s.gravity);
  if (g > 0.0) {
    const glm::dvec3 d = s.gravity / g;
    out << "*DLOAD\nEALL, GRAV, " << g << ", " << d.x << ", " << d.y << ", " << d.z << '\n';
  }
  out << "*NODE PRINT, NSET=NALL\nU\n*END STEP\n";
}

// The last "displacements (vx,vy,vz) for set NALL" block of the .dat: lines "node ux uy uz".
std::vector<glm::dvec3> readDisplacements(const std::filesystem::path& file, std::size_t vertices) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": no result (ccx wrote no .dat)");
  std::vector<glm::dvec3> u;
  std::string line;
  bool inBlock = false, any = false;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      u.assign(vertices, glm::dvec3(NAN));
      inBlock = any = true;
      continue;
    }
    if (!inBlock) continue;
    std::istringstream fields(line);
    std::size_t node = 0;
    glm::dvec3 v;
    if (!(fields >> node >> v.x >> v.y >> v.z)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos) inBlock = false;  // a blank line follows the title
      continue;
    }
    if (node >= 1 && node <= vertices) u[node - 1] = v;
  }
  if (!any) throw std::runtime_error(file.string() + ": no displacement block");
  for (std::size_t i = 0; i < vertices; ++i)
    if (!std::isfinite(u[i].x)) throw std::runtime_error(file.string() + ": node " + std::to_string(i + 1) + " missing");
  return u;
}

bool sameBytes(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  if (!fa || !fb) return false;
  return std::string(std::istreambuf_iterator<char>(fa), {}) == std::string(std::istreambuf_iterator<char>(fb), {});
}

}  // namespace

bool calculixAvailable() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

CalculixResult calculixStatic(const mesh::TetMesh& mesh, const sim::Settings& settings,
                              const std::vector<std::uint8_t>& fixed, const std::filesystem::path& workDir,
                              const std::string& job, Element element) {
  std::filesystem::create_directories(workDir);
  const std::filesystem::path dir = std::filesystem::absolute(workDir);  // the command cds into it
  const std::filesystem::path input = dir / (job + ".inp"), wall = dir / (job + ".wall");
  const std::filesystem::path fresh = dir / (job + ".inp.new");
  writeInput(mesh, settings, fixed, fresh, element);
  // A solve of the same input (byte for byte) whose result is there is read, not run again; a
  // cache without its .dat (a checkout of docs/report/calculix keeps only inputs, logs and walls) runs.
  const std::filesystem::path result = dir / (job + ".dat");
  const bool sameInput = sameBytes(fresh, input);
  if (sameInput && std::filesystem::exists(wall) && std::filesystem::exists(result)) {
    std::filesystem::remove(fresh);
    CalculixResult r;
    std::ifstream(wall) >> r.wallS;
    r.log = input.string() + ": reused";
    r.displacement = readDisplacements(result, mesh.position.size());
    return r;
  }
  // The same input that ccx could not finish before fails again without a run (its message kept).
  const std::filesystem::path failed = dir / (job + ".failed");
  if (sameInput && std::filesystem::exists(failed)) {
    std::filesystem::remove(fresh);
    throw std::runtime_error(mesh::readFileBytes(failed) + " (recorded in " + failed.string() + ")");
  }
  std::filesystem::rename(fresh, input);
  std::filesystem::remove(wall);
  std::filesystem::remove(failed);
  const std::filesystem::path log = dir / (job + ".log");
  const std::string command = "cd '" + dir.string() + "' && ccx -i '" + job + "' > '" + log.string() + "' 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system(command.c_str());
  CalculixResult r;
  r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream logIn(log);
  std::string line, last;
  while (std::getline(logIn, line))
    if (!line.empty()) last = line;
  r.log = input.string() + ": " + last;
  // std::system returns the wait status: the exit code is its high byte where the shell exited normally.
  if (rc != 0) {
    const std::string message = input.string() + ": ccx failed (exit " +
                                std::to_string(WIFEXITED(rc) ? WEXITSTATUS(rc) : rc) + "): " + last;
    std::ofstream(failed) << message;
    throw std::runtime_error(message);
  }
  r.displacement = readDisplacements(result, mesh.position.size());
  std::ofstream(wall) << r.wallS << '\n';
  return r;
}

}  // namespace mfem::bench
