#!/bin/bash
# The thesis protocol with grid search, new default (label context on), all 12 classes, one at a time.
# First: the new binary must reproduce X on Glasses (ctx_Glasses.json) exactly.
cd /work/main
BIN=/tmp/ctx/partscope-cli-6663e71
LOG=/tmp/ctx/ctx_grid_log.txt
echo "binary $BIN (commit 6663e71)" >> $LOG
echo "X-repro Glasses start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
/usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/Glasses --runs 5 --fixed-weights --cache build/cache --json > /tmp/ctx/ctx_Xrepro_Glasses.json
echo "X-repro Glasses end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
for C in Airplane Ant Fish Hand Human Octopus Glasses Plier Chair Cup Table Teddy; do
  if [ "$(date -u +%H%M)" -ge 0600 ]; then echo "$C not started: 06:00 limit" >> $LOG; continue; fi
  echo "grid $C start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  /usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/$C --runs 5 --cache build/cache --json > /tmp/ctx/gridctx_$C.json
  echo "grid $C end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
done
echo done >> $LOG
