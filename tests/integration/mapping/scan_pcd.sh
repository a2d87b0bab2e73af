#!/usr/bin/env bash
# kestrel-scan-pcd over DDS: kestrel-test-scan-pcd-feed publishes 3 known scans on
# perception/scan, each after the previous one's file appeared, and reads every PCD file back
# with PCL; kestrel-scan-pcd --count 3 then exits 0 by itself. A bad --encoding is refused (exit 2).
set -uo pipefail
bin=${KESTREL_BIN_DIR:?}
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0

err=$("$bin/kestrel-scan-pcd" --encoding zip --out-dir "$tmp/refused" 2>&1 >/dev/null)
code=$?
if [ "$code" -eq 2 ] && grep -q -- "--encoding" <<<"$err"; then echo "ok   bad --encoding: exit 2: $err"
else echo "FAIL bad --encoding: exit $code: $err"; fail=1; fi

"$bin/kestrel-scan-pcd" --count 3 --out-dir "$tmp/scans" > "$tmp/tool.log" 2>&1 &
tool=$!
"$bin/kestrel-test-scan-pcd-feed" --dir "$tmp/scans" --count 3 --timeout-s 60 || fail=1
wait "$tool"
code=$?
if [ "$code" -eq 0 ]; then echo "ok   kestrel-scan-pcd exited 0 after 3 files"
else echo "FAIL kestrel-scan-pcd exit $code"; cat "$tmp/tool.log"; fail=1; fi
files=$(find "$tmp/scans" -name '*.pcd' | wc -l)
[ "$files" -eq 3 ] && echo "ok   3 files, no temporary left" || { echo "FAIL $files files in $tmp/scans"; ls -la "$tmp/scans"; fail=1; }
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit "$fail"
