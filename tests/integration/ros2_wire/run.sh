#!/usr/bin/env bash
# ROS 2 wire compatibility, checked by an independent decoder (see check_samples.js).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=${KESTREL_SOURCE_DIR:-$(cd "$here/../../.." && pwd)}
bin=${KESTREL_BIN_DIR:?set KESTREL_BIN_DIR to the build bin directory}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/kestrel-test-ros2-samples" "$out"
node "$here/check_samples.js" "$out" "$src/tests/js/node_modules"
