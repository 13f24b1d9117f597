#!/usr/bin/env python3
"""Labels carried to meshes another tool simplified: the 240 labeledDb shapes through gltfpack's simplifier.

Per class, the shapes are exported whole as .glb (partscope-cli export DIR --format glb: one named primitive per
label). gltfpack (meshoptimizer) simplifies each .glb to a share R of its triangles (-si R; with -sa, "aggressively,
disregarding quality"). gltfpack simplifies each primitive on its own, so the simplified file still knows which
part each triangle belongs to: that is the ground truth. The simplified mesh is converted to OFF with those labels
(partscope-cli convert X.glb X.off --labels-out X.json) into a truth folder. Then the labels of the ORIGINAL meshes
are carried to the simplified ones without looking at the truth (partscope-cli transfer-labels CLASSDIR SIMPLEDIR
--out OUT, the folder form), and scored against the truth (partscope-cli eval labels OUT TRUTHDIR --match names:
eq. 4.12, area-weighted). Prints one line per class and setting, then the means; writes nothing outside a temporary
folder.

Run from the repository root: python3 docs/results_transfer/gltfpack_simplified.py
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
SETTINGS = [("-si 0.25", ["-si", "0.25"]), ("-si 0.1 -sa", ["-si", "0.1", "-sa"])]


def run(*args):
    r = subprocess.run(list(args), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: {r.stderr}")
    return r.stdout


def main():
    if not os.path.isdir(DATA):
        sys.exit(f"{DATA} not found")
    if not shutil.which("gltfpack"):
        sys.exit("gltfpack not installed (apt install gltfpack)")
    classes = sorted(c for c in os.listdir(DATA) if os.path.isdir(os.path.join(DATA, c)))
    totals = {name: [] for name, _ in SETTINGS}
    faces = {name: [0, 0] for name, _ in SETTINGS}
    seconds = {name: 0.0 for name, _ in SETTINGS}
    with tempfile.TemporaryDirectory() as tmp:
        for c in classes:
            src = os.path.join(DATA, c)
            glb = os.path.join(tmp, c, "glb")
            run(CLI, "export", src, "--out", glb, "--format", "glb")
            for name, flags in SETTINGS:
                tag = name.replace(" ", "").replace("-", "_").replace(".", "")
                truth = os.path.join(tmp, c, "truth" + tag)
                out = os.path.join(tmp, c, "out" + tag)
                os.makedirs(truth)
                for f in sorted(os.listdir(glb)):
                    stem = f[: -len(".glb")]
                    packed = os.path.join(tmp, c, stem + tag + ".glb")
                    run("gltfpack", "-i", os.path.join(glb, f), "-o", packed, *flags)
                    run(CLI, "convert", packed, os.path.join(truth, stem + ".off"), "--labels-out",
                        os.path.join(truth, stem + ".json"))
                    faces[name][0] += json.loads(run(CLI, "info", os.path.join(glb, f), "--json"))["faces"]
                    faces[name][1] += json.loads(run(CLI, "info", os.path.join(truth, stem + ".off"), "--json"))[
                        "faces"]
                # The truth folder holds the simplified meshes with their truth beside them; the transfer reads
                # only the meshes (the folder form never looks at a target's labels).
                t0 = time.time()
                run(CLI, "transfer-labels", src, truth, "--out", out)
                seconds[name] += time.time() - t0
                r = json.loads(run(CLI, "eval", "labels", out, truth, "--match", "names", "--json"))
                scores = [s["accuracy"] for s in r["shapes"]]
                totals[name] += scores
                print(f"{c:10s} {name:12s} mean {sum(scores) / len(scores):6.2f}%  worst {min(scores):6.2f}%",
                      flush=True)
    for name, _ in SETTINGS:
        s = totals[name]
        print(f"gltfpack {name}: {len(s)} shapes, {faces[name][0]} faces simplified to {faces[name][1]} "
              f"({100.0 * faces[name][1] / faces[name][0]:.1f}%); labels carried from the originals agree with "
              f"gltfpack's parts on {sum(s) / len(s):.2f}% of the area on average (worst shape {min(s):.2f}%); "
              f"transfer-labels took {seconds[name]:.1f} s for the 12 folders")


if __name__ == "__main__":
    main()
