#!/usr/bin/env bash
# Check (e) of docs/lammps.md: the pair styles' batch kernels (pair_kernels.hpp) give the same
# bits as their scalar loop. The cohesive block of block.in (3000 steps, re-neighboured, newton
# off and on, 2 ranks) with the Hookean-JKR and the hysteretic law, and the two-sphere DMT
# collision of collision.in, the polydisperse DMT gas of poly_gas.in (diameters 0.8-1.2: each
# contact's law built in lanes from its own R*), and the 8-grain cluster of styles_smoke.in (one
# type) for every
# style whose law runs in the kernels, each run with the scalar loop only
# (COHESIVE_LAMMPS_ISA=none) and with every batch kernel this CPU runs (sse2, avx2, avx512): the
# final positions and velocities (and spins) of every grain, printed to 17 digits, must be
# identical.
# Why exactly: the kernels evaluate the scalar code's expressions in lanes without fused
# multiply-adds, and add each contact's force to its atoms in the scalar loop's order
# (pairs.hpp), so that a difference of one bit anywhere shows, and grows, in 3000 steps.
# Usage: batch_kernels.sh MPIRUN LMP_COHESIVE WORKDIR
set -euo pipefail
mpirun=$1; ours=$2; work=$3
checks=$(cd "$(dirname "$0")" && pwd)
cd "$work"
mpi=("$mpirun" --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
isas="sse2"
grep -qw avx2 /proc/cpuinfo 2>/dev/null && isas="$isas avx2"
grep -qw avx512dq /proc/cpuinfo 2>/dev/null && isas="$isas avx512"
status=0
run() {  # run NAME ISA ARGS...: the final state into batch_NAME_ISA.dump; the kernel used
  local name=$1 isa=$2; shift 2
  COHESIVE_LAMMPS_ISA=$isa "${mpi[@]}" -np 2 "$ours" "$@" -log none -screen batch_${name}_${isa}.screen \
    > /dev/null
  { grep -o 'batch kernel [a-z0-9]*' batch_${name}_${isa}.screen || true; } | head -1 | awk '{ print $3 }'
}
for case in jkr_hooke:off jkr_hooke:on dmt_hooke_hysteretic:off dmt_hooke_hysteretic:on; do
  style=${case%%:*}; newton=${case#*:}; name=block_${style}_$newton
  run "$name" none -in "$checks/block.in" -var style $style -var newton $newton \
    -var out /dev/null -var dump batch_${name}_none > /dev/null
  for isa in $isas; do
    used=$(run "$name" $isa -in "$checks/block.in" -var style $style -var newton $newton \
      -var out /dev/null -var dump batch_${name}_$isa)
    if [ "$used" = "$isa" ] && cmp -s batch_${name}_none.dump batch_${name}_$isa.dump; then
      echo "$name: batch kernel $isa = scalar loop, bit for bit: ok"
    else
      echo "$name: batch kernel $isa (used: ${used:-none}) differs from the scalar loop: FAIL"; status=1
    fi
  done
done
# the DMT collision writes its own trajectory file (collision.in)
COHESIVE_LAMMPS_ISA=none "$ours" -in "$checks/collision.in" -var model cohesive -var out batch_dmt_none.txt -log none -screen none
for isa in $isas; do
  COHESIVE_LAMMPS_ISA=$isa "$ours" -in "$checks/collision.in" -var model cohesive -var out batch_dmt_$isa.txt \
    -log none -screen batch_dmt_$isa.screen
  if grep -q "batch kernel $isa" batch_dmt_$isa.screen && cmp -s batch_dmt_none.txt batch_dmt_$isa.txt; then
    echo "dmt collision: batch kernel $isa = scalar loop, bit for bit: ok"
  else
    echo "dmt collision: batch kernel $isa differs from the scalar loop: FAIL"; status=1
  fi
done
# the polydisperse gas of poly_gas.in (cohesive/dmt_hertz: each contact's law from its own R* in
# lanes, per_radius_contact)
COHESIVE_LAMMPS_ISA=none "$ours" -in "$checks/poly_gas.in" -var model cohesive -var out batch_gas_none.txt -log none -screen none
for isa in $isas; do
  COHESIVE_LAMMPS_ISA=$isa "$ours" -in "$checks/poly_gas.in" -var model cohesive -var out batch_gas_$isa.txt \
    -log none -screen batch_gas_$isa.screen
  if grep -q "batch kernel $isa" batch_gas_$isa.screen && cmp -s batch_gas_none.txt batch_gas_$isa.txt; then
    echo "polydisperse dmt gas: batch kernel $isa = scalar loop, bit for bit: ok"
  else
    echo "polydisperse dmt gas: batch kernel $isa differs from the scalar loop: FAIL"; status=1
  fi
done
# every style on the one-type cluster (the parameters of styles_smoke.sh); a style whose law has
# no lanes reports no kernel and is skipped
while IFS='|' read -r style coeffs spacing; do
  tag=${style#cohesive/}
  smoke=(-in "$checks/styles_smoke.in" -var style "$style" -var coeffs "$coeffs" -var coeffs2 "$coeffs"
         -var spacing "$spacing" -var upper 1 -var out /dev/null)
  COHESIVE_LAMMPS_ISA=none "$ours" "${smoke[@]}" -var final batch_smoke_${tag}_none.dump -log none -screen none
  for isa in $isas; do
    COHESIVE_LAMMPS_ISA=$isa "$ours" "${smoke[@]}" -var final batch_smoke_${tag}_$isa.dump -log none \
      -screen batch_smoke_${tag}_$isa.screen
    if ! grep -q "batch kernel" batch_smoke_${tag}_$isa.screen; then
      echo "$style: no batch kernel (scalar loop)"; break
    fi
    if grep -q "batch kernel $isa" batch_smoke_${tag}_$isa.screen &&
       cmp -s batch_smoke_${tag}_none.dump batch_smoke_${tag}_$isa.dump; then
      echo "$style cluster: batch kernel $isa = scalar loop, bit for bit: ok"
    else
      echo "$style cluster: batch kernel $isa differs from the scalar loop: FAIL"; status=1
    fi
  done
done <<'EOF2'
cohesive/jkr_hooke|1.0e5 10.0 20.0|0.9996
cohesive/dmt_hertz|1.0e5 1000.0 0.3 1.0|0.998
cohesive/dmt_hooke_hysteretic|1.0e5 5.0e5 10.0 20.0|0.9999
cohesive/jkr|1.0e5 400.0 0.3 20.0|0.99
cohesive/luding|1.0e5 5.0e5 1.0e5 0.02 20.0|0.99
cohesive/hertz_sjkr|1.0e5 1000.0 0.3 1000.0|0.998
cohesive/hertz_sjkr2|1.0e5 1000.0 0.3 1000.0|0.993
cohesive/hooke_reversible_adhesion|1.0e5 20.0 10.0 1.0e4|0.9999
cohesive/hooke_irreversible_adhesion|1.0e5 20.0 10.0 1.0e4|0.9999
cohesive/hooke_liquid_bridge|1.0e5 20.0 1.0e-3 1.0 0.2 0.0 0.0|0.99997
cohesive/hertz_liquid_bridge|1.0e5 1000.0 0.3 1.0e-3 1.0 0.2 1.0e-3 1.0e-4|0.998
EOF2
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
