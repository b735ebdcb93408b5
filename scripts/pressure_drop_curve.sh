#!/usr/bin/env bash
# The bed's pressure drop against the superficial velocity, from the liquid's momentum (formulation
# = "pressure_gradient", docs/theory.md §4.10), on the paper's bed (the embedded default case):
# below u_mf it rises with u_sf through the packed bed, above it stays at the buoyant weight over
# the area. u_mf is where the packed branch (a u + b u², fitted) meets that plateau; printed beside
# Wen and Yu's (1966) u_mf for these particles and the Table 1 value (0.06 m/s). Two liquids:
# the axial kernel's with the fluctuations and the elastic force (the liquid of the curve on
# record, docs/theory.md §4.10) and the bare drag closure (both off).
#   scripts/pressure_drop_curve.sh [OUT [DURATION_S]]
set -euo pipefail
lfb=${LFB:-build/release/lfb}
out=${1:-runs/pressure_drop}
duration=${2:-8}
mkdir -p "$out"
velocities="0.01 0.02 0.03 0.04 0.05 0.06 0.07 0.08 0.10 0.12 0.16"
"$lfb" check 2>&1 | grep -i "u_mf wen" || true
for variant in default closure; do
  extra=(--set liquid.voidage='"axial_kernel"')
  [ "$variant" = default ] && extra+=(--set liquid.elastic_force='"foscolo_gibilaro"')
  [ "$variant" = closure ] &&
    extra+=(--set liquid.elastic_force='"off"' --set liquid.fluctuations='"off"')
  for u in $velocities; do
    "$lfb" run --quiet --force --out "$out/$variant/u_$u" --set liquid.superficial_velocity_m_s="$u" \
      --set liquid.formulation='"pressure_gradient"' --set time.time_step_s=1e-4 \
      --set time.duration_s="$duration" "${extra[@]}"
  done
  echo "## $variant"
  /usr/bin/env python3 - "$out/$variant" "$duration" $velocities <<'PY'
import csv, math, sys, pathlib
out, duration, names = pathlib.Path(sys.argv[1]), float(sys.argv[2]), sys.argv[3:]
# The paper's bed: 201 spheres of 8 mm, 2500 kg/m3, in water (998.2 kg/m3), a 40 mm column.
w_b = 201 * math.pi / 6 * 0.008**3 * (2500 - 998.2) * 9.81
plateau_pa = w_b / (math.pi * 0.02**2)
rows = []
for name in names:
    u = float(name)
    with open(out / f"u_{name}" / "timeseries.csv") as f:
        drops = [float(r["pressure_drop_pa"]) for r in csv.DictReader(f)
                 if float(r["time_s"]) >= duration / 2]
    rows.append((u, sum(drops) / len(drops)))
print(f"| u_sf [m/s] | pressure drop [Pa] | of W_b/A ({plateau_pa:.1f} Pa) |")
print("|---|---|---|")
for u, dp in rows:
    print(f"| {u:.2f} | {dp:.1f} | {dp / plateau_pa:.3f} |")
packed = [(u, dp) for u, dp in rows if dp < 0.9 * plateau_pa]
fluid = [dp for u, dp in rows if dp >= 0.98 * plateau_pa]
# Least squares of dp = a u + b u^2 through the packed points.
s11 = sum(u * u for u, _ in packed); s12 = sum(u**3 for u, _ in packed); s22 = sum(u**4 for u, _ in packed)
t1 = sum(u * dp for u, dp in packed); t2 = sum(u * u * dp for u, dp in packed)
det = s11 * s22 - s12 * s12
a, b = (t1 * s22 - t2 * s12) / det, (s11 * t2 - s12 * t1) / det
level = sum(fluid) / len(fluid)
u_mf = (-a + math.sqrt(a * a + 4 * b * level)) / (2 * b)
print(f"\npacked branch dp = {a:.1f} u + {b:.1f} u^2 (Pa, u in m/s) through {len(packed)} points; "
      f"plateau {level:.1f} Pa ({level / plateau_pa:.4f} of W_b/A) over {len(fluid)} points")
print(f"u_mf where they meet: {u_mf:.4f} m/s")
PY
done
