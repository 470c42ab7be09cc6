// meshless-mesh: inspect, convert and generate tetrahedral meshes.
//   meshless-mesh info FILE [--quality Q] [--max-volume V]
//   meshless-mesh convert IN OUT.tet [--quality Q] [--max-volume V]
//   meshless-mesh beam NX NY NZ LX LY LZ OUT.tet
//   meshless-mesh liver OUT.tet
// Exit codes: 0 success, 1 bad input (the error on stderr), 2 usage error.
#include "file_bytes.h"
#include "generate_beam.h"
#include "generate_liver.h"
#include "load_mesh.h"
#include "mesh_stats.h"
#include "sniff_format.h"
#include "write_tet.h"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace mfem::mesh;

constexpr int kExitBadInput = 1, kExitUsage = 2;

struct UsageError {
  std::string what;
};

void usage(std::ostream& out) {
  out << "usage: meshless-mesh info FILE [--quality Q] [--max-volume V]\n"
         "       meshless-mesh convert IN OUT.tet [--quality Q] [--max-volume V]\n"
         "       meshless-mesh beam NX NY NZ LX LY LZ OUT.tet\n"
         "       meshless-mesh liver OUT.tet\n";
}

template <class T>
T number(const std::string& s, const char* what) {
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) throw UsageError{std::string(what) + " must be a number, got '" + s + "'"};
  return v;
}

// Splits --quality/--max-volume off args; the rest are positional.
std::vector<std::string> parseOptions(const std::vector<std::string>& args, LoadOptions& options) {
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--quality" || args[i] == "--max-volume") {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      (args[i] == "--quality" ? options.tetgenQuality : options.tetgenMaxVolume) = number<double>(args[i + 1], args[i].c_str());
      ++i;
    } else if (args[i].starts_with("--")) {
      throw UsageError{"unknown option " + args[i]};
    } else {
      positional.push_back(args[i]);
    }
  }
  return positional;
}

void printInfo(const std::string& file, const TetMesh& m, double ms) {
  const Box b = boundingBox(m.position);
  std::printf("file: %s\n", file.c_str());
  std::printf("format: %s\n", formatName(sniffFormat(readFileBytes(file), file)));
  std::printf("vertices: %zu\ntetrahedra: %zu\nscalar: %s\n", m.position.size(), m.tets.size(), m.scalar.empty() ? "no" : "yes");
  std::printf("bbox: %.6g %.6g %.6g .. %.6g %.6g %.6g\n", b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z);
  std::printf("volume: %.6g\n", meshVolume(m));
  std::printf("flipped: %zu\ndropped vertices: %zu\nskipped elements: %zu\nreduced quadratic tets: %zu\nparts: %zu\n",
              m.report.flippedTets, m.report.droppedVertices, m.report.skippedElements, m.report.reducedQuadraticTets,
              m.report.connectedParts);
  std::printf("load ms: %.1f\n", ms);
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"missing command"};
  const std::string cmd = args[0];
  LoadOptions options;
  const std::vector<std::string> pos = parseOptions({args.begin() + 1, args.end()}, options);
  if (cmd == "info" && pos.size() == 1) {
    const auto t0 = std::chrono::steady_clock::now();
    const TetMesh m = loadMesh(pos[0], options);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    printInfo(pos[0], m, ms);
  } else if (cmd == "convert" && pos.size() == 2) {
    writeTet(loadMesh(pos[0], options), pos[1]);
  } else if (cmd == "beam" && pos.size() == 7) {
    writeTet(generateBeam(number<int>(pos[0], "NX"), number<int>(pos[1], "NY"), number<int>(pos[2], "NZ"),
                          number<double>(pos[3], "LX"), number<double>(pos[4], "LY"), number<double>(pos[5], "LZ")),
             pos[6]);
  } else if (cmd == "liver" && pos.size() == 1) {
    writeTet(generateLiver(), pos[0]);
  } else {
    throw UsageError{"wrong command or argument count for '" + cmd + "'"};
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "meshless-mesh: " << e.what << '\n';
    usage(std::cerr);
    return kExitUsage;
  } catch (const MeshError& e) {
    std::cerr << "meshless-mesh: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "meshless-mesh: " << e.what() << '\n';
    return kExitBadInput;
  }
}
