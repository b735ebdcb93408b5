#!/usr/bin/env bash
# How much the wall pressure depends on the contact stiffness (docs/validation.md, "The wall
# pressure against the contact stiffness"): the axial kernel with the elastic force
# (cases/paper/candidates/default.toml, lfb's default when the table was made) and the paper as
# written at the
# paper's k = 100 N/m (contact time 5.8 ms) and 10 and 100 times stiffer, at u_sf = 0.12, 0.20
# and 0.28 m/s, seed 1, 15 s; then the table of scripts/stiffness_table.py.
#   scripts/stiffness_check.sh OUT [JOBS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/stiffness_check.sh OUT [JOBS]}"
jobs="${2:-2}"
declare -A cases=([default]="$root/cases/paper/candidates/default.toml" [as_written]="$root/cases/paper/as_written.toml")
for model in default as_written; do
  for k in 100 1000 10000; do
    "$root/scripts/model_sweep.sh" "${cases[$model]}" "$out/${model}_k$k" "[0.12, 0.20, 0.28]" \
      "[1]" "$jobs" --set time.duration_s=15 --set time.max_duration_s=0 \
      --set contact.stiffness_n_m="$k"
  done
done
python3 "$root/scripts/stiffness_table.py" "$out"/default_k* "$out"/as_written_k* |
  tee "$out/stiffness.md"
