#!/bin/bash
# Training time of 12 chairs (no cache) and joint labeling of a 30K-face pair, new default (label context).
BIN=/tmp/ctx/partscope-cli-6663e71
LOG=/tmp/ctx/timing_log.txt
D=/work/shared/data/labeledDb
for i in 1 2; do
  echo "train chair12 run $i start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  /usr/bin/time -f "wall %e user %U" -a -o $LOG $BIN train /tmp/chair12 --out /tmp/ctx/chair12.model --no-cache --quiet >> $LOG 2>&1
done
$BIN train /tmp/chair12 --out /tmp/ctx/chair12c.model --no-grid-search --cache /tmp/ctx/supcache --quiet >> $LOG 2>&1
$BIN correspond /tmp/ctx/chair12c.model $D/Cup/21.off $D/Cup/22.off --out /tmp/ctx/supcorr --cache /tmp/ctx/supcache --quiet > /dev/null 2>&1  # warm the cache
for i in 1 2 3; do
  echo "correspond run $i start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)" >> $LOG
  /usr/bin/time -f "wall %e user %U" -a -o $LOG $BIN correspond /tmp/ctx/chair12c.model $D/Cup/21.off $D/Cup/22.off --out /tmp/ctx/supcorr --cache /tmp/ctx/supcache --json >> $LOG 2>&1
done
echo done >> $LOG
