#!/usr/bin/env bash
# The liquid's momentum (model A) beside model B, the pressure share's slip, the inertia and
# Zuber's added mass, the radially resolved cells with and without the flux split, on the paper's
# bed (the embedded default case with the axial kernel and the elastic force, the liquid of the
# table on record) at one superficial velocity: one run each, time step 1e-4 s (57 steps per
# contact), and the table of docs/theory.md §4.10-4.11.
#   scripts/liquid_momentum_table.sh [OUT [U_SF [DURATION_S [SEED]]]]
set -euo pipefail
lfb=${LFB:-build/release/lfb}
out=${1:-runs/liquid_momentum}
u=${2:-0.20}
duration=${3:-45}
seed=${4:-5}
mkdir -p "$out"
declare -A variants=(
  [B]=''
  [B_mean_share]='--set liquid.pressure_share_slip="mean"'
  [A]='--set liquid.formulation="pressure_gradient"'
  [A_no_inertia]='--set liquid.formulation="pressure_gradient" --set liquid.liquid_inertia=false'
  [A_zuber]='--set liquid.formulation="pressure_gradient" --set liquid.added_mass="zuber"'
  [B_zuber]='--set liquid.added_mass="zuber"'
  [B_rings]='--set liquid.voidage="ring_cells"'
  [B_rings_split]='--set liquid.voidage="ring_cells" --set liquid.ring_flux="equal_pressure_gradient"'
  [A_rings_split]='--set liquid.formulation="pressure_gradient" --set liquid.voidage="ring_cells" --set liquid.ring_flux="equal_pressure_gradient"'
)
names=(B B_mean_share A A_no_inertia A_zuber B_zuber B_rings B_rings_split A_rings_split)
for name in "${names[@]}"; do
  # shellcheck disable=SC2086  # the variant's --set arguments split on purpose
  "$lfb" run --quiet --force --out "$out/$name" --set seed="$seed" \
    --set liquid.voidage='"axial_kernel"' --set liquid.elastic_force='"foscolo_gibilaro"' \
    --set liquid.superficial_velocity_m_s="$u" --set time.time_step_s=1e-4 \
    --set time.duration_s="$duration" ${variants[$name]}
done
/usr/bin/env python3 - "$out" "$u" "${names[@]}" <<'PY'
import json, sys, pathlib
out, u, names = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3:]
print(f"| variant (u_sf = {u} m/s) | solid fraction | theta [m2/s2] | direct wall pressure [Pa] "
      "| cell rms (x homogeneous) |")
print("|---|---|---|---|---|")
for name in names:
    s = json.loads((out / name / "summary.json").read_text())
    def est(x):
        return f"{x['mean']:.4g} +- {x['stderr']:.2g}"
    v = s["voidage_diagnostics"]
    rms = v["wave_amplitude"]["mean"]
    print(f"| {name} | {est(s['bed']['solid_fraction'])} | {est(s['granular_temperature_m2_s2'])} | "
          f"{est(s['granular_pressure_pa']['direct'])} | "
          f"{rms:.4f} ({rms / v['random_suspension_rms']:.2f}) |")
PY
