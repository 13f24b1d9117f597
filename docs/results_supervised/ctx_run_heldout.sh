#!/bin/bash
# Held-out confirmation (run only after the development-class decision): D (defaults) and X
# (defaults + label context) on Airplane, Human, Fish, Hand, one at a time, same seed and splits.
cd /work/main
BIN=/tmp/ctx/partscope-cli-c1a4f3d
LOG=/tmp/ctx/ctx_heldout_log.txt
echo "binary $BIN (commit c1a4f3d)" >> $LOG
for C in Airplane Human Fish Hand; do
  for V in D X; do
    FLAG=""; [ $V = X ] && FLAG="--label-context"
    echo "$V $C start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
    /usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/$C --runs 5 --fixed-weights --cache build/cache --json $FLAG > /tmp/ctx/ctx_${V}_$C.json
    echo "$V $C end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  done
done
echo done >> $LOG
