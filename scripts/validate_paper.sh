#!/usr/bin/env bash
# Runs every sweep of cases/paper/ (the paper's sweep, the voidage models, paper_literal, the
# layering case, the sensitivity sweeps, the voidage waves, the bed heights and the liquid's
# continuity) into OUT/, draws the paper's figures of each with `lfb plot`, and writes the tables
# of docs/validation.md (OUT/validation_tables.md, made by scripts/validation_tables.py).
# A sweep that has finished (its sweep.csv exists) is not run again; an interrupted one resumes.
#   scripts/validate_paper.sh [OUT=runs/validation] [JOBS=2]
# On this 2-core machine it took 1 h 44 min with -j 2 (21 min of it the paper's sweep; each
# sweep's time goes to OUT/wall_times.txt) before the voidage-wave, bed-height and continuity
# sweeps, which add about 25, 8 and 30 + 4 + 25 min.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-runs/validation}
jobs=${2:-2}
lfb=${LFB:-$root/build/release/lfb}
[[ -x $lfb ]] || { echo "validate_paper.sh: $lfb not built (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
mkdir -p "$out"
run_sweep() {  # FILE NAME [--set KEY=VALUE ...]
  local file=$1 dir=$out/$2
  shift 2
  if [[ -f $dir/sweep.csv ]]; then
    echo "== ${dir#"$out"/}: finished earlier, kept"
  else
    echo "== ${dir#"$out"/}: lfb sweep $file $* ($(date +%T))"
    local t0=$SECONDS
    "$lfb" sweep "$file" "$@" --out "$dir" -j "$jobs"
    echo "${dir#"$out"/} $((SECONDS - t0))" >>"$out/wall_times.txt"
  fi
  "$lfb" plot "$dir" >/dev/null || echo "== ${dir#"$out"/}: lfb plot failed (the sweep itself is kept)"
}
cd "$root"
run_sweep cases/paper/sweep.toml paper
for f in cases/paper/voidage/*.toml; do run_sweep "$f" "voidage/$(basename "$f" .toml)"; done
run_sweep cases/paper/paper_literal.toml paper_literal
run_sweep cases/paper/layering.toml layering
for f in cases/paper/sensitivity/*.toml; do run_sweep "$f" "sensitivity/$(basename "$f" .toml)"; done
for form in consistent paper_literal; do
  run_sweep cases/paper/voidage_waves.toml "waves/${form}_on" --set liquid.formulation=$form
  run_sweep cases/paper/voidage_waves.toml "waves/${form}_off" --set liquid.formulation=$form \
    --set liquid.fluctuations=off
done
run_sweep cases/paper/bed_height.toml bed_height/u0.24
run_sweep cases/paper/bed_height.toml bed_height/u0.32 --set liquid.superficial_velocity_m_s=0.32
run_sweep cases/paper/volume_flux.toml volume_flux
run_sweep cases/paper/bed_height.toml bed_height/u0.32_volume_flux \
  --set liquid.superficial_velocity_m_s=0.32 --set liquid.mean_velocity=volume_flux
for v in axial_kernel own_cell ring_cells; do
  run_sweep cases/paper/volume_flux_models.toml "volume_flux_models/$v" --set liquid.voidage=$v
done
python3 scripts/validation_tables.py "$out" >"$out/validation_tables.md"
echo "tables: $out/validation_tables.md"
