#pragma once
// Scene files (docs/DESIGN.md section 6): JSON holding the mesh path and the Settings.
// Every error is a SceneError whose what() is "file: key.path: reason", e.g.
//   "beam.json: material.nu: must be in [0, 0.5), got 0.7".
// Missing keys take the Settings defaults (settings.h); unknown keys are errors.
#include "sim/settings.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace mfem::sim {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scene {
  std::filesystem::path mesh;  // absolute or relative to the working directory (resolved on load)
  Settings settings;
};

// Reads and validates a scene file; `mesh` is resolved relative to the file's folder.
// Keys: mesh (string, required), material {E, nu, density, damping, kv, stabilization, model
// ("stvk"|"neohookean"|"corotated")}, kernel ("normal"|"spiky"|"blobby"), support (> 0), dt (> 0),
// substeps ("auto" or integer >= 1), gravity [x,y,z], fixed [{min:[3], max:[3]}...], fixedIndices [uint...], floor {y, friction},
// sphere {center:[3], radius}, drag (bool), dragStiffness (> 0), substepRule ("spectral" |
// "geometric"), spectralSafety (in (0, 1]), cfl (> 0, the geometric rule's factor).
Scene loadScene(const std::filesystem::path& file);
// Same, from JSON text; `name` is what error messages call the file; relative mesh paths are
// resolved against `baseDir`.
Scene parseScene(const std::string& json, const std::string& name,
                 const std::filesystem::path& baseDir = {});

// Command-line override "key.path=value" (e.g. "material.E=2e6", "kernel=spiky", "substeps=auto",
// "gravity=[0,0,0]", "floor.y=-0.2"): same keys and validation as the file; the value is parsed as
// JSON, and a bare word that is not JSON is taken as a string. Throws SceneError("--set: key: reason").
void applyOverride(Settings& settings, const std::string& assignment);

// Writes the scene as JSON (mesh path written relative to the file's folder when possible).
// Throws SceneError when the file exists and overwrite is false, or it cannot be written.
void saveScene(const std::filesystem::path& file, const Scene& scene, bool overwrite = false);

}  // namespace mfem::sim
