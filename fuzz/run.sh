#!/usr/bin/env bash
# Fuzzes lfb's inputs: `lfb check` on case and sweep files (fuzz_check) and the particle-file reader
# (fuzz_particle_file), SECONDS each, from a corpus seeded with every file under cases/ and the
# regression inputs. A crash, a hang (> 10 s for one input), a leak or a sanitizer report fails the
# run; the input that caused it is left in BIN_DIR/findings/ — copy it to fuzz/regressions/<target>/
# so that fuzz.regressions replays it from then on.
# Usage: fuzz/run.sh BIN_DIR [SECONDS]   (BIN_DIR: the fuzz folder of a `clang-asan` build)
set -euo pipefail
bin=$(cd "$1" && pwd)
seconds=${2:-30}
src=$(cd "$(dirname "$0")/.." && pwd)
work=$bin/fuzz_work
mkdir -p "$work" "$bin/findings"
export TMPDIR=$work/tmp.$$  # the targets' scratch files (one folder per run of this script)
rm -rf "$TMPDIR" && mkdir -p "$TMPDIR"

# The dictionary: every documented key and section, and the words the values take.
dict=$work/case.dict
{
  grep -o '^| `[a-z0-9_]*`' "$src/docs/input.md" | sed 's/^| `\(.*\)`/"\1"/'
  grep -o '^## \[[a-z_]*\]' "$src/docs/input.md" | sed 's/^## \(.*\)/"\1"/'
  grep -oh '"[a-z_-]*"' "$src/docs/input.md" | sort -u
  printf '%s\n' '"="' '"[sweep]"' '"#set "' '"true"' '"false"' '"1e-5"' '"nan"' '"inf"' '"-0.0"' '"1e308"'
} | grep -v "^\"\"$" | sort -u > "$dict"

seed_corpus() {  # target, file pattern
  local dir=$work/corpus/$1
  mkdir -p "$dir"
  find "$src/cases" -name "$2" -exec cp {} "$dir/" \;
  [ -d "$src/fuzz/regressions/$1" ] && find "$src/fuzz/regressions/$1" -type f -exec cp {} "$dir/" \;
  return 0
}
seed_corpus fuzz_check '*.toml'
seed_corpus fuzz_particle_file '*.csv'
printf 'id,x,y,z,vx,vy,vz,diameter\n1,0,0,0.01,0,0,0,0.008\n' > "$work/corpus/fuzz_particle_file/one.csv"

status=0
for target in fuzz_check fuzz_particle_file; do
  echo "== $target, ${seconds} s"
  "$bin/$target" "$work/corpus/$target" -dict="$dict" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=8192 -close_fd_mask=3 -print_final_stats=1 \
    -artifact_prefix="$bin/findings/$target-" 2>&1 | grep -v -E "# Uses:|dictionary" | tail -n 12 || status=1
done
rm -rf "$TMPDIR"
[ "$status" -eq 0 ] && echo "fuzz: no findings" || { echo "fuzz: findings in $bin/findings"; ls "$bin/findings"; }
exit "$status"
