#!/usr/bin/env bash
# The screen of the candidates for lfb's default liquid model (docs/validation.md, "Choosing the
# default"): the paper as written and every case of cases/paper/candidates/ over 7 velocities
# (0.08-0.32 m/s in steps of 0.04) x 2 seeds x 15 s (a run not steady then going on up to 22.5 s),
# then the model table of scripts/validation_tables.py for all of them.
#   scripts/screen_liquid_models.sh [OUT [JOBS]]      (OUT defaults to runs/screen)
# It writes OUT/NAME/ for each candidate and OUT/table.md; a candidate whose sweep is complete is
# not run again (delete its folder to redo it).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-runs/screen}" jobs="${2:-2}"
values="[0.08, 0.12, 0.16, 0.20, 0.24, 0.28, 0.32]"
cases=("as_written=$root/cases/paper/as_written.toml")
for f in "$root"/cases/paper/candidates/*.toml; do
  [[ $f == *_midpoints.toml ]] && continue  # a candidate's sweep at other velocities, not a candidate
  cases+=("$(basename "$f" .toml)=$f")
done
models=()
for entry in "${cases[@]}"; do
  name="${entry%%=*}" file="${entry#*=}"
  if [[ ! -f "$out/$name/sweep.csv" ]]; then
    start=$(date +%s)
    "$root/scripts/model_sweep.sh" "$file" "$out/$name" "$values" "[1, 2]" "$jobs" \
      --set time.duration_s=15 --set time.max_duration_s=22.5
    echo "screen: $name in $(( $(date +%s) - start )) s" | tee -a "$out/timing.txt"
  fi
  models+=("$name=$out/$name")
done
/usr/bin/python3 "$root/scripts/validation_tables.py" --models "${models[@]}" > "$out/table.md"
echo "screen: the table is $out/table.md"
