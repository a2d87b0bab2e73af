#!/usr/bin/env bash
# The README's dependency picture, checked on the link lines the build really uses (ninja's
# commands): nothing that flies a vehicle links the simulator or the evaluation harness, and the
# flight-controller bridge links neither the planner nor the map nor OctoMap.
#   check_link_lines.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: check_link_lines.sh BUILD_DIR}
fail=0
link_line() { ninja -C "$build" -t commands "bin/$1" | tail -n 1; }
refuse() {  # binary, then the libraries it must not link
  local binary=$1; shift
  local line
  line=$(link_line "$binary") || { echo "FAIL $binary: no link command (not built by this tree?)"; fail=1; return; }
  case "$line" in *"bin/$binary"*) ;; *) echo "FAIL $binary: the last command is not its link line"; fail=1; return ;; esac
  for lib in "$@"; do
    if grep -q -- "$lib" <<< "$line"; then echo "FAIL $binary links $lib"; fail=1; else echo "ok   $binary does not link $lib"; fi
  done
}
for b in kestrel-fc-bridge kestrel-planner kestrel-perception kestrel-map kestrel-capture kestrel; do
  refuse "$b" libkestrel_sim_world libkestrel_sim_vehicle libkestrel_evaluation
done
refuse kestrel-fc-bridge libkestrel_planning libkestrel_mapping liboctomap
exit $fail
