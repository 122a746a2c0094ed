#!/bin/sh
# Throughput of `magswim survey`: jobs per second on one process of one
# thread, then on two processes of one thread each (shards 0/2 and 1/2), for
# quick or full studies; prints wall and CPU seconds and checks that the two
# runs merge to the same bytes.
#   scripts/survey-scaling.sh [N] [--quick]      (MAGSWIM=/path/to/magswim)
set -eu
N=${1:-30}; QUICK=${2:-}
M=${MAGSWIM:-magswim}
d=$(mktemp -d)
t() { /usr/bin/time -f "%e %U" "$@" 2>&1 >/dev/null | tail -1; }
one=$(t env RAYON_NUM_THREADS=1 "$M" survey --swimmers "$N" --seed 3 $QUICK --out "$d/p1.jsonl" --quiet)
two=$(t sh -c "RAYON_NUM_THREADS=1 '$M' survey --swimmers $N --seed 3 $QUICK --shard 0/2 --out '$d/s0.jsonl' --quiet &
               RAYON_NUM_THREADS=1 '$M' survey --swimmers $N --seed 3 $QUICK --shard 1/2 --out '$d/s1.jsonl' --quiet & wait")
"$M" survey merge "$d/p1.jsonl" --out "$d/m1.jsonl" >/dev/null
"$M" survey merge "$d/s0.jsonl" "$d/s1.jsonl" --out "$d/m2.jsonl" >/dev/null
cmp -s "$d/m1.jsonl" "$d/m2.jsonl" && same=identical || same=DIFFERENT
echo "$one" "$two" | awk -v n="$N" -v same="$same" '{
  printf "1 process : %6.1f s wall, %6.1f s CPU: %.3f jobs/s, %.3f jobs per CPU-second\n", $1, $2, n / $1, n / $2;
  printf "2 processes: %6.1f s wall, %6.1f s CPU: %.3f jobs/s (speed-up %.2f)\n", $3, $4, n / $3, $1 / $3;
  printf "merged outputs: %s\n", same }'
uptime
rm -rf "$d"
