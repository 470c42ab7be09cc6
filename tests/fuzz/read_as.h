#pragma once
// One entry per mesh reader, shared by the libFuzzer targets and the regression test, so a
// regression input is replayed through exactly the code path that found it.
// readAs(reader, bytes) runs the reader on the in-memory bytes; volume readers then run finishMesh
// (the shared validation pass) as loadMesh does. Surface readers stop before TetGen (it runs in a
// forked child, see tetgen_child.h, which libFuzzer cannot follow). The only exception a reader may
// throw is MeshError; anything else (or a crash, a hang, UB) is a bug in src/mesh.
#include <string>
#include <string_view>
#include <vector>

namespace mfem::fuzz {

// The reader names: tet, hapt_off, tetgen, gmsh, vtk_legacy, vtu, medit, obj, off_surface, stl, ply.
const std::vector<std::string>& readerNames();

// Throws std::invalid_argument for an unknown reader name, MeshError for a rejected input.
// tetgen: the bytes hold the .node text, then the line "%%ele", then the .ele text; they are written
// to a private temporary folder because readTetGen only takes a path (it needs the pair's names).
void readAs(std::string_view reader, std::string_view bytes);

}  // namespace mfem::fuzz
