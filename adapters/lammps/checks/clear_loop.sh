#!/usr/bin/env bash
# Check (d) of docs/lammps.md: a deck that loops over `clear` (clear_loop.in) runs the cohesive
# styles in every pass, and every pass, the same deck from the same seed, ends in the same
# state (its RESULT line, the kinetic energy to 15 digits). Before lmp_cohesive registered the
# styles again after `clear`, the second pass stopped at "Unrecognized pair style".
# Usage: clear_loop.sh LMP_COHESIVE WORKDIR
set -euo pipefail
ours=$1; work=$2
deck=$(cd "$(dirname "$0")" && pwd)/clear_loop.in
cd "$work"
"$ours" -in "$deck" -log none -screen clear_loop.screen
grep '^RESULT' clear_loop.screen | tee clear_loop.txt
passes=$(wc -l < clear_loop.txt)
distinct=$(awk '{ print $5 }' clear_loop.txt | sort -u | wc -l)
if [ "$passes" -ne 3 ] || [ "$distinct" -ne 1 ]; then
  echo "clear_loop: $passes passes (want 3), $distinct distinct results (want 1)" >&2
  exit 1
fi
echo "clear_loop: 3 passes after clear, the same result in each"
