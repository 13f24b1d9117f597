"""Tables of docs/RESULTS.md "The segmentation benchmark's measures" from run_methods.sh's eval labels JSON."""
import json, math, os, sys

root = sys.argv[1]
classes = "Airplane Ant Chair Cup Fish Glasses Hand Human Octopus Plier Table Teddy".split()
methods = [("coseg", "co-segmentation (ch. 4, seed 1)"), ("model1", "supervised, one training shape (ch. 3)"),
           ("consensus", "consensus of five such models, filled")]
keys = ["cut_discrepancy", "hamming_distance", "rand_index_error", "global_consistency_error",
        "local_consistency_error"]
load = lambda c, m: json.load(open(os.path.join(root, f"{c}-{m}.json")))

print("| method | accuracy eq. 4.12 (%) | mean IoU (%) | CD | HD | RI error | GCE | LCE |")
print("|---|---|---|---|---|---|---|---|")
for m, title in methods:
    acc = sum(load(c, m)["mean"] for c in classes) / 12
    iou = sum(load(c, m)["mean_iou"] for c in classes) / 12
    means = [sum(load(c, m)["segmentation_means"][k] for c in classes) / 12 for k in keys]
    print(f"| {title} | {acc:.1f} | {iou:.1f} | " + " | ".join(f"{x:.3f}" for x in means) + " |")

print()
print("| Class | " + " | ".join(f"{m}: acc / mIoU / RI / CD" for m, _ in methods) + " |")
print("|---|" + "---|" * len(methods))
for c in classes:
    cells = []
    for m, _ in methods:
        j = load(c, m)
        s = j["segmentation_means"]
        cells.append(f"{j['mean']:.1f} / {j['mean_iou']:.1f} / {s['rand_index_error']:.3f} / {s['cut_discrepancy']:.3f}")
    print(f"| {c} | " + " | ".join(cells) + " |")

# Per shape: how the measures order the shapes against eq. 4.12 (Pearson correlation over every shape of every method).
xs = {k: [] for k in ["accuracy", "iou"] + keys}
for c in classes:
    for m, _ in methods:
        for s in load(c, m)["shapes"]:
            if not s["evaluated"] or s["segmentation"]["cut_discrepancy"] is None:
                continue
            xs["accuracy"].append(s["accuracy"])
            xs["iou"].append(s["iou"])
            for k in keys:
                xs[k].append(s["segmentation"][k])
def pearson(a, b):
    n = len(a); ma = sum(a) / n; mb = sum(b) / n
    cov = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    return cov / math.sqrt(sum((x - ma) ** 2 for x in a) * sum((y - mb) ** 2 for y in b))
print()
print(f"correlation with the accuracy of eq. 4.12 over {len(xs['accuracy'])} shape results: " +
      ", ".join(f"{k} {pearson(xs['accuracy'], xs[k]):+.2f}" for k in ["iou"] + keys))
