#pragma once
// openInput: turns what the user named (a scene .json or any mesh loadMesh reads) into a mesh and
// the Settings to run it with. A mesh file gets default Settings; then the --set overrides apply
// in order. Errors (std::runtime_error subclasses, what() ready to print, exit status 1):
//   missing file         "path: no such file"
//   scene errors         sim::SceneError "file: key: reason"
//   scene's mesh absent  "scene.json: mesh 'path' not found" (+ a hint for the shared datasets)
//   mesh errors          mesh::MeshError "file:line: reason"
//   bad --set            sim::SceneError "--set: key: reason"
#include "mesh/tet_mesh.h"
#include "sim/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mfem::app {

struct Input {
  std::filesystem::path source;  // the file the user named (scene or mesh)
  sim::Scene scene;              // scene.mesh: the mesh file actually read
  mesh::TetMesh mesh;            // rest state
  bool isScene = false;
};

Input openInput(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace mfem::app
