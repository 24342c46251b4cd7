#!/usr/bin/env bash
# Check (I) of docs/lammps.md: in.incline (720 cohesive grains flowing down a rough incline at
# 25 degrees, 400000 steps) on 1 and on 2 ranks. What can be compared, and how closely:
#   - the grains, exactly: none is lost on either run (720 flowing grains at the end).
#   - the flow, statistically only: the flow is chaotic, and near its stopping angle (at 22
#     degrees the same deck stops: mean velocity 0.11 sqrt(g d) and falling at the end), so the
#     two runs are two realizations of one flow. Six realizations (the deck on 1 and on 2 ranks,
#     and on 1 rank with -var seed 101, 202, 303, 404) gave, averaged over the last quarter, a mean
#     downslope velocity of 0.60 sqrt(g d) with standard deviation 0.046 (7.7%), 534 +- 31 pair
#     contacts (5.8%) and a mean height of the centres of 3.18 +- 0.06 d (1.9%). The difference of
#     two realizations has sqrt(2) times that spread; about 4 of its standard deviations are
#     allowed: the velocities within 45%, the contacts within 33%, the heights within 11%.
#   - the regime, on each run: a steady flow, neither stopped nor accelerating: mean velocity
#     between 0.3 and 0.9 sqrt(g d) (at 22 degrees 0.11; at 30 degrees the layer accelerates past
#     1.5 and thins to 200 contacts), and more than 300 pair contacts (a dense flow).
# Usage: check_ranks.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/in.incline
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
"$ours" -in "$deck" -var profile incline_profile_1.txt -log incline_1.log -screen none
"${mpi[@]}" -np 2 "$ours" -in "$deck" -var profile incline_profile_2.txt -log incline_2.log -screen none
status=0
declare -A grains velocity height contacts
for ranks in 1 2; do
  read -r _ grains[$ranks] velocity[$ranks] height[$ranks] _ contacts[$ranks] \
    < <(grep '^RESULT' incline_$ranks.log | tail -n 1)
  v=$(awk -v n="${grains[$ranks]}" -v u="${velocity[$ranks]}" -v c="${contacts[$ranks]}" \
        'BEGIN { print (n == 720 && u >= 0.3 && u <= 0.9 && c > 300) ? "ok" : "FAIL" }')
  [ "$v" = ok ] || status=1
  echo "$ranks rank(s): ${grains[$ranks]} grains, mean velocity ${velocity[$ranks]} sqrt(g d)," \
       "mean height ${height[$ranks]} d, ${contacts[$ranks]} contacts: $v"
done
read -r v du dh dc < <(awk -v u1="${velocity[1]}" -v u2="${velocity[2]}" -v h1="${height[1]}" \
    -v h2="${height[2]}" -v c1="${contacts[1]}" -v c2="${contacts[2]}" \
  'function rel(a, b) { d = (a - b) / (a > b ? a : b); return d < 0 ? -d : d }
   BEGIN { du = rel(u1, u2); dh = rel(h1, h2); dc = rel(c1, c2)
           printf "%s %.3f %.3f %.3f\n", (du <= 0.45 && dh <= 0.11 && dc <= 0.33) ? "ok" : "FAIL", du, dh, dc }')
[ "$v" = ok ] || status=1
echo "1 vs 2 ranks: velocity differs by $du (allowed 0.45), height by $dh (0.11), contacts by $dc (0.33): $v"
[ "$status" = 0 ] && echo PASS || echo FAIL
exit "$status"
