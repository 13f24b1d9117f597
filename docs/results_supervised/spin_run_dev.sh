#!/bin/bash
# S (defaults + spin images) on the 8 development classes, one at a time.
cd /work/wt/supervised
BIN=/tmp/spin/partscope-cli-a84bbb6
LOG=/tmp/spin/spin_log.txt
echo "binary $BIN (commit a84bbb6)" >> $LOG
echo "D-repro Glasses start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
/usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/Glasses --runs 5 --fixed-weights --cache build/cache --json > /tmp/spin/D2_Glasses.json
echo "D-repro Glasses end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
for C in Glasses Plier Octopus Table Teddy Chair Ant Cup; do
  if [ "$(date -u +%H%M)" -ge 1015 ]; then echo "$C not started: 10:15 limit" >> $LOG; continue; fi
  echo "S $C start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  /usr/bin/time -f "wall %e user %U" -a -o $LOG nice -n 5 $BIN eval supervised /work/shared/data/labeledDb/$C --runs 5 --fixed-weights --cache build/cache --json --spin-images > /tmp/spin/spin_$C.json
  echo "S $C end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
done
echo done >> $LOG
