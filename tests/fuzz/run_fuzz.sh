#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time on a scratch copy of its seed corpus:
#   run_fuzz.sh FUZZER SEED_CORPUS_DIR SECONDS
# Fails on any crash, sanitizer report, leak or hang (per-input timeout 10 s); prints
# libFuzzer's final statistics (executions, coverage) for the README's table.
set -euo pipefail
fuzzer="$1"; seeds="$2"; secs="$3"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cp -r "$seeds"/. "$work/"
cd "$work"
"$fuzzer" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
  -artifact_prefix="$work/found-" "$work" 2>&1 | grep -E "DONE|stat::|INFO: Seed|ERROR|SUMMARY|Done|runtime error|what\(\)" || true
found=("$work"/found-*)
if [ -e "${found[0]}" ]; then
  # Each input that failed, in base64: save it under tests/fuzz/regressions/<target>/.
  echo "FAIL: ${#found[@]} finding(s):"
  for f in "${found[@]}"; do echo "$(basename "$f"): $(base64 -w0 "$f")"; done
  exit 1
fi
echo "corpus: $(ls "$work" | wc -l) inputs"
