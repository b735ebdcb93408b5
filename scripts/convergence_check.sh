#!/usr/bin/env bash
# Whether lfb's default liquid model is converged in its numerical parameters (docs/validation.md,
# "Converged"): the default's pinned case (cases/paper/candidates/particle_kernel.toml) at
# u_sf = 0.08, 0.16, 0.24, 0.32 m/s x seeds 1, 2 x 15 s (a run not steady then going on to
# 22.5 s), as it is and with one parameter changed at a time: the cell height 1 d and 2 d
# (against 1.5 d), the kernel width 0.75 d and 1.5 d (against 1 d), the time step 1e-4 s (against
# 1e-5 s) and the stiffness 10 k (1000 N/m against the paper's 100 N/m). Then the table of
# scripts/convergence_table.py, each variant against the case as it is.
#   scripts/convergence_check.sh OUT [JOBS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/convergence_check.sh OUT [JOBS]}"
jobs="${2:-2}"
case_file="$root/cases/paper/candidates/particle_kernel.toml"
declare -A variants=(
  [base]=""
  [cell_1d]="liquid.cell_height_m=0.008"
  [cell_2d]="liquid.cell_height_m=0.016"
  [sigma_0.75d]="liquid.voidage_sigma_m=0.006"
  [sigma_1.5d]="liquid.voidage_sigma_m=0.012"
  [dt_1e-4]="time.time_step_s=1e-4"
  [k_10x]="contact.stiffness_n_m=1000"
)
for name in base cell_1d cell_2d sigma_0.75d sigma_1.5d dt_1e-4 k_10x; do
  [ -f "$out/$name/sweep.csv" ] && continue  # done by an earlier call
  extra=()
  if [ -n "${variants[$name]}" ]; then extra=(--set "${variants[$name]}"); fi
  "$root/scripts/model_sweep.sh" "$case_file" "$out/$name" "[0.08, 0.16, 0.24, 0.32]" "[1, 2]" \
    "$jobs" --set time.duration_s=15 --set time.max_duration_s=22.5 "${extra[@]}"
done
python3 "$root/scripts/convergence_table.py" "$out" | tee "$out/convergence.md"
