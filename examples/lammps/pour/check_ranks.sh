#!/usr/bin/env bash
# Check (P) of docs/lammps.md: in.pour on 1 and on 2 ranks (the two ranks side by side, the pile
# across their boundary). What can be compared, and how closely:
#   - the grains inserted, exactly: fix pour draws every grain (place, diameter, velocity) from
#     one random stream that all ranks share, and tests it for overlap against the grains in
#     its insertion cylinder, which are only grains still falling freely (each batch leaves the
#     cylinder, 12 d above the pile, before the next; in free fall grains do not collide and move
#     the same on any ranks). So both runs insert the same 800 grains: same count, and the same
#     sum of radii up to the order of the summation (1e-12 relative allowed); none is lost.
#   - the pile, statistically only: the pour is chaotic (grains collide hundreds of times, and
#     the ranks' different summation orders grow from 1e-16 to O(d)), so the two runs are two
#     realizations of the same pour. Eight realizations with the same grains (1, 2, 3, 4 ranks,
#     newton on on 1 and 2 ranks, sorting every 50 steps, a larger skin) gave a mean centre
#     height of 7.697 mm with standard deviation 0.027 mm (0.35%), 1688 +- 14 pair contacts
#     (0.8%) and 283 +- 3.8 wall contacts (1.3%); the difference of two realizations has sqrt(2)
#     times that spread, and about 4 of its standard deviations are allowed (2.0%, 4.6%, 7.5%):
#     mean height within 2%, pair contacts within 5%, wall contacts within 8%. Not loose: the
#     pile's own statistics set it; a change of the physics shows far outside (below).
#   - the physics, absolutely, on each run: no two grains overlap by more than 0.02 d and no grain
#     a wall by more than 0.02 d (measured: 0.004 d; the contacts carry a few grains' weight and
#     the adhesion, delta ~ (N/k_n)^(2/3) ~ 3 um); and the pile stands (mean centre height
#     between 3 d and 5 d). A cutoff that ignored the grains fix pour inserts (the pair style's
#     cutoff measured on the empty box: no pair is ever in the neighbour list) lets the grains
#     fall through one another: overlaps of 1.15 d and a mean height of 0.6 d.
# Usage: check_ranks.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/in.pour
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
"$ours" -in "$deck" -var out pour_1.dump -log pour_1.log -screen none
"${mpi[@]}" -np 2 "$ours" -in "$deck" -var out pour_2.dump -log pour_2.log -screen none

# The largest overlap between two grains, and between a grain and a wall (floor, x and y walls
# at 0 and 10 d), in d.
overlaps() {
  awk 'f && NF >= 5 { n++; r[n] = $2; x[n] = $3; y[n] = $4; z[n] = $5 } /^ITEM: ATOMS/ { f = 1 }
       END { d = 0.002; L = 10 * d; m = -1; w = -1
             for (i = 1; i <= n; i++) {
               for (j = i + 1; j <= n; j++) {
                 dx = x[i] - x[j]; dy = y[i] - y[j]; dz = z[i] - z[j]; s = r[i] + r[j]
                 if (dx > s || -dx > s || dy > s || -dy > s || dz > s || -dz > s) continue
                 o = s - sqrt(dx * dx + dy * dy + dz * dz); if (o > m) m = o }
               split((r[i] - z[i]) " " (r[i] - x[i]) " " (x[i] + r[i] - L) " " (r[i] - y[i]) " " (y[i] + r[i] - L), ow, " ")
               for (k = 1; k <= 5; k++) if (ow[k] + 0 > w) w = ow[k] + 0 }
             printf "%.3e %.3e\n", m / d, w / d }' "$1"
}
status=0
declare -A requested present height contacts walls radii
for ranks in 1 2; do
  read -r _ requested[$ranks] present[$ranks] height[$ranks] contacts[$ranks] walls[$ranks] _ radii[$ranks] \
    < <(grep '^RESULT' pour_$ranks.log | tail -n 1)
  read -r pair_overlap wall_overlap < <(overlaps pour_$ranks.dump)
  v=$(awk -v n="${present[$ranks]}" -v want="${requested[$ranks]}" -v h="${height[$ranks]}" \
        -v p="$pair_overlap" -v w="$wall_overlap" \
        'BEGIN { print (n == want && p <= 0.02 && w <= 0.02 && h >= 3 * 0.002 && h <= 5 * 0.002) ? "ok" : "FAIL" }')
  [ "$v" = ok ] || status=1
  echo "$ranks rank(s): ${present[$ranks]} grains inserted (${requested[$ranks]} requested, none lost), mean height ${height[$ranks]} m," \
       "${contacts[$ranks]} pair and ${walls[$ranks]} wall contacts, largest overlap $pair_overlap d (grains)," \
       "$wall_overlap d (walls): $v"
done
read -r v dh dc dw dr < <(awk -v n1="${present[1]}" -v n2="${present[2]}" -v h1="${height[1]}" -v h2="${height[2]}" \
    -v c1="${contacts[1]}" -v c2="${contacts[2]}" -v w1="${walls[1]}" -v w2="${walls[2]}" \
    -v r1="${radii[1]}" -v r2="${radii[2]}" \
  'function rel(a, b) { d = (a - b) / (a > b ? a : b); return d < 0 ? -d : d }
   BEGIN { dh = rel(h1, h2); dc = rel(c1, c2); dw = rel(w1, w2); dr = rel(r1, r2)
           ok = (n1 == n2 && dr <= 1e-12 && dh <= 0.02 && dc <= 0.05 && dw <= 0.08)
           printf "%s %.3e %.3e %.3e %.3e\n", ok ? "ok" : "FAIL", dh, dc, dw, dr }')
[ "$v" = ok ] || status=1
echo "1 vs 2 ranks: grains ${present[1]} and ${present[2]}, sum of radii differs by $dr (allowed 1e-12);" \
     "mean height by $dh (allowed 0.02), pair contacts by $dc (0.05), wall contacts by $dw (0.08): $v"
[ "$status" = 0 ] && echo PASS || echo FAIL
exit "$status"
