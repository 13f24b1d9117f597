#!/usr/bin/env python3
"""Writes two folders of PartScope label JSON files for one class, in the SAME colours per part:
the co-segmentation result with each cluster renamed to its matched ground-truth part (eq. 4.12's
one matching for the set, `matching` of `eval coseg --json`), and the ground truth itself.
Usage: matched_sheets.py CLASSDIR RESULTDIR EVAL.json OUT_RESULT OUT_TRUTH"""
import json, os, sys
cls, res, ev, out_res, out_truth = sys.argv[1:6]
e = json.load(open(ev))
names, match = e['truth_labels'], e['matching']
palette = ['#e6194b', '#3cb44b', '#0082c8', '#ffe119', '#f58230', '#911eb4', '#46f0f0', '#f032e6']
labels = [{'id': i, 'name': n, 'colour': palette[i % len(palette)]} for i, n in enumerate(names)]
os.makedirs(out_res, exist_ok=True); os.makedirs(out_truth, exist_ok=True)
for f in sorted(os.listdir(cls)):
    if not f.endswith('.off'): continue
    stem = f[:-4]
    r = json.load(open(os.path.join(res, stem + '.json')))
    r['face_labels'] = [match[k] if k >= 0 else -1 for k in r['face_labels']]
    r['labels'] = labels
    json.dump(r, open(os.path.join(out_res, stem + '.json'), 'w'))
    lines = open(os.path.join(cls, stem + '_labels.txt')).read().split('\n')
    fl = [-1] * r['faces']
    for i in range(0, len(lines) - 1, 2):
        if not lines[i].strip(): continue
        for x in lines[i + 1].split(): fl[int(x) - 1] = names.index(lines[i].strip())
    t = dict(r); t['face_labels'] = fl
    json.dump(t, open(os.path.join(out_truth, stem + '.json'), 'w'))
