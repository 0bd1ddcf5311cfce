#!/usr/bin/env bash
# The CPU render library calls no dynamics algorithm (docs/architecture.md): no undefined
# reference of the library (static archive or shared object) names RNEA, CRBA, ABA, the loops'
# inverse dynamics or KKT solve, or the dynamics of a state; the evaluation computes those into
# Data::dynamics and the drawers read them.
# usage: tests/render_symbols_check.sh LIBRARY     (prints every offending symbol; exit 1 if any)
set -uo pipefail
lib=${1:?usage: render_symbols_check.sh LIBRARY}
[ -f "$lib" ] || { echo "no library $lib"; exit 2; }
calls='kinviz::(rnea|biasForces|gravityForces|crba|aba|loopInverseDynamics|loopVelocityMap|solveKkt|dynamicsState|evaluateDynamics|LoopDynamics::)'
mapfile -t hits < <(nm -C --undefined-only "$lib" 2>/dev/null | grep -E "$calls" | sort -u)
nm -C --defined-only "$lib" >/dev/null 2>&1 || { echo "nm cannot read $lib"; exit 2; }
if [ "${#hits[@]}" -gt 0 ]; then
  printf 'render calls dynamics: %s\n' "${hits[@]}"
  exit 1
fi
echo "render symbols: ok"
