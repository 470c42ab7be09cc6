#pragma once
// Scene files (docs/DESIGN.md section 6): JSON holding the mesh path and the Settings.
// Every error is a SceneError whose what() is "file: key.path: reason", e.g.
//   "beam.json: material.nu: must be in [0, 0.5), got 0.7".
// Missing keys take the Settings defaults (settings.h); unknown keys are errors.
#include "sim/core/settings.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfem::sim {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the viewer first shows the scene: the file's optional "render" object (every key optional).
// Plain names here; the app maps them to the renderer (app/viewer.cpp). The user changes all of
// them in the Rendering panel; saveScene writes what the panel holds.
struct ViewDefaults {
  std::string mode = "volume";    // volume | volume+surface | surface | wireframe | points
  std::string scalar = "auto";    // auto (dataset if the mesh has one, else distance) | dataset |
                                  // distance | strainEnergy | vonMises
  std::string transfer = "auto";  // auto (the scalar's own preset) | tissue | rainbow | grayscale | stress
  // The user's own transfer function, when not empty: control points {s, r, g, b, a}, each in
  // [0, 1] (the Rendering panel's editor; it replaces the preset).
  std::vector<std::array<double, 5>> transferPoints;
  double opticalDepth = 4.0;      // extinction x the body's mean chord (4 V / S) at transfer alpha 1
  glm::dvec3 background{0.78, 0.80, 0.84};  // linear RGB in [0, 1]
  bool lighting = true;           // gradient shading of the volume (render::Lighting)
  glm::dvec4 shading{0.3, 0.7, 0.15, 24.0};  // ambient, diffuse, specular (each in [0, 1]), shininess (>= 1)
  bool autoRange = true;          // simulation scalars: the GPU's range; false: [0, scalarMax]
  double scalarMax = 0.0;         // J/m^3 or Pa, > 0 when set; 0: the viewer's own (1e-3 E)
  glm::dvec4 overlayColour{0.9, 0.92, 1.0, 0.2};  // volume+surface faces: colour and opacity in [0, 1]
  bool operator==(const ViewDefaults&) const = default;
};

// The simulation points, chosen apart from the rendered mesh (the file's optional "simulation"
// object): points > 0 asks for about that many points made with TetGen from the body's own boundary
// (refined above the mesh's vertex count, coarsened below it); mesh names a given point set (a tet
// mesh file covering the body). Both absent/0: every vertex of the rendered mesh is a point.
struct SimulationPoints {
  std::size_t points = 0;
  std::filesystem::path mesh;  // resolved like Scene::mesh; empty: none
  bool empty() const { return points == 0 && mesh.empty(); }
  bool operator==(const SimulationPoints&) const = default;
};

struct Scene {
  std::filesystem::path mesh;  // absolute or relative to the working directory (resolved on load)
  Settings settings;
  ViewDefaults view;           // the "render" object
  SimulationPoints simulation; // the "simulation" object
};

// Reads and validates a scene file; `mesh` is resolved relative to the file's folder.
// Keys: mesh (string, required), material {E, nu, density, damping, kv, stabilization, model
// (a key of sim::materialModels())}, kernel ("normal"|"spiky"|"blobby"), support (> 0), dt (> 0),
// substeps ("auto" or integer >= 1), gravity [x,y,z], fixed [{min:[3], max:[3]}...], fixedIndices [uint...], floor {y, friction},
// sphere {center:[3], radius}, drag (bool), dragStiffness (> 0), substepRule ("spectral" |
// "geometric"), spectralSafety (in (0, 1]), cfl (> 0, the geometric rule's factor), render
// {mode, scalar, transfer, transferPoints [[s,r,g,b,a]...], opticalDepth (> 0), background [r,g,b]
// in [0, 1], lighting (bool), shading [ambient, diffuse, specular, shininess], autoRange (bool),
// scalarMax (> 0), overlayColour [r,g,b,a]} (ViewDefaults above), simulation {points (integer in
// [0, 2e6]) | mesh (string, relative to the file's folder; "" or null: none)}, at most one of the
// two, or null for none (SimulationPoints above).
Scene loadScene(const std::filesystem::path& file);
// Same, from JSON text; `name` is what error messages call the file; relative mesh paths are
// resolved against `baseDir`.
Scene parseScene(const std::string& json, const std::string& name,
                 const std::filesystem::path& baseDir = {});

// Command-line override "key.path=value" (e.g. "material.E=2e6", "kernel=spiky", "substeps=auto",
// "gravity=[0,0,0]", "floor.y=-0.2"): same keys and validation as the file; the value is parsed as
// JSON, and a bare word that is not JSON is taken as a string. Throws SceneError("--set: key: reason").
void applyOverride(Settings& settings, const std::string& assignment);
// The same for a whole scene: keys under "render." (e.g. "render.lighting=false",
// "render.mode=volume+surface") change scene.view with the file's checks, keys under "simulation."
// ("simulation.points=2000", "simulation.mesh=FILE" relative to the working directory,
// "simulation={...}") change scene.simulation, where a non-empty points or mesh replaces the other;
// the rest change the settings. A rejected override leaves the scene untouched.
void applyOverride(Scene& scene, const std::string& assignment);

// Writes the scene as JSON (mesh paths written relative to the file's folder when possible; the
// "simulation" object only when scene.simulation is not empty).
// Throws SceneError when the file exists and overwrite is false, when scene.simulation has both
// points and mesh, or when the file cannot be written.
void saveScene(const std::filesystem::path& file, const Scene& scene, bool overwrite = false);

}  // namespace mfem::sim
