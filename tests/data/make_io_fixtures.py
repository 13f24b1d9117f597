#!/usr/bin/env python3
"""Regenerates the small hand-made fixtures in tests/data/io/ and tests/data/malformed/.
Each malformed file exercises one failure mode of one parser (see test_io_formats.cpp)."""
import os, struct

here = os.path.dirname(os.path.abspath(__file__))
io_dir = os.path.join(here, "io")
bad_dir = os.path.join(here, "malformed")
os.makedirs(io_dir, exist_ok=True)
os.makedirs(bad_dir, exist_ok=True)

def write(folder, name, data):
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)

# --- valid fixtures -------------------------------------------------------------------------
# Unit cube, 8 vertices, 6 quads (12 triangles after fan triangulation).
cube_v = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
cube_f = [(0,3,2,1),(4,5,6,7),(0,1,5,4),(1,2,6,5),(2,3,7,6),(3,0,4,7)]

# Big-endian binary PLY: vertex colours, an unknown vertex property, face properties BEFORE the
# index list (int8 label, float quality), 'vertex_index' spelling with ushort count / uint32
# items, then red/green/blue after the list, plus unknown 'edge' and 'material' elements.
hdr = ("ply\nformat binary_big_endian 1.0\ncomment big-endian fixture for PartScope\n"
       "element vertex 8\nproperty float32 x\nproperty float32 y\nproperty float32 z\n"
       "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty double confidence\n"
       "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
       "element face 6\nproperty char label\nproperty float quality\n"
       "property list ushort uint32 vertex_index\nproperty list uchar int other_list\n"
       "property uchar red\nproperty uchar green\nproperty uchar blue\n"
       "element material 1\nproperty list uchar uchar name\nend_header\n")
body = b""
for i, (x, y, z) in enumerate(cube_v):
    body += struct.pack(">fffBBBd", x, y, z, 10 * i, 20 * i, 30 * i, 0.5)
body += struct.pack(">ii", 0, 1) + struct.pack(">ii", 1, 2)
for i, f in enumerate(cube_f):
    body += struct.pack(">bf", i - 1, 0.25)  # labels -1, 0, 1, 2, 3, 4
    body += struct.pack(">H", 4) + struct.pack(">4I", *f)
    body += struct.pack(">B", 2) + struct.pack(">2i", 7, 8)
    body += struct.pack(">BBB", 100 + i, 50, 200 - i)
body += struct.pack(">B", 3) + b"abc"
write(io_dir, "cube_be.ply", hdr.encode() + body)

# The same cube as little-endian binary, index list as 'vertex_indices' with int8 count and
# int16 items, label as uint16.
hdr = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
       "property double z\nelement face 6\nproperty ushort label\nproperty list int8 int16 vertex_indices\nend_header\n")
body = b"".join(struct.pack("<ddd", *v) for v in cube_v)
for i, f in enumerate(cube_f):
    body += struct.pack("<H", i % 3) + struct.pack("<b", 4) + struct.pack("<4h", *f)
write(io_dir, "cube_le.ply", hdr.encode() + body)

# ASCII PLY with CRLF line endings, obj_info, face element declared before the vertex element.
lines = ["ply", "format ascii 1.0", "obj_info made by hand", "element face 6",
         "property int segment", "property list uchar float vertex_indices", "element vertex 8",
         "property float x", "property float y", "property float z", "end_header"]
for i, f in enumerate(cube_f):
    lines.append(f"{i} 4 " + " ".join(f"{k}.0" for k in f))
for v in cube_v:
    lines.append(" ".join(str(c) for c in v))
write(io_dir, "cube_ascii_crlf.ply", "\r\n".join(lines) + "\r\n")

# Binary STL whose 80-byte header starts with "solid" (must still be read as binary).
def stl_binary(tris, header=b"solid but actually binary"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for v in t:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return out
cube_tris = []
for f in cube_f:
    cube_tris.append((cube_v[f[0]], cube_v[f[1]], cube_v[f[2]]))
    cube_tris.append((cube_v[f[0]], cube_v[f[2]], cube_v[f[3]]))
write(io_dir, "cube_solid_header.stl", stl_binary(cube_tris))

# --- malformed fixtures: one per failure mode -------------------------------------------------
M = lambda name, data: write(bad_dir, name, data)
M("off_no_header.off", "8 6 0\n0 0 0\n")
M("off_truncated_vertices.off", "OFF\n4 1 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n")
M("off_truncated_faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
M("off_bad_number.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n")
M("off_nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")
M("off_inf.off", "OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n")
M("off_index_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
M("off_negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n")
M("off_huge_count.off", "OFF\n1000000000000 1 0\n0 0 0\n")
M("off_two_corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")
M("off_short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n")
M("obj_bad_number.obj", "v 0 0 0\nv 1 0 x\nv 0 1 0\nf 1 2 3\n")
M("obj_nan.obj", "v 0 0 0\nv 1 0 NaN\nv 0 1 0\nf 1 2 3\n")
M("obj_index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
M("obj_index_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
M("obj_relative_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n")
M("obj_two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")
M("obj_short_vertex.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
M("obj_bad_corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n")
M("obj_garbage.obj", "v 0 0 0\n\x01\x02\x03 binary junk\n")
M("ply_no_magic.ply", "plx\nformat ascii 1.0\nend_header\n")
M("ply_unknown_format.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 0\nelement face 0\nend_header\n")
M("ply_unknown_header_line.ply", "ply\nformat ascii 1.0\nelemnt vertex 0\nend_header\n")
M("ply_unknown_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n0\n")
M("ply_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n")
M("ply_no_format.ply", "ply\nelement vertex 0\nend_header\n")
M("ply_huge_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
  "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + "\0" * 64)
M("ply_no_face.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n")
M("ply_no_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
  "element face 0\nproperty list uchar int vertex_indices\nend_header\n0 0\n")
tri_hdr = lambda fmt, extra="": ("ply\nformat " + fmt + " 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\n" + extra + "property list uchar int vertex_indices\nend_header\n")
tri_body = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
M("ply_truncated_binary.ply", tri_hdr("binary_little_endian").encode() + tri_body + struct.pack("<Bii", 3, 0, 1))
M("ply_truncated_ascii.ply", tri_hdr("ascii") + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n")
M("ply_index_range.ply", tri_hdr("binary_little_endian").encode() + tri_body + struct.pack("<B3i", 3, 0, 1, 3))
M("ply_negative_index.ply", tri_hdr("ascii") + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n")
M("ply_two_corners.ply", tri_hdr("binary_little_endian").encode() + tri_body + struct.pack("<B2i", 2, 0, 1))
M("ply_nan_binary.ply", tri_hdr("binary_little_endian").encode() + struct.pack("<9f", 0, 0, 0, 1, float("nan"), 0, 0, 1, 0)
  + struct.pack("<B3i", 3, 0, 1, 2))
M("ply_ascii_bad_number.ply", tri_hdr("ascii") + "0 0 0\n1 0.0.0 0\n0 1 0\n3 0 1 2\n")
M("ply_ascii_inf.ply", tri_hdr("ascii") + "0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n")
M("ply_uchar_out_of_range.ply", tri_hdr("ascii") + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n")
M("ply_bad_label.ply", tri_hdr("ascii", "property int label\n") + "0 0 0\n1 0 0\n0 1 0\n-7 3 0 1 2\n")
M("ply_huge_list.ply", tri_hdr("binary_little_endian").encode().replace(b"uchar int", b"uint int")
  + tri_body + struct.pack("<I", 4000000000) + struct.pack("<3i", 0, 1, 2))
M("stl_short.stl", b"\x00\x01\x02 not an stl")
M("stl_truncated_binary.stl", stl_binary(cube_tris)[:84 + 50 * 3 + 10])
M("stl_huge_count.stl", (b"\0" * 80) + struct.pack("<I", 4000000000) + b"\0" * 100)
M("stl_nan_binary.stl", stl_binary([((0, 0, 0), (1, float("nan"), 0), (0, 1, 0))], b"binary"))
M("stl_ascii_truncated.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n")
M("stl_ascii_bad_number.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 one 0\n endloop\nendfacet\nendsolid t\n")
M("stl_ascii_two_vertices.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\nendfacet\nendsolid t\n")
M("stl_ascii_bad_keyword.stl", "solid t\nfacet normal 0 0 1\n inner loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n")
M("stl_ascii_no_endsolid.stl", "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n")
