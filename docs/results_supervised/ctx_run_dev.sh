#!/bin/bash
# X (defaults + label context) on the 8 development classes, one at a time, after reproducing D on Glasses.
cd /work/main
BIN=/tmp/ctx/partscope-cli-c1a4f3d
LOG=/tmp/ctx/ctx_log.txt
echo "binary $BIN (commit c1a4f3d)" >> $LOG
echo "D-repro Glasses start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
/usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/Glasses --runs 5 --fixed-weights --cache build/cache --json > /tmp/ctx/ctx_Drepro_Glasses.json
echo "D-repro Glasses end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
for C in Glasses Plier Octopus Table Teddy Chair Ant Cup; do
  if [ "$(date -u +%H%M)" -ge 0600 ]; then echo "$C not started: 06:00 limit" >> $LOG; continue; fi
  echo "X $C start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  /usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/$C --runs 5 --fixed-weights --cache build/cache --json --label-context > /tmp/ctx/ctx_$C.json
  echo "X $C end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
done
echo done >> $LOG
