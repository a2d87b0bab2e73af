#!/usr/bin/env bash
# kestrel-capture (replay) + kestrel-perception through `kestrel launch` (capture issue): a TUM
# folder rendered by the simulator — the camera advancing at 0.3 m/s, a person crossing 3.5 m
# ahead (walker_ahead.yaml) — replayed with its ground truth as odometry; perception answers the
# replayed frames with their exact stamps and finds the walker as it does on kestrel-sim's stream.
set -uo pipefail
bin=${KESTREL_BIN_DIR:?run through ctest}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin/kestrel-test-capture-tum" --out "$tmp/tum" --frames 150 --scenario "$here/walker_ahead.yaml" --speed 0.3 || exit 1
"$bin/kestrel" launch "$here/replay_perception.yaml" --arg dir="$tmp/tum"
