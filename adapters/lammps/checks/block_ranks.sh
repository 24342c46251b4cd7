#!/usr/bin/env bash
# Check (b) of docs/lammps.md: a drifting cohesive block with tangential history (block.in) gives
# the same kinetic, rotational and pair (elastic) energy and the same contact count
#   - on 1 rank, re-neighboured when the skin asks (~60 times in 3000 steps),
#   - on 1 rank, re-neighboured at every step (the history leaves and re-enters the neighbour
#     list 3000 times: pre_exchange / post_neighbor of contact_history_fix),
#   - on 2 ranks (atoms and their contact histories migrate between them),
#   - with `newton on` on 1, 2 and 4 ranks, and on 2 ranks re-neighboured at every step (a pair
#     across ranks is then computed by one rank only, and its history reaches the other through
#     the reverse communication of contact_history_fix's pre_exchange),
#   - split at step 1500: on 1 rank into two run commands, and on 2 ranks that write a restart
#     file which 1 rank reads and continues (the histories pass through the restart file); the
#     same with newton on for the first half and off for the second,
# for cohesive/jkr_hooke (history: the tangential spring), cohesive/dmt_hooke_hysteretic
# (spring and δ_0) and cohesive/jkr_hooke with rolling sds and twisting sds (spring, rolling
# displacement ψ and twist angle φ, whose reversal signs for the pair (j, i) are +1, the
# spring's −1: with −1 for ψ and φ (tried) the 2-rank and every-step runs differ by up to
# 1.9e-3 to 7e-3 of the total energy).
# Tolerance: the runs differ only in the order in which pair forces are summed, a rounding
# difference that the dynamics amplifies to ~1e-12 of the total energy over 3000 steps (measured);
# the check allows 1e-9 of the total energy per quantity, and contact counts must be equal.
# Losing the contact histories at each re-neighbouring (tried by disabling the re-matching in
# post_neighbor) changes the rotational energy by 0.08-0.98 and the pair energy by 0.02-0.23 of
# the total, and the contact count by up to 96 percent: far outside the tolerance. Leaving out the
# reverse communication of newton on (tried) loses the histories of the pairs across ranks: the
# 2-rank newton-on runs then differ by 1e-2 to 4e-2 of the total energy.
# Usage: block_ranks.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
deck=$(cd "$(dirname "$0")" && pwd)/block.in
cd "$work"
mpi_flags=(--oversubscribe)
[ "$(id -u)" = 0 ] && mpi_flags+=(--allow-run-as-root)

compare() {  # largest |difference| of ke, erotate, pe over the total energy; contact mismatches
  paste "$1" "$2" | awk '!/^#/ { e = $2 + $3 + $4; if (e < 0) e = -e;
      for (k = 2; k <= 4; k++) { d = $k - $(k + 5); if (d < 0) d = -d; if (d / e > worst) worst = d / e }
      if ($5 != $10) bad++; n++ }
    END { printf "%d %.3e %d\n", n, worst, bad }'
}

status=0
for case in jkr_hooke dmt_hooke_hysteretic jkr_hooke:rolling; do
  style=${case%%:*}
  parts=none
  [ "$case" = "$style" ] || parts=${case#*:}
  tag=$style
  [ "$parts" = none ] || tag=${tag}_$parts
  "$ours" -in "$deck" -var style $style -var parts $parts -var out ${tag}_1.txt -log none -screen none
  "$ours" -in "$deck" -var style $style -var parts $parts -var check no -var out ${tag}_1_every.txt -log none -screen none
  "$mpirun" "${mpi_flags[@]}" -np 2 "$ours" -in "$deck" -var style $style -var parts $parts -var out ${tag}_2.txt \
    -log none -screen none
  for ranks in 1 2 4; do
    "$mpirun" "${mpi_flags[@]}" -np $ranks "$ours" -in "$deck" -var style $style -var parts $parts -var newton on \
      -var out ${tag}_newton_$ranks.txt -log none -screen none
  done
  "$mpirun" "${mpi_flags[@]}" -np 2 "$ours" -in "$deck" -var style $style -var parts $parts -var newton on \
    -var check no -var out ${tag}_newton_2_every.txt -log none -screen none
  "$ours" -in "$deck" -var style $style -var parts $parts -var steps 1500 -var steps2 1500 -var out ${tag}_split.txt \
    -log none -screen none
  for newton in off on; do
    "$mpirun" "${mpi_flags[@]}" -np 2 "$ours" -in "$deck" -var style $style -var parts $parts -var steps 1500 \
      -var newton $newton -var restart 1 -var out ${tag}_first.txt -log none -screen none
    "$ours" -in "$(dirname "$deck")/block_continue.in" -var style $style -var parts $parts -var restart ${style}_${parts}.restart \
      -var out ${tag}_continued.txt -log none -screen none
    # the continued run prints steps 1500..3000: splice it after the first half
    { grep -v '^#' ${tag}_first.txt | awk '$1 < 1500'; grep -v '^#' ${tag}_continued.txt; } \
      > ${tag}_restarted_$newton.txt
  done
  for other in ${tag}_1_every ${tag}_2 ${tag}_newton_1 ${tag}_newton_2 ${tag}_newton_4 \
               ${tag}_newton_2_every; do
    read -r n worst bad < <(compare ${tag}_1.txt $other.txt)
    verdict=$(awk -v n="$n" -v w="$worst" -v b="$bad" 'BEGIN { print (n == 7 && w <= 1e-9 && b == 0) ? "ok" : "FAIL" }')
    echo "cohesive/$style (rolling, twisting: $parts), 1 rank vs $other: $n samples, max |d energy|/E = $worst, contact mismatches $bad: $verdict"
    [ "$verdict" = ok ] || status=1
  done
  awk '!/^#/ && !seen[$1]++' ${tag}_split.txt > ${tag}_split_once.txt  # step 1500 is printed twice
  for newton in off on; do
    read -r n worst bad < <(compare ${tag}_split_once.txt ${tag}_restarted_$newton.txt)
    verdict=$(awk -v n="$n" -v w="$worst" -v b="$bad" 'BEGIN { print (n == 7 && w <= 1e-9 && b == 0) ? "ok" : "FAIL" }')
    echo "cohesive/$style (rolling, twisting: $parts), split run on 1 rank vs 2 ranks (newton $newton) + restart file + 1 rank (newton off): $n samples, max |d energy|/E = $worst, contact mismatches $bad: $verdict"
    [ "$verdict" = ok ] || status=1
  done
done
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
