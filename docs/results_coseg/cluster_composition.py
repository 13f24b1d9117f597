#!/usr/bin/env python3
"""A diagnostic that uses the truth: what each stage-3 cluster holds. Reads the --segments-csv file of an
`eval coseg` run and prints, per cluster, its number of segments, its mean share of a shape's area, the shares of
the true parts in its area (area-weighted) and how many shapes have as many segments in it as in some other cluster
(equal counts in every shape is what a pair of mirror-image parts split into two clusters looks like). Run:

    python3 cluster_composition.py seg.csv
"""
import collections
import csv
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: cluster_composition.py SEGMENTS_CSV")
    rows = list(csv.DictReader(open(sys.argv[1])))
    shapes = sorted(set(r["shape"] for r in rows))
    truth = collections.defaultdict(collections.Counter)
    count = collections.Counter()
    per_shape = collections.defaultdict(collections.Counter)
    for r in rows:
        truth[r["cluster"]][r["truth"]] += float(r["area_fraction"])
        count[r["cluster"]] += 1
        per_shape[r["shape"]][r["cluster"]] += 1
    clusters = sorted(truth, key=int)
    for c in clusters:
        total = sum(truth[c].values())
        parts = " ".join(f"{k} {v / total:.2f}" for k, v in truth[c].most_common())
        print(f"cluster {c}: {count[c]} segments, {total / len(shapes):.3f} of a shape's area; {parts}")
    for i, a in enumerate(clusters):
        for b in clusters[i + 1:]:
            both = [s for s in shapes if per_shape[s][a] or per_shape[s][b]]
            equal = sum(per_shape[s][a] == per_shape[s][b] for s in both)
            print(f"clusters {a} and {b}: equal segment counts in {equal} of {len(both)} shapes")


if __name__ == "__main__":
    main()
