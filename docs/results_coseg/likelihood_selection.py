#!/usr/bin/env python3
"""Diagnostic on stored runs (no new run): does the stage-4 model log-likelihood that `eval coseg --json`
reports (or another truth-free score of that JSON) rank the runs of one class by their refined accuracy? Uses the default and the RSB and RSD runs,
seeds 1-5, on the dev half: all three fit the same Gaussians (eq. 4.7) over the same three face
descriptors, so their likelihoods are comparable within a class. Run from this folder."""
import json
import math
import statistics as st

CLASSES = ["Ant", "Chair", "Cup", "Hand", "Octopus", "Plier"]
VARIANTS = {"default": "seed{s}_{c}.json", "rsd": "dev_rsd_seed{s}_{c}.json", "rsb": "dev_rsb_seed{s}_{c}.json"}


def ranks(x):
    order = sorted(range(len(x)), key=lambda i: x[i])
    r = [0] * len(x)
    for k, i in enumerate(order):
        r[i] = k
    return r


# Other truth-free scores in the same JSON, checked the same way after the likelihood.
SCORES = {
    "likelihood": lambda d: d["model_log_likelihood"],
    "mean share of shapes per cluster": lambda d: st.mean(d["cluster_shapes"]) / len(d["shapes"]),
    "entropy of the cluster priors": lambda d: -sum(p * math.log(p) for p in d["cluster_priors"] if p > 0),
}

for score_name, score in SCORES.items():
    print(score_name)
    picked = []
    for c in CLASSES:
        x, acc = [], []
        for pattern in VARIANTS.values():
            for s in range(1, 6):
                d = json.load(open(pattern.format(s=s, c=c)))
                x.append(score(d))
                acc.append(d["refined_mean"])
        rho = st.correlation(ranks(x), ranks(acc))
        best = acc[x.index(max(x))]
        picked.append(best)
        print(f"  {c:8s} Spearman(score, refined) {rho:+.2f}  run with the highest score: refined {best:.1f}"
              f"  (mean of the 15 runs {st.mean(acc):.1f}, default's five {st.mean(acc[:5]):.1f})")
    print(f"  dev mean refined of the highest-scoring runs: {st.mean(picked):.1f}")

# Fortieth session, after candidate 36's look: the same question for the runs with functional maps in stage 3.
# FMA (row 34) and FMAS (row 36) share stages 1-4 at a seed, so their likelihoods are equal in pairs; each keeps its
# own refinement. Seeds 1-5 only: these are the runs the look scored, so this is in-sample.
print("likelihood over the map-affinity runs (FMA and FMAS share it per seed)")
for variant in ["fma", "fmas"]:
    picked, means = [], []
    for c in CLASSES:
        x, acc = [], []
        for s in range(1, 6):
            d = json.load(open(f"dev_{variant}_seed{s}_{c}.json"))
            x.append(d["model_log_likelihood"])
            acc.append(d["refined_mean"])
        rho = st.correlation(ranks(x), ranks(acc))
        best = acc[x.index(max(x))]
        picked.append(best)
        means.append(st.mean(acc))
        print(f"  {variant:5s} {c:8s} Spearman(likelihood, refined) {rho:+.2f}  highest: seed {x.index(max(x)) + 1}"
              f" refined {best:.1f}  (five-seed mean {st.mean(acc):.1f}, best {max(acc):.1f})")
    print(f"  {variant}: dev mean refined of the highest-likelihood runs {st.mean(picked):.2f}"
          f" (five-seed mean {st.mean(means):.2f})")
