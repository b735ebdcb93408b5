#!/usr/bin/env bash
# Runs every sweep of cases/paper/ (the paper's sweep, the voidage models, paper_literal, the
# layering case and the sensitivity sweeps) into OUT/, draws the paper's figures of each with
# `lfb plot`, and writes the tables of docs/validation.md (OUT/validation_tables.md, made by
# scripts/validation_tables.py).
# A sweep that has finished (its sweep.csv exists) is not run again; an interrupted one resumes.
#   scripts/validate_paper.sh [OUT=runs/validation] [JOBS=2]
# On this 2-core machine it took 1 h 44 min with -j 2 (21 min of it the paper's sweep; each
# sweep's time goes to OUT/wall_times.txt).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-runs/validation}
jobs=${2:-2}
lfb=${LFB:-$root/build/release/lfb}
[[ -x $lfb ]] || { echo "validate_paper.sh: $lfb not built (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
mkdir -p "$out"
run_sweep() {  # FILE NAME
  local dir=$out/$2
  if [[ -f $dir/sweep.csv ]]; then
    echo "== $2: finished earlier, kept"
  else
    echo "== $2: lfb sweep $1 ($(date +%T))"
    local t0=$SECONDS
    "$lfb" sweep "$1" --out "$dir" -j "$jobs"
    echo "$2 $((SECONDS - t0))" >>"$out/wall_times.txt"
  fi
  "$lfb" plot "$dir" >/dev/null || echo "== $2: lfb plot failed (the sweep itself is kept)"
}
cd "$root"
run_sweep cases/paper/sweep.toml paper
for f in cases/paper/voidage/*.toml; do run_sweep "$f" "voidage/$(basename "$f" .toml)"; done
run_sweep cases/paper/paper_literal.toml paper_literal
run_sweep cases/paper/layering.toml layering
for f in cases/paper/sensitivity/*.toml; do run_sweep "$f" "sensitivity/$(basename "$f" .toml)"; done
python3 scripts/validation_tables.py "$out" >"$out/validation_tables.md"
echo "tables: $out/validation_tables.md"
