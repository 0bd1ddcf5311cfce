#!/usr/bin/env bash
# The layers include only downwards (docs/architecture.md):
#   kinematics/  includes nothing from render/ or app/;
#   render/      includes nothing from app/, and its CPU files (all but gl_*) no render/gl_*
#                header (the CPU library `render` builds without GL);
#   GL headers (<GL/...>, <EGL/...>, OSMesa, render/gl_loader.hpp, render/gl_native.hpp) are
#   included only by render/gl_* files and the app's GL glue (app/imgui_gl.*);
#   render/      includes no dynamics algorithm (RNEA, CRBA, ABA, the loops' KKT solve, the
#                simulation): the evaluation computes the dynamics the pictures show into
#                Data::dynamics (kinematics/dynamics_state.hpp), the drawers only read it.
# usage: tests/layering_check.sh SOURCE_DIR     (prints every offending line; exit 1 if any)
set -uo pipefail
root=${1:?usage: layering_check.sh SOURCE_DIR}
cd "$root" || exit 2
bad=0
report() {  # report WHAT LINES...
  local what=$1
  shift
  if [ -n "$*" ]; then
    printf '%s\n' "$@" | sed "s|^|layering: $what: |"
    bad=1
  fi
}
sources() { find "$@" -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort; }

mapfile -t lines < <(sources kinematics | xargs grep -nE '#include +"(render|app)/' || true)
report "kinematics includes render/ or app/" "${lines[@]}"

mapfile -t lines < <(sources render | xargs grep -nE '#include +"app/' || true)
report "render includes app/" "${lines[@]}"

mapfile -t lines < <(sources render | grep -v '^render/gl_' | xargs grep -nE '#include +"render/gl_' || true)
report "a CPU render file includes a GL file" "${lines[@]}"

gl='#include +(<(GL|EGL|GLES[0-9]*|KHR)/|<[^>]*osmesa|"render/gl_(loader|native)\.hpp")'
mapfile -t lines < <(sources kinematics render app tests bench | grep -vE '^(render/gl_|app/imgui_gl\.)' |
  xargs grep -nE "$gl" || true)
report "GL headers outside render/gl_* and app/imgui_gl" "${lines[@]}"

dyn='#include +"kinematics/(rnea|crba|aba|articulated_inertia|dynamics_data|dynamics_state|dynamics_step|loop_dynamics|loop_inverse_dynamics|simulation)\.hpp"'
mapfile -t lines < <(sources render | xargs grep -nE "$dyn" || true)
report "render includes a dynamics algorithm (the evaluation fills Data::dynamics)" "${lines[@]}"

[ "$bad" = 0 ] && echo "layering: ok"
exit "$bad"
