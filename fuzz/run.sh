#!/usr/bin/env bash
# Runs every fuzz target over its seed corpus and reports executions and findings.
# Usage: fuzz/run.sh BUILD_DIR RUNS [TARGET...]     e.g. fuzz/run.sh build-fuzz 20000
# New inputs go to a scratch corpus (the committed seeds are read, never written); a crashing input is
# saved under BUILD_DIR/fuzz-findings/. Exit status 1 when any target found something.
set -uo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:?usage: fuzz/run.sh BUILD_DIR RUNS [TARGET...]}"
runs="${2:?usage: fuzz/run.sh BUILD_DIR RUNS [TARGET...]}"
shift 2
targets=("$@")
((${#targets[@]})) || targets=(fll expression bvh scene speed_groups fis fcl body_json motion3d_csv ground_obj)

findings="$build_dir/fuzz-findings"
mkdir -p "$findings"
status=0
for target in "${targets[@]}"; do
  binary="$build_dir/fuzz/fuzz_$target"
  scratch="$build_dir/fuzz-corpus/$target"
  mkdir -p "$scratch"
  log="$build_dir/fuzz-$target.log"
  # 4 MiB inputs reach the readers' size limits (megabyte lines, 100,000-deep nesting); 2 GiB of memory
  # and 10 s per input are where a reader that does not bound its work becomes a finding.
  "$binary" "$scratch" "fuzz/corpus/$target" -dict="fuzz/$target.dict" -runs="$runs" -max_len=4194304 \
    -len_control=200 -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$findings/$target-" >"$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  seconds=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || true)
  if [ "$rc" -eq 0 ]; then
    echo "fuzz_$target: ${execs:-?} executions in ${seconds:-?} s, no finding"
  else
    echo "fuzz_$target: FINDING (exit $rc), see $log and $findings/"
    grep -m5 -E 'ERROR|fuzz finding|SUMMARY|runtime error' "$log" || tail -20 "$log"
    status=1
  fi
done
exit "$status"
