#!/usr/bin/env python3
"""Analysis of map_seed_grid.sh's runs (docs/RESULTS.md "Where FMA's variation over seeds comes from"): per class,
the 5 x 5 grid of initial and refined means (rows: the SDF seed S, columns: the maps' seed M), the check that the
diagonal S = M reproduces the stored FMAS look, and the spread over M at a fixed S against the spread over S at a
fixed M (population SDs, averaged). Run from this folder."""
import json
import statistics as st

SEEDS = range(1, 6)
for c in ["Ant", "Cup"]:
    for key in ["initial_mean", "refined_mean"]:
        grid = [[json.load(open(f"mapseed_fmas_{c}_s{s}_m{m}.json"))[key] for m in SEEDS] for s in SEEDS]
        look = [json.load(open(f"dev_fmas_seed{s}_{c}.json"))[key] for s in SEEDS]
        print(f"{c} {key} (rows: SDF seed S = 1..5, columns: map seed M = 1..5)")
        for s, row in zip(SEEDS, grid):
            print(f"  S{s} " + " ".join(f"{x:5.1f}" for x in row) + f"   row mean {st.mean(row):.1f}")
        cols = [[grid[s][m] for s in range(5)] for m in range(5)]
        print("  column means " + " ".join(f"{st.mean(col):5.1f}" for col in cols))
        print(f"  diagonal equals the FMAS look: {all(abs(grid[i][i] - look[i]) < 1e-9 for i in range(5))}")
        over_m = st.mean(st.pstdev(row) for row in grid)
        over_s = st.mean(st.pstdev(col) for col in cols)
        print(f"  SD over the map seed at a fixed SDF seed {over_m:.1f}; over the SDF seed at a fixed map seed "
              f"{over_s:.1f}; all 25 runs: mean {st.mean(sum(grid, [])):.1f}")
