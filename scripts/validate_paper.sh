#!/usr/bin/env bash
# Runs every sweep of cases/paper/ (the paper's sweep, the axial kernel with the elastic force, the
# voidage models, paper_literal, the
# layering case, the sensitivity sweeps, the voidage waves (with Eq. 11 and with the default), the
# bed heights, the paper's sweep with Eq. 11, the default before the elastic force, and the voidage
# models and the waves with the elastic force, the paper as written, the default without the
# elastic force, the side-wall impacts' Stokes numbers and the stiffness check) into OUT/, draws the paper's figures of each with
# `lfb plot`, and writes the tables of docs/validation.md (OUT/validation_tables.md, made by scripts/validation_tables.py).
# A sweep that has finished (its sweep.csv exists) is not run again; an interrupted one resumes.
#   scripts/validate_paper.sh [OUT=runs/validation] [JOBS=2]
# Each sweep's time goes to OUT/wall_times.txt. On this 2-core machine with -j 2: on 2026-12-13
# the paper's sweep, the voidage models, paper_literal, the layering case and the sensitivity
# sweeps took 1 h 44 min together (the paper's sweep 21 min, with Eq. 11 then); on 2026-12-17 the
# voidage waves 25 min, the bed heights 8 + 4, the paper's sweep with the continuity 30 and its
# screens with the other voidage models 25 (other work sharing the machine); on 2026-12-18 the
# paper's sweep 15 min, paper_literal 7 and the sensitivity sweeps 17 (the default before the
# elastic force, now no_elastic), and with the elastic force the paper's sweep 29 (14.5 for three
# seeds, 14.5 for the 45 more at 0.08 m/s), paper_literal 6, the particle kernel 15, the waves
# 11, the sensitivity sweeps 12 and the elastic models 12; the paper's sweep again, in one go
# with time.max_duration_s, 27, and the elastic models over the whole sweep 24 (the tests sharing
# the machine), 11.5, 14 and 18.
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
run_sweep cases/paper/axial_elastic.toml axial_elastic  # the default before the choice
for f in cases/paper/voidage/*.toml; do run_sweep "$f" "voidage/$(basename "$f" .toml)"; done
run_sweep cases/paper/paper_literal.toml paper_literal
run_sweep cases/paper/layering.toml layering
for f in cases/paper/sensitivity/*.toml; do run_sweep "$f" "sensitivity/$(basename "$f" .toml)"; done
for form in consistent paper_literal; do
  run_sweep cases/paper/voidage_waves.toml "waves/${form}_on" --set liquid.formulation=$form
  run_sweep cases/paper/voidage_waves.toml "waves/${form}_off" --set liquid.formulation=$form \
    --set liquid.fluctuations=off
done
for form in consistent paper_literal; do  # the same with the default, the liquid's continuity
  run_sweep cases/paper/voidage_waves.toml "waves_volume_flux/${form}_on" --set liquid.formulation=$form \
    --set liquid.mean_velocity=volume_flux
  run_sweep cases/paper/voidage_waves.toml "waves_volume_flux/${form}_off" --set liquid.formulation=$form \
    --set liquid.mean_velocity=volume_flux --set liquid.fluctuations=off
done
run_sweep cases/paper/bed_height.toml bed_height/u0.24
run_sweep cases/paper/bed_height.toml bed_height/u0.32 --set liquid.superficial_velocity_m_s=0.32
run_sweep cases/paper/interstitial.toml interstitial
run_sweep cases/paper/bed_height.toml bed_height/u0.32_volume_flux \
  --set liquid.superficial_velocity_m_s=0.32 --set liquid.mean_velocity=volume_flux
for v in axial_kernel own_cell ring_cells; do
  run_sweep cases/paper/volume_flux_models.toml "volume_flux_models/$v" --set liquid.voidage=$v
done
run_sweep cases/paper/no_elastic.toml no_elastic  # the default's physics, 3 seeds (2026-12-18)
run_sweep cases/paper/axial_elastic.toml elastic_particle_kernel --set liquid.voidage=particle_kernel
for form in consistent paper_literal; do  # the waves with the default, the elastic force
  run_sweep cases/paper/voidage_waves.toml "waves_elastic/${form}_on" --set liquid.formulation=$form \
    --set liquid.mean_velocity=volume_flux --set liquid.voidage=axial_kernel \
    --set liquid.elastic_force=foscolo_gibilaro
  run_sweep cases/paper/voidage_waves.toml "waves_elastic/${form}_off" --set liquid.formulation=$form \
    --set liquid.mean_velocity=volume_flux --set liquid.voidage=axial_kernel \
    --set liquid.elastic_force=foscolo_gibilaro --set liquid.fluctuations=off
done
run_sweep cases/paper/elastic_models.toml elastic_models/own_cell --set liquid.voidage=own_cell
run_sweep cases/paper/elastic_models.toml elastic_models/ring_cells --set liquid.voidage=ring_cells
run_sweep cases/paper/elastic_models.toml elastic_models/axial_kernel_0.5d --set liquid.voidage_sigma_m=0.004
run_sweep cases/paper/elastic_models.toml elastic_models/axial_kernel_2d --set liquid.voidage_sigma_m=0.016
run_sweep cases/paper/as_written.toml as_written  # the paper as written
run_sweep cases/paper/default_no_elastic.toml default_no_elastic
[[ -f $out/wall_stokes/wall_stokes.md ]] || LFB=$lfb scripts/wall_stokes.sh "$out/wall_stokes" "$jobs" >/dev/null
[[ -f $out/stiffness/stiffness.md ]] || LFB=$lfb scripts/stiffness_check.sh "$out/stiffness" "$jobs" >/dev/null
python3 scripts/validation_tables.py "$out" >"$out/validation_tables.md"
python3 scripts/validation_tables.py --models "paper as written=$out/as_written" "default=$out/paper" \
  "default without the elastic force=$out/default_no_elastic" >>"$out/validation_tables.md"
echo "tables: $out/validation_tables.md"
