#!/usr/bin/env bash
# The layers include only downwards, core -> scene -> render -> app (docs/architecture.md):
#   kinematics/ but scene/ (the maths core) includes nothing of kinematics/scene/, render/ or
#                app/, and no yaml-cpp: the core reads no files and knows no picture settings;
#   kinematics/scene/  (the scene layer) includes nothing of render/ or app/;
#   render/      includes nothing from app/, and its CPU part (all but render/backends/gl/) no
#                header of render/backends/gl/ (the CPU library `render` builds without GL);
#   GL headers (<GL/...>, <EGL/...>, OSMesa, the GL loader and native context headers) are
#                included only in render/backends/gl/ and the viewer's GL glue
#                (app/viewer/imgui_gl.*);
#   render/      includes nothing of kinematics/dynamics/ (RNEA, CRBA, ABA, the loops' KKT solve,
#                the simulation): the evaluation computes the dynamics the pictures show into
#                Data::dynamics (kinematics/multibody/data.hpp), the drawers only read it;
#   assimp (<assimp/...>) is included only by kinematics/scene/mesh/'s file reader: the rest of
#                kinviz sees meshes as kinematics/scene/mesh/triangle_mesh.hpp.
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
core() { sources kinematics | grep -v '^kinematics/scene/'; }

mapfile -t lines < <(core | xargs grep -nE '#include +("(kinematics/scene|render|app)/|<yaml-cpp/)' || true)
report "the core includes the scene layer, render/, app/ or yaml-cpp" "${lines[@]}"

mapfile -t lines < <(sources kinematics/scene | xargs grep -nE '#include +"(render|app)/' || true)
report "the scene layer includes render/ or app/" "${lines[@]}"

mapfile -t lines < <(sources render | xargs grep -nE '#include +"app/' || true)
report "render includes app/" "${lines[@]}"

mapfile -t lines < <(sources render | grep -v '^render/backends/gl/' |
  xargs grep -nE '#include +"render/backends/gl/' || true)
report "a CPU render file includes a GL file" "${lines[@]}"

gl='#include +(<(GL|EGL|GLES[0-9]*|KHR)/|<[^>]*osmesa|"render/backends/gl/gl_(loader|native)\.hpp")'
mapfile -t lines < <(sources kinematics render app tests bench |
  grep -vE '^(render/backends/gl/|app/viewer/imgui_gl\.)' | xargs grep -nE "$gl" || true)
report "GL headers outside render/backends/gl/ and app/viewer/imgui_gl" "${lines[@]}"

mapfile -t lines < <(sources render | xargs grep -nE '#include +"kinematics/dynamics/' || true)
report "render includes a dynamics algorithm (the evaluation fills Data::dynamics)" "${lines[@]}"

mapfile -t lines < <(sources kinematics render app | grep -v '^kinematics/scene/mesh/mesh_file\.cpp$' |
  xargs grep -nE '#include +<assimp/' || true)
report "assimp outside kinematics/scene/mesh/mesh_file.cpp" "${lines[@]}"

# The folders are the architecture: no source file lies loose at the top of a part.
mapfile -t lines < <(find kinematics render app -maxdepth 1 -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
report "a source file outside the parts' folders" "${lines[@]}"

[ "$bad" = 0 ] && echo "layering: ok"
exit "$bad"
