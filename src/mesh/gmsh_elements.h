#pragma once
// gmsh element type codes: nodes per element (0 = unknown type) and the tet codes we keep.
namespace mfem::mesh {

constexpr int kGmshTet4 = 4;    // 4-node tetrahedron
constexpr int kGmshTet10 = 11;  // 10-node tetrahedron: the 4 corners come first

inline int gmshNodesPerElement(int type) {
  static constexpr int kNodes[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13, 9,
                                   10, 12, 15, 15, 21, 4, 5, 6, 20, 35, 56};
  if (type >= 0 && type < static_cast<int>(sizeof kNodes / sizeof kNodes[0])) return kNodes[type];
  if (type == 92) return 64;   // 64-node hexahedron
  if (type == 93) return 125;  // 125-node hexahedron
  return 0;
}

}  // namespace mfem::mesh
