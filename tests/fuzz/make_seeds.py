#!/usr/bin/env python3
"""Writes the hand-made fuzz seeds under corpus/<reader>/: two small tets (or one tet's surface) in
every variant each reader accepts. Re-run after changing it; the files are committed."""
import base64, os, struct, zlib

P = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
T = [(0, 1, 2, 3), (1, 2, 3, 4)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
HERE = os.path.dirname(os.path.abspath(__file__))


def w(reader, name, body):
    os.makedirs(f"{HERE}/corpus/{reader}", exist_ok=True)
    with open(f"{HERE}/corpus/{reader}/{name}", "wb") as f:
        f.write(body if isinstance(body, bytes) else body.encode())


pts = "".join(f"{x} {y} {z}\n" for x, y, z in P)
ptss = "".join(f"{x} {y} {z} {i * 0.5}\n" for i, (x, y, z) in enumerate(P))
tets = "".join(" ".join(map(str, t)) + "\n" for t in T)

w("tet", "two_tets.tet", f"tet 5 2\n{pts}{tets}")
w("tet", "scalar_comment.tet", f"# comment\ntet 5 2\n{ptss}# c\n{tets}")
w("hapt_off", "two_tets.off", f"5 2\n{ptss}{tets}")

node = "5 3 1 1\n" + "".join(f"{i} {x} {y} {z} {i} 0\n" for i, (x, y, z) in enumerate(P))
ele = "2 4 0\n" + "".join(f"{i} " + " ".join(map(str, t)) + "\n" for i, t in enumerate(T))
w("tetgen", "two_tets_0based", node + "%%ele\n" + ele)
node1 = "5 3\n" + "".join(f"{i + 1} {x} {y} {z}\n" for i, (x, y, z) in enumerate(P))
ele1 = "2 10\n" + "".join(f"{i + 1} " + " ".join(str(v + 1) for v in t) + " 1 1 1 1 1 1\n" for i, t in enumerate(T))
w("tetgen", "quadratic_1based", node1 + "%%ele\n" + ele1)

nodes1 = "".join(f"{i + 1} {x} {y} {z}\n" for i, (x, y, z) in enumerate(P))
w("gmsh", "v22_ascii.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n" + nodes1 +
  "$EndNodes\n$Elements\n3\n1 15 2 0 1 1\n2 4 2 0 1 1 2 3 4\n3 4 2 0 1 2 3 4 5\n$EndElements\n")
w("gmsh", "v1.msh", "$NOD\n5\n" + nodes1 + "$ENDNOD\n$ELM\n2\n1 4 1 1 4 1 2 3 4\n2 4 1 1 4 2 3 4 5\n$ENDELM\n")
b = b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n$Nodes\n5\n"
b += b"".join(struct.pack("<i3d", i + 1, *p) for i, p in enumerate(P))
b += b"\n$EndNodes\n$Elements\n2\n" + struct.pack("<3i", 4, 2, 0)
b += b"".join(struct.pack("<5i", i + 1, *[v + 1 for v in t]) for i, t in enumerate(T)) + b"\n$EndElements\n"
w("gmsh", "v22_binary.msh", b)
w("gmsh", "v41_ascii.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 5 1 5\n3 1 0 5\n1\n2\n3\n4\n5\n" + pts +
  "$EndNodes\n$Elements\n1 2 1 2\n3 1 4 2\n1 1 2 3 4\n2 2 3 4 5\n$EndElements\n")

w("vtk_legacy", "ascii.vtk", "# vtk DataFile Version 3.0\ntwo tets\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n" +
  pts + "CELLS 3 12\n" + "".join("4 " + " ".join(map(str, t)) + "\n" for t in T) +
  "1 0\nCELL_TYPES 3\n10\n10\n1\nPOINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n")
w("vtk_legacy", "binary_be.vtk",
  b"# vtk DataFile Version 3.0\nbin\nBINARY\nDATASET UNSTRUCTURED_GRID\nFIELD FieldData 1\nt 1 1 double\n" +
  struct.pack(">d", 1.0) + b"\nPOINTS 5 float\n" + b"".join(struct.pack(">3f", *p) for p in P) +
  b"\nCELLS 2 10\n" + b"".join(struct.pack(">5i", 4, *t) for t in T) + b"\nCELL_TYPES 2\n" + struct.pack(">2i", 10, 10) + b"\n")
w("vtk_legacy", "v51.vtk", "# vtk DataFile Version 5.1\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n" + pts +
  "CELLS 3 8\nOFFSETS vtktypeint64\n0 4 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 1 2 3 4\nCELL_TYPES 2\n10\n10\n")


def vtu(enc, comp=False, h64=False):
    h = "Q" if h64 else "I"

    def arr(name, typ, fmt, vals, ncomp=1):
        raw = struct.pack("<" + fmt * len(vals), *vals)
        if enc == "ascii":
            body = " ".join(str(v) for v in vals)
        elif not comp:
            body = (base64.b64encode(struct.pack("<" + h, len(raw))) + base64.b64encode(raw)).decode()
        else:
            c = zlib.compress(raw)
            body = (base64.b64encode(struct.pack("<" + h * 4, 1, len(raw), len(raw), len(c))) + base64.b64encode(c)).decode()
        f = "ascii" if enc == "ascii" else "binary"
        return f'<DataArray type="{typ}" Name="{name}" NumberOfComponents="{ncomp}" format="{f}">{body}</DataArray>\n'

    flat = [c for p in P for c in p]
    conn = [v for t in T for v in t]
    attrs = (' compressor="vtkZLibDataCompressor"' if comp else '') + (' header_type="UInt64"' if h64 else '')
    return (f'<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian"{attrs}>\n'
            '<UnstructuredGrid>\n<Piece NumberOfPoints="5" NumberOfCells="2">\n<PointData Scalars="s">\n' +
            arr("s", "Float32", "f", [0, 1, 2, 3, 4]) + '</PointData>\n<Points>\n' + arr("p", "Float64", "d", flat, 3) +
            '</Points>\n<Cells>\n' + arr("connectivity", "Int64", "q", conn) + arr("offsets", "Int32", "i", [4, 8]) +
            arr("types", "UInt8", "B", [10, 10]) + '</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n')


w("vtu", "ascii.vtu", vtu("ascii"))
w("vtu", "base64.vtu", vtu("b64"))
w("vtu", "zlib.vtu", vtu("b64", True))
w("vtu", "zlib_uint64.vtu", vtu("b64", True, True))

w("medit", "two_tets.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n" +
  "".join(f"{x} {y} {z} 0\n" for x, y, z in P) + "Triangles\n1\n1 2 3 0\nTetrahedra\n2\n" +
  "".join(" ".join(str(v + 1) for v in t) + " 1\n" for t in T) + "End\n")

w("obj", "tet.obj", "# tet\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in P[:4]) +
  "vn 0 0 1\nvt 0 0\nf 1 3 2\nf 1/1 2/1 4/1\nf 1//1 4//1 3//1\nf -3 -2 -1\n")
w("obj", "quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\ng a\nusemtl m\nf 1 2 3 4\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n")
w("off_surface", "tet.off", "OFF\n4 4 6\n" + "".join(f"{x} {y} {z}\n" for x, y, z in P[:4]) +
  "".join("3 " + " ".join(map(str, f)) + "\n" for f in F))
w("stl", "tet_ascii.stl", "solid t\n" + "".join("facet normal 0 0 0\nouter loop\n" +
  "".join("vertex %g %g %g\n" % P[v] for v in f) + "endloop\nendfacet\n" for f in F) + "endsolid t\n")
w("stl", "tet_binary.stl", b"binary" + b"\0" * 74 + struct.pack("<I", 4) +
  b"".join(struct.pack("<12fH", 0, 0, 0, *[c for v in f for c in P[v]], 0) for f in F))


def ply_header(fmt):
    return (f"ply\nformat {fmt} 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n")


w("ply", "tet_ascii.ply", ply_header("ascii") + "".join(f"{x} {y} {z} 7\n" for x, y, z in P[:4]) +
  "".join("3 " + " ".join(map(str, f)) + "\n" for f in F))
for name, e in (("tet_le.ply", "<"), ("tet_be.ply", ">")):
    fmt = "binary_little_endian" if e == "<" else "binary_big_endian"
    w("ply", name, ply_header(fmt).encode() + b"".join(struct.pack(e + "3fB", *p, 7) for p in P[:4]) +
      b"".join(struct.pack(e + "B3i", 3, *f) for f in F))
