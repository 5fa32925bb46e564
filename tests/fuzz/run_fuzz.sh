#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time on a scratch copy of its seed corpus:
#   run_fuzz.sh FUZZER SEED_CORPUS_DIR SECONDS
# Fails on any crash, sanitizer report, leak or hang (per-input timeout 10 s); prints
# libFuzzer's final statistics (executions, coverage) for the README's table.
set -euo pipefail
fuzzer="$(realpath "$1")"; seeds="$(realpath "$2")"; secs="$3"
[ -x "$fuzzer" ] || { echo "FAIL: $1 is not an executable fuzzer"; exit 1; }
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cp -r "$seeds"/. "$work/"
cd "$work"
"$fuzzer" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
  -artifact_prefix="$work/found-" "$work" > "$work.log" 2>&1 || true
grep -E "DONE|stat::|INFO: Seed|ERROR|SUMMARY|Done|runtime error|what\(\)|cov: " "$work.log" | grep -v "#[0-9]*\s*\(NEW\|REDUCE\|pulse\)" || true
found=("$work"/found-*)
if [ -e "${found[0]}" ]; then
  # Each input that failed, in base64: save it under tests/fuzz/regressions/<target>/.
  echo "FAIL: ${#found[@]} finding(s):"
  for f in "${found[@]}"; do echo "$(basename "$f"): $(base64 -w0 "$f")"; done
  rm -f "$work.log"; exit 1
fi
# A run that did not finish (killed, or failed to start) and found nothing: fail it too.
grep -q "^Done [0-9]* runs" "$work.log" || { echo "FAIL: the fuzzer did not complete:"; tail -5 "$work.log"; rm -f "$work.log"; exit 1; }
rm -f "$work.log"
echo "corpus: $(ls "$work" | wc -l) inputs"
