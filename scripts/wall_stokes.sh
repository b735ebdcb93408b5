#!/usr/bin/env bash
# The side-wall impacts against the liquid (docs/validation.md, "Wall impacts and the liquid"):
# the axial kernel with the elastic force (cases/paper/candidates/default.toml, lfb's default when
# the table was made) and the paper as written (cases/paper/as_written.toml),
# each with the dry restitution and with Legendre's wet restitution, at u_sf = 0.08, 0.16, 0.24
# and 0.32 m/s, seed 1, 15 s, every side-wall collision written (output.collisions); then the
# table of scripts/wall_stokes.py.
#   scripts/wall_stokes.sh OUT [JOBS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/wall_stokes.sh OUT [JOBS]}"
jobs="${2:-2}"
declare -A cases=([default]="$root/cases/paper/candidates/default.toml" [as_written]="$root/cases/paper/as_written.toml")
for model in default as_written; do
  for restitution in dry wet; do
    "$root/scripts/model_sweep.sh" "${cases[$model]}" "$out/${model}_$restitution" \
      "[0.08, 0.16, 0.24, 0.32]" "[1]" "$jobs" --set time.duration_s=15 \
      --set time.max_duration_s=0 --set output.collisions=true \
      --set contact.restitution_model="$restitution"
  done
done
python3 "$root/scripts/wall_stokes.py" "$out"/default_dry "$out"/default_wet \
  "$out"/as_written_dry "$out"/as_written_wet | tee "$out/wall_stokes.md"
