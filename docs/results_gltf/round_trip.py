#!/usr/bin/env python3
"""glTF round trip on the 240 labeledDb shapes.

Each class folder is exported whole as .glb (partscope-cli export DIR --out OUT --format glb: one named, coloured
primitive per label). Per shape, the .glb is compared with the original (partscope-cli info --json): faces, vertices,
components, label names, faces per label and area per label (glTF stores float32 positions, so areas may differ in
the 7th digit). Then the .glb is converted back (partscope-cli convert X.glb X.off --labels-out X.json) and its labels
are compared face by face with the ground truth on the original mesh (partscope-cli compare --match names): 100%
agreement means every face came back in its place with its label. Last, when gltfpack is installed, the .glb is
optimised by another tool (gltfpack: triangles reordered, vertices split per part, positions quantized to 14 bits)
and read back: the same label names and faces per label, and the largest relative change of a label's area. Prints one line per class and the totals; writes
nothing outside a temporary folder.

Run from the repository root: python3 docs/results_gltf/round_trip.py
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

CLI = "build/bin/partscope-cli"
DATA = "../shared/data/labeledDb"


def cli(*args):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: {r.stderr}")
    return r.stdout


def main():
    if not os.path.isdir(DATA):
        sys.exit(f"{DATA} not found")
    shapes = same = agree = packed_same = 0
    worst_packed = 0.0
    gltfpack = shutil.which("gltfpack")
    worst_area = 0.0
    export_seconds = 0.0
    faces_total = 0
    bytes_glb = bytes_off = 0
    with tempfile.TemporaryDirectory() as work:
        for cls in sorted(os.listdir(DATA)):
            folder = os.path.join(DATA, cls)
            if not os.path.isdir(folder):
                continue
            out = os.path.join(work, cls)
            t0 = time.perf_counter()
            cli("export", folder, "--out", out, "--format", "glb")
            export_seconds += time.perf_counter() - t0
            names = sorted((f[:-4] for f in os.listdir(folder) if f.endswith(".off")), key=int)
            cls_same = cls_agree = 0
            for name in names:
                mesh = os.path.join(folder, name + ".off")
                truth = os.path.join(folder, name + "_labels.txt")
                glb = os.path.join(out, name + ".glb")
                a = json.loads(cli("info", mesh, "--labels", truth, "--json"))
                b = json.loads(cli("info", glb, "--json"))
                bytes_glb += os.path.getsize(glb)
                bytes_off += os.path.getsize(mesh)
                ok = all(a[k] == b[k] for k in ("faces", "vertices", "components"))
                la = {l["name"]: l for l in a["labels"]}
                lb = {l["name"]: l for l in b["labels"]}
                ok = ok and la.keys() == lb.keys() and a["unlabelled_faces"] == b["unlabelled_faces"]
                for n in la:
                    if n not in lb:
                        continue
                    ok = ok and la[n]["faces"] == lb[n]["faces"]
                    rel = abs(la[n]["area"] - lb[n]["area"]) / max(la[n]["area"], 1e-300)
                    worst_area = max(worst_area, rel)
                    ok = ok and rel < 1e-5
                back = os.path.join(out, name + "_back.off")
                labels = os.path.join(out, name + "_back.json")
                cli("convert", glb, back, "--labels-out", labels)
                c = json.loads(cli("compare", mesh, labels, truth, "--match", "names", "--json"))
                if c["differing_faces"] == 0 and abs(c["agreement"] - 100.0) < 1e-9:
                    cls_agree += 1
                if gltfpack:
                    packed = os.path.join(out, name + "_packed.glb")
                    r = subprocess.run([gltfpack, "-i", glb, "-o", packed], capture_output=True, text=True)
                    if r.returncode != 0:
                        sys.exit(f"gltfpack {glb}: {r.stderr}")
                    p = json.loads(cli("info", packed, "--json"))
                    lp = {l["name"]: l for l in p["labels"]}
                    pok = p["faces"] == a["faces"] and lp.keys() == la.keys()
                    for n in la:
                        if n in lp:
                            pok = pok and lp[n]["faces"] == la[n]["faces"]
                            worst_packed = max(worst_packed, abs(lp[n]["area"] - la[n]["area"]) / la[n]["area"])
                    packed_same += pok
                cls_same += ok
                faces_total += a["faces"]
            shapes += len(names)
            same += cls_same
            agree += cls_agree
            print(f"{cls:10s} {len(names):3d} shapes: {cls_same:3d} same faces, vertices, components, labels and "
                  f"areas; {cls_agree:3d} with every face's label back in its place")
    print(f"total {shapes} shapes ({faces_total} faces): {same} same, {agree} with 100% agreement after "
          f"glb -> off; largest relative area change of a label {worst_area:.2e}")
    if gltfpack:
        print(f"after gltfpack: {packed_same} of {shapes} with the same label names and faces per label; largest "
              f"relative area change of a label {worst_packed:.2e}")
    print(f"export --format glb of the 12 folders: {export_seconds:.1f} s, process starts included; "
          f".glb files {bytes_glb / 1e6:.1f} MB against {bytes_off / 1e6:.1f} MB of OFF")


if __name__ == "__main__":
    main()
