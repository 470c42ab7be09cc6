#pragma once
// Ground truth from CalculiX (Debian package calculix-ccx; the bench calls `ccx` when it is on PATH):
// a static solve of a tet mesh with quadratic tets C3D10 (mid-edge nodes added to the linear mesh),
// NLGEOM (CalculiX's isotropic elastic material is then St Venant-Kirchhoff, the meshless solver's),
// self-weight and fixed vertices. Only the report's bench uses it; no test needs ccx.
#include "mesh/tet_mesh.h"
#include "sim/core/settings.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mfem::bench {

struct CalculixResult {
  std::vector<glm::dvec3> displacement;  // per mesh vertex (the corner nodes), m
  double wallS = 0.0;                    // ccx's run time
  std::string log;                       // the .inp path and ccx's last output lines
};

// C3D10: quadratic tets (mid-edge nodes added to the linear mesh), the ground truth; C3D4: the
// linear tets themselves, the conventional comparator on the same mesh.
enum class Element { C3D10, C3D4 };

// Whether `ccx` is on PATH.
bool calculixAvailable();

// Writes workDir/<job>.inp (material E, nu and density of settings.material, settings.gravity, the
// points with fixed[i] != 0 clamped), runs ccx there and reads the last displacement block of its
// .dat. A solve whose workDir/<job>.inp already holds the same input and finished (<job>.wall
// written) is read back instead of run again. Throws std::runtime_error naming the file on a failed
// run or an unreadable result; a failed run leaves <job>.failed with that message, and the same
// input then fails again with it, without a run (a stalled NLGEOM solve can take ccx half an hour).
CalculixResult calculixStatic(const mesh::TetMesh& mesh, const sim::Settings& settings,
                              const std::vector<std::uint8_t>& fixed, const std::filesystem::path& workDir,
                              const std::string& job, Element element = Element::C3D10);

}  // namespace mfem::bench
