#!/usr/bin/env python3
"""PartNet import round trip on the 240 labeledDb shapes.

Each shape is cut into one OBJ per label (partscope-cli export --per-label --format obj), laid out as a PartNet
shape folder (objs/<piece>.obj and a result_after_merging.json with one leaf per label under the root), and
imported back (partscope-cli import-partnet --level 1). Per shape, the import is compared with the original
(partscope-cli info --json): faces, vertices (the weld must rejoin the cut), components, and per label its faces
and area. Prints one line per class and the totals; writes nothing outside a temporary folder.

Run from the repository root: python3 docs/results_partnet/round_trip.py
"""
import json
import os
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
    shapes = exact = 0
    worst_area = 0.0
    import_seconds = 0.0
    faces_total = 0
    with tempfile.TemporaryDirectory() as work:
        for cls in sorted(os.listdir(DATA)):
            folder = os.path.join(DATA, cls)
            if not os.path.isdir(folder):
                continue
            n = ok = 0
            for f in sorted(os.listdir(folder)):
                if not f.endswith(".off"):
                    continue
                stem = f[:-4]
                mesh, labels = os.path.join(folder, f), os.path.join(folder, stem + "_labels.txt")
                pieces = os.path.join(work, "pieces", cls, stem)
                cli("export", mesh, labels, "--out", pieces, "--per-label", "--format", "obj")
                before = json.loads(cli("info", mesh, "--labels", labels, "--json"))
                shape = os.path.join(work, "partnet", f"{cls}_{stem}")
                os.makedirs(os.path.join(shape, "objs"))
                leaves = []
                for i, label in enumerate(l["name"] for l in before["labels"]):
                    piece = f"{stem}_{label}.obj"
                    os.rename(os.path.join(pieces, piece), os.path.join(shape, "objs", f"new-{i}.obj"))
                    leaves.append({"name": label, "id": i + 1, "objs": [f"new-{i}"]})
                with open(os.path.join(shape, "result_after_merging.json"), "w") as t:
                    json.dump([{"name": cls.lower(), "id": 0, "children": leaves}], t)
                out = os.path.join(work, "imported", f"{cls}_{stem}.ply")
                os.makedirs(os.path.dirname(out), exist_ok=True)
                t0 = time.perf_counter()
                cli("import-partnet", shape, "--out", out)
                import_seconds += time.perf_counter() - t0
                after = json.loads(cli("info", out, "--labels", out[:-4] + ".json", "--json"))
                same = all(after[k] == before[k] for k in ("faces", "vertices", "components"))
                b = {l["name"]: l for l in before["labels"]}
                a = {l["name"]: l for l in after["labels"]}
                same = same and sorted(a) == sorted(b)
                for name, l in b.items():
                    if name not in a:
                        continue
                    same = same and a[name]["faces"] == l["faces"]
                    worst_area = max(worst_area, abs(a[name]["area"] - l["area"]) / before["total_area"])
                n += 1
                ok += same
                faces_total += before["faces"]
            print(f"{cls:10s} {ok:3d} of {n:3d} shapes identical (faces, vertices, components, labels' faces)")
            shapes += n
            exact += ok
    print(f"total      {exact:3d} of {shapes:3d}; largest label area difference {worst_area:.2e} of a shape's area")
    print(f"import-partnet: {import_seconds:.1f} s for {shapes} shapes ({faces_total} faces), process start included")


if __name__ == "__main__":
    main()
