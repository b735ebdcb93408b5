#!/usr/bin/env python3
"""The tables of docs/validation.md, from the sweeps that scripts/validate_paper.sh ran.

    python3 scripts/validation_tables.py OUT > tables.md

OUT holds paper/ (the paper's sweep, the default model), interstitial/ (the same with Eq. 11's
mean liquid velocity), paper_literal/, layering/, voidage/NAME/, sensitivity/NAME/,
waves/FORMULATION_FLUCTUATIONS/ (Eq. 11), waves_volume_flux/FORMULATION_FLUCTUATIONS/,
bed_height/uU/ and volume_flux_models/NAME/, each a finished
`lfb sweep` directory (sweep.csv, runs.csv, point_NN/seed_S/); a sweep not there is left out or
marked "not run" (of interstitial/ only sweep.csv is read, so docs/validation/interstitial serves).
It also draws OUT/figures/voidage_models.png with gnuplot. Only the Python
standard library; the homogeneous force balance comes from `lfb check` (LFB, else
build/release/lfb).
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LFB = os.environ.get("LFB", os.path.join(ROOT, "build", "release", "lfb"))
U = "liquid.superficial_velocity_m_s"

# Richardson-Zaki for the paper's case (docs/theory.md §5.1; Eq. 20-21 of the paper).
V_T, N_RZ, D_P, D_C = 0.54, 2.39, 0.008, 0.04


def rz_solid_fraction(u, v_inf=V_T, n=N_RZ):
    return 1.0 - (u / v_inf) ** (1.0 / n)


def rz_wall_solid_fraction(u, d_c=D_C):
    return rz_solid_fraction(u, V_T * 10.0 ** (-D_P / d_c))


def read_sweep(directory):
    """Rows of sweep.csv as floats (keyed by column), or None when the sweep has not finished."""
    path = os.path.join(directory, "sweep.csv")
    if not os.path.exists(path):
        return None
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append({k: num(v) for k, v in r.items()})
    return rows


def num(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def run_warnings(directory):
    """{u: [warning, ...]} over the seeds of each point, from each run's summary.json."""
    out = {}
    for r, summary, _ in runs_of(directory):
        out.setdefault(float(r[U]), []).extend(
            "seed %s: %s" % (r["seed"], short_warning(x)) for x in summary.get("warnings", []))
    return out


def short_warning(w):
    for key, word in (("no steady state", "not steady"), ("empty", "empty cells"),
                      ("packed block", "packed block"), ("lid", "at the lid"),
                      ("top", "fills the column")):
        if key in w:
            return word
    return w[:40]


def force_balance(u, *sets):
    """The homogeneous-bed solid fraction of docs/theory.md §5.1, as `lfb check` computes it."""
    args = [LFB, "check", "--set", "%s=%g" % (U, u)]
    for s in sets:
        args += ["--set", s]
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    m = re.search(r"homogeneous bed\s+solid fraction ([0-9.eE+-]+)", text)
    return float(m.group(1)) if m else float("nan")


def rel(a, b):
    return 100.0 * (a / b - 1.0)


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    if x != 0 and (abs(x) < 1e-2 or abs(x) >= 1e4):
        return "%.*e" % (digits - 1, x)
    return "%.*g" % (digits, x)


def pm(row, key, digits=3):
    return "%s ± %s" % (fmt(row[key], digits), fmt(row[key + "_stderr"], 2))


def peak(rows, key):
    """Where key peaks in eps_s: (eps_s, value, interior). A parabola through the largest value
    and its two neighbours in eps_s when the largest is not at an end of the sweep."""
    pts = sorted((r["bed.solid_fraction"], r[key]) for r in rows if not math.isnan(r[key]))
    i = max(range(len(pts)), key=lambda k: pts[k][1])
    if i == 0 or i == len(pts) - 1:
        return pts[i][0], pts[i][1], False
    (x0, y0), (x1, y1), (x2, y2) = pts[i - 1], pts[i], pts[i + 1]
    den = (x0 - x1) * (x0 - x2) * (x1 - x2)
    a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
    b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
    if a >= 0:
        return x1, y1, True
    xv = -b / (2 * a)
    c = y1 - a * x1 * x1 - b * x1
    return xv, a * xv * xv + b * xv + c, True


def fit_rz(rows, u_min=0.0):
    """Least squares of ln u_sf = ln v_inf + n ln eps_L over the points with u_sf >= u_min."""
    pts = [(math.log(r["bed.liquid_fraction"]), math.log(r[U])) for r in rows if r[U] >= u_min]
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    slope = sxy / sxx
    resid = [p[1] - my - slope * (p[0] - mx) for p in pts]
    s2 = sum(e * e for e in resid) / max(n - 2, 1)
    return slope, math.exp(my - slope * mx), math.sqrt(s2 / sxx)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def expansion_table(rows, warnings, sets=()):
    body = []
    for r in rows:
        u = r[U]
        es = r["bed.solid_fraction"]
        rz, rzw = rz_solid_fraction(u), rz_wall_solid_fraction(u)
        fb = force_balance(u, *sets)
        w = warnings.get(u, [])
        body.append([fmt(u, 2), pm(r, "bed.solid_fraction"), fmt(r["voidage_diagnostics.seen_solid_fraction"]),
                     fmt(fb), fmt(rz), "%+.1f%%" % rel(es, rz), fmt(rzw), "%+.0f%%" % rel(es, rzw),
                     "%d/%d" % (r["valid_runs"], r["seeds"]), "; ".join(w) or "none"])
    return table(["u_sf [m/s]", "eps_s (bed)", "eps_s seen", "force balance", "R-Z (v_t)",
                  "vs R-Z", "R-Z (wall factor)", "vs R-Z wall", "valid runs", "flags"], body)


def fit_lines(rows):
    lines = []
    for u_min, what in ((0.0, "all points"), (0.12, "u_sf ≥ 0.12 m/s (fluidized)")):
        n, v, sn = fit_rz(rows, u_min)
        lines.append("- fit over %s: n = %.2f ± %.2f, v_∞ = %.3f m/s (Richardson–Zaki: n = 2.39, "
                     "v_∞ = v_t = 0.540 m/s, or 0.341 m/s with the wall factor)" % (what, n, sn, v))
    return "\n".join(lines) + "\n"


def peaks_table(rows):
    body = []
    for key, name in (("granular_temperature_m2_s2", "θ (Eq. 4)"),
                      ("granular_pressure_pa.direct", "P direct"),
                      ("granular_pressure_pa.collisional", "P direct, collisional part"),
                      ("granular_pressure_pa.eq19", "P Eq. 19"),
                      ("granular_pressure_pa.eq19_mean_speed", "P Eq. 19, mean speed"),
                      ("models_pa.ding_gidaspow", "Ding–Gidaspow"),
                      ("models_pa.wang_ge", "Wang–Ge"),
                      ("models_pa.batchelor", "Batchelor"),
                      ("wall_collision_frequency_hz", "f_p-w")):
        x, y, interior = peak(rows, key)
        body.append([name, fmt(x), fmt(y), "interior" if interior else "at the end of the sweep"])
    return table(["quantity", "peak at eps_s", "peak value (SI)", "where"], body)


def stderr_table(rows):
    body = []
    for r in rows:
        cells = [fmt(r[U], 2)]
        for key in ("granular_pressure_pa.direct", "granular_temperature_m2_s2",
                    "wall_collision_frequency_hz", "bed.solid_fraction"):
            m, s = r[key], r[key + "_stderr"]
            cells.append("%s (%.1f%%)" % (fmt(m), 100 * s / m) if m else "—")
        body.append(cells)
    return table(["u_sf", "P direct [Pa] (rel. stderr)", "θ [m²/s²]", "f_p-w [Hz]", "eps_s"], body)


def estimate_table(rows):
    body = []
    for r in rows:
        d = r["granular_pressure_pa.direct"]
        c = r["granular_pressure_pa.collisional"]
        e = r["granular_pressure_pa.eq19"]
        m = r["granular_pressure_pa.eq19_mean_speed"]
        body.append([fmt(r[U], 2), fmt(r["bed.solid_fraction"]), fmt(d), "%.2f" % (c / d),
                     "%.2f" % (e / d), "%.2f" % (e / c), "%.2f" % (m / d),
                     fmt(r["wall_impact_speed_m_s"]), fmt(r["mean_particle_speed_m_s"])])
    return table(["u_sf", "eps_s", "P direct [Pa]", "collisional / direct", "Eq. 19 / direct",
                  "Eq. 19 / collisional", "Eq. 19 mean speed / direct", "impact speed [m/s]",
                  "mean speed [m/s]"], body)


def side_by_side(base, other, name_base, name_other):
    by_u = {r[U]: r for r in other}
    body = []
    for r in base:
        o = by_u.get(r[U])
        if o is None:
            continue
        cells = [fmt(r[U], 2)]
        for key in ("bed.solid_fraction", "granular_temperature_m2_s2",
                    "granular_pressure_pa.direct", "granular_pressure_pa.eq19",
                    "wall_collision_frequency_hz"):
            cells.append("%s / %s" % (fmt(r[key]), fmt(o[key])))
        cells.append("%s / %s" % (fmt(r["voidage_diagnostics.empty_slab_share"], 2),
                                  fmt(o["voidage_diagnostics.empty_slab_share"], 2)))
        body.append(cells)
    return ("(each cell: %s / %s)\n\n" % (name_base, name_other) +
            table(["u_sf", "eps_s", "θ [m²/s²]", "P direct [Pa]", "P Eq. 19 [Pa]", "f_p-w [Hz]",
                   "empty slab share"], body))


DEFAULT_LABEL = "particle kernel σ = 1 d, volume flux (default)"
AXIAL_ELASTIC_LABEL = "axial kernel σ = 1 d, volume flux, elastic force (the default before the choice)"


def voidage_models(out, default_label):
    """(sweep folder under OUT, label) of the default sweep, of the axial kernel with the elastic
    force (OUT/axial_elastic), of the default with Eq. 11 (the mean liquid velocity of every sweep in
    OUT/voidage/, none with the elastic force) and of each sweep in OUT/voidage/."""
    models = [("paper", default_label), ("axial_elastic", AXIAL_ELASTIC_LABEL),
              ("interstitial", "particle kernel σ = 1 d, Eq. 11")]
    vdir = os.path.join(out, "voidage")
    for name in sorted(os.listdir(vdir)) if os.path.isdir(vdir) else []:
        models.append((os.path.join("voidage", name), name.replace("_", " ")))
    return models


def model_deviations(out, path, us):
    """A sweep OUT/path: its rows (None when not run), {u_sf: deviation from Richardson-Zaki [%]} at
    the velocities `us` it ran, and how many of its points have a flagged run."""
    rows = read_sweep(os.path.join(out, path))
    if rows is None:
        return None, {}, 0
    by_u = {r[U]: r for r in rows}
    devs = {u: rel(by_u[u]["bed.solid_fraction"], rz_solid_fraction(u)) for u in us if u in by_u}
    return rows, devs, sum(1 for r in rows if r["valid_runs"] < r["seeds"])


def voidage_table(out, base):
    models = voidage_models(out, DEFAULT_LABEL)
    us = [r[U] for r in base]
    body = []
    for path, name in models:
        rows, by_dev, flagged = model_deviations(out, path, us)
        if rows is None:
            body.append([name] + ["not run"] * (len(us) + 2))
            continue
        devs = list(by_dev.values())
        worst = max(abs(d) for d in devs)
        worst_fl = max(abs(d) for u, d in by_dev.items() if u >= 0.12)
        body.append([name] + ["%+.0f" % d for d in devs] +
                    ["%.0f%% (%.0f%%)" % (worst, worst_fl), "%d of %d" % (flagged, len(rows))])
    return table(["model"] + ["%.2f" % u for u in us] +
                 ["worst (u ≥ 0.12)", "points with a flagged run"], body)


def voidage_figure(out, figure_dir):
    """voidage_models.png: eps_s / eps_s(Richardson-Zaki) against u_sf, a line per model (gnuplot)."""
    models = voidage_models(out, DEFAULT_LABEL)
    os.makedirs(figure_dir, exist_ok=True)
    dat, plots = [], []
    for path, name in models:
        rows = read_sweep(os.path.join(out, path))
        if rows is None:
            continue
        block = ["# %s: u_sf [m/s], eps_s / eps_s(R-Z), its standard error" % name]
        for r in rows:
            rz = rz_solid_fraction(r[U])
            block.append("%g %.6g %.6g" % (r[U], r["bed.solid_fraction"] / rz,
                                           r["bed.solid_fraction_stderr"] / rz))
        dat.append("\n".join(block))
        style = 'pt 5 ps 1.3 lw 3 lc rgb "#e00080"' if not plots else "pt 7 lw 1.5"  # the default
        plots.append('"voidage_models.dat" index %d using 1:2:3 with yerrorlines %s '
                     'title "%s"' % (len(plots), style, name))
    open(os.path.join(figure_dir, "voidage_models.dat"), "w").write("\n\n\n".join(dat) + "\n")
    gp = """# voidage_models.gp: written by scripts/validation_tables.py; run it here: gnuplot voidage_models.gp
set encoding utf8
set terminal pngcairo size 1100,800 enhanced font "Sans,13" background rgb "white"
set output "voidage_models.png"
set grid lc rgb "#d0d0d0"
set key below box samplen 2 maxrows 5
set title "Bed solid fraction against Richardson-Zaki (v_∞ = v_t, n = 2.39), by voidage model\\n(Eq. 11 and no elastic force unless the key says otherwise)"
set xlabel "liquid superficial velocity u_{sf} [m/s]"
set ylabel "ε_s / ε_s(Richardson-Zaki) [-]"
set xrange [0.07:0.33]
set object 1 rect from graph 0, first 0.95 to graph 1, first 1.05 fc rgb "#e8f4e8" fs solid 1.0 noborder behind
plot %s, 1 with lines lc rgb "black" dt 2 notitle
set output
""" % ", \\\n     ".join(plots)
    open(os.path.join(figure_dir, "voidage_models.gp"), "w").write(gp)
    try:
        subprocess.run(["gnuplot", "voidage_models.gp"], cwd=figure_dir, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("validation_tables.py: voidage_models.png not drawn: %s" % e, file=sys.stderr)


def sensitivity_table(out, base):
    sdir = os.path.join(out, "sensitivity")
    by_u = {r[U]: r for r in base}
    text = ""
    for name in sorted(os.listdir(sdir)) if os.path.isdir(sdir) else []:
        rows = read_sweep(os.path.join(sdir, name))
        if rows is None:
            text += "**%s**: not run\n\n" % name
            continue
        body = []
        for r in rows:
            b = by_u.get(r[U])
            cells = [fmt(r[U], 2)]
            for key in ("bed.solid_fraction", "granular_temperature_m2_s2",
                        "granular_pressure_pa.direct", "granular_pressure_pa.eq19",
                        "wall_collision_frequency_hz"):
                cells.append("%s (%+.0f%%)" % (fmt(r[key]), rel(r[key], b[key]))
                             if b and b[key] else fmt(r[key]))
            cells.append("%d/%d" % (r["valid_runs"], r["seeds"]))
            body.append(cells)
        text += ("**%s** (in brackets: against the axial kernel with the elastic force, the liquid it "
                 "pins, at the same u_sf)\n\n" % name)
        text += table(["u_sf", "eps_s", "θ [m²/s²]", "P direct [Pa]", "P Eq. 19 [Pa]",
                       "f_p-w [Hz]", "valid"], body) + "\n"
    return text


def runs_of(directory):
    """(row of runs.csv, summary.json, profiles.csv rows) for each run of a sweep."""
    with open(os.path.join(directory, "runs.csv")) as f:
        for r in csv.DictReader(f):
            run = os.path.join(directory, "point_%02d" % int(r["point"]), "seed_" + r["seed"])
            summary = json.load(open(os.path.join(run, "summary.json")))
            with open(os.path.join(run, "profiles.csv")) as g:
                yield r, summary, [{k: num(v) for k, v in x.items()} for x in csv.DictReader(g)]


def below_bed(summary, profile, share=1.0):
    """The cells that lie wholly below share x the bed height h_e."""
    h_e = summary["bed"]["height_m"]["mean"]
    dz = profile[1]["z_m"] - profile[0]["z_m"]
    return [c for c in profile if c["z_m"] + 0.5 * dz <= share * h_e]


def empty_cells_table(directory):
    """Per point: the largest share of the time any cell below h_e was empty, over the seeds."""
    rows = []
    for level, what in ((1.0, "below h_e"), (0.8, "below 0.8 h_e (the bed's interior)")):
        worst = {}
        for r, summary, profile in runs_of(directory):
            u = float(r[U])
            cells = below_bed(summary, profile, level)
            share = max((c["empty_time_share"] for c in cells), default=0.0)
            worst[u] = max(worst.get(u, 0.0), share)
        rows.append(["largest share of the time a cell %s was empty" % what] +
                    ["%.1f%%" % (100 * worst[u]) for u in sorted(worst)])
    return table(["u_sf [m/s], 3 seeds"] + ["%.2f" % u for u in sorted(worst)], rows)


def layering_table(directory, default_dir=None):
    """The layering sweep (cases/paper/layering.toml: 0.24 m/s, the paper's own liquid model against
    the particle kernel), and the default sweep's runs at the same u_sf when default_dir is given."""
    body = []
    runs = [(r["liquid.voidage"].strip('"'), r, s, p) for r, s, p in runs_of(directory)]
    if default_dir is not None:
        runs += [("default (" + DEFAULT_LABEL.replace(" (default)", "") + ", Ornstein–Uhlenbeck)", r, s, p)
                 for r, s, p in runs_of(default_dir) if abs(num(r[U]) - 0.24) < 1e-9]
    for name, r, summary, profile in runs:
        inner = below_bed(summary, profile, 0.8)
        body.append([name, r["seed"], r["valid"],
                     fmt(num(r["bed.solid_fraction"])),
                     "%.0f%%" % (100 * max((c["empty_time_share"] for c in inner), default=0.0)),
                     " ".join("%.2f" % c["solid_fraction"] for c in profile[:16]),
                     "; ".join(short_warning(w) for w in summary["warnings"]) or "none"])
    return table(["voidage", "seed", "valid", "eps_s", "most empty cell below 0.8 h_e",
                  "eps_s of the cells from the bottom, 12 mm each", "flags"], body)


def kinematic_wave_speed(n, v_inf, eps_s):
    """Continuity waves of a bed that follows u_sf = v_inf eps_L^n (Wallis 1969)."""
    return n * v_inf * eps_s * (1.0 - eps_s) ** (n - 1.0)


def mean_spread(values):
    """Mean and seed spread (sample standard deviation) of the finite values."""
    v = [x for x in values if x is not None and not math.isnan(x)]
    if not v:
        return float("nan"), float("nan")
    m = sum(v) / len(v)
    return m, (math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0)


def upper_bed(summary, profile, key):
    """Mean of `key` over the cells wholly between 0.5 h_e and 0.9 h_e."""
    h_e = summary["bed"]["height_m"]["mean"]
    dz = profile[1]["z_m"] - profile[0]["z_m"]
    cells = [c[key] for c in profile if c["z_m"] - 0.5 * dz >= 0.5 * h_e and c["z_m"] + 0.5 * dz <= 0.9 * h_e]
    return sum(cells) / len(cells) if cells else float("nan")


def wave_runs(directory, key):
    """{sweep value: [(summary, profile), ...]} of a sweep directory."""
    out = {}
    for r, summary, profile in runs_of(directory):
        out.setdefault(float(r[key]), []).append((summary, profile))
    return out


def waves_tables(out, fits, folder="waves"):
    """The voidage-wave tables: OUT/FOLDER/FORMULATION_FLUCTUATIONS (cases/paper/voidage_waves.toml;
    FOLDER waves: Eq. 11, which the file pins; waves_volume_flux: the liquid's continuity)."""
    main_rows, where_rows = [], []
    for form in ("consistent", "paper_literal"):
        for mode in ("off", "on"):
            directory = os.path.join(out, folder, "%s_%s" % (form, mode))
            if not os.path.exists(os.path.join(directory, "runs.csv")):
                continue
            for u, runs in sorted(wave_runs(directory, U).items()):
                def avg(f):
                    return mean_spread([f(s, p) for s, p in runs])
                vd = lambda s: s["voidage_diagnostics"]
                es = avg(lambda s, p: s["bed"]["solid_fraction"]["mean"])
                amp = avg(lambda s, p: vd(s)["wave_amplitude"]["mean"])
                ref = avg(lambda s, p: vd(s)["random_suspension_rms"])
                speed = avg(lambda s, p: vd(s)["wave_speed_m_s"]["mean"])
                corr = avg(lambda s, p: vd(s)["wave_correlation"])
                n, v_inf = fits[form]
                main_rows.append([
                    form, mode, fmt(u, 2), "%s ± %s" % (fmt(es[0]), fmt(es[1], 1)),
                    fmt(avg(lambda s, p: s["bed"]["interior_solid_fraction"])[0]),
                    fmt(avg(lambda s, p: vd(s)["seen_solid_fraction"]["mean"])[0]),
                    fmt(force_balance(u, "liquid.formulation=%s" % form)), fmt(rz_solid_fraction(u)),
                    fmt(amp[0], 2), fmt(ref[0], 2), fmt(amp[0] / ref[0], 2),
                    ("%s ± %s" % (fmt(speed[0]), fmt(speed[1], 1)) if amp[0] > ref[0] and not math.isnan(speed[0])
                     else "none") + " (corr %.2f)" % corr[0],
                    "%s / %s" % (fmt(kinematic_wave_speed(N_RZ, V_T, es[0])), fmt(kinematic_wave_speed(n, v_inf, es[0]))),
                    "%d/%d" % (sum(1 for s, p in runs if s["valid"]), len(runs))])
                where_rows.append([
                    form, mode, fmt(u, 2),
                    "%.3f" % avg(lambda s, p: p[0]["solid_fraction"])[0],
                    "%.3f" % avg(lambda s, p: upper_bed(s, p, "solid_fraction"))[0],
                    "%.3f" % avg(lambda s, p: p[0]["solid_fraction_rms"])[0],
                    "%.3f" % avg(lambda s, p: upper_bed(s, p, "solid_fraction_rms"))[0]])
    if not main_rows:
        return "not run\n"
    return (table(["formulation", "fluctuations", "u_sf [m/s]", "ε_s (bed)", "interior", "seen",
                   "force balance", "R-Z", "wave rms", "homogeneous rms", "ratio", "wave speed [m/s]",
                   "kinematic, R-Z / the sweep fit [m/s]", "valid"], main_rows) + "\n" +
            table(["formulation", "fluctuations", "u_sf [m/s]", "ε_s, bottom cell",
                   "ε_s, upper bed (0.5-0.9 h_e)", "rms, bottom cell", "rms, upper bed"], where_rows))


def continuity_tables(out, base, eq11):
    """The default before the elastic force, OUT/no_elastic (the liquid's 1-D continuity,
    cases/paper/no_elastic.toml), against the same with Eq. 11 (OUT/interstitial,
    cases/paper/interstitial.toml), and its waves against OUT/waves/consistent_on (Eq. 11) at the
    points both ran."""
    directory = os.path.join(out, "no_elastic")
    if eq11 is None or base is None:
        return "not run\n"
    warnings = run_warnings(directory)
    by_u = {r[U]: r for r in eq11}
    body = []
    for r in base:
        u = r[U]
        b = by_u.get(u)
        rz = rz_solid_fraction(u)
        body.append([fmt(u, 2),
                     "%s (%+.1f%%)" % (fmt(b["bed.solid_fraction"]), rel(b["bed.solid_fraction"], rz)) if b else "-",
                     "%s (%+.1f%%)" % (pm(r, "bed.solid_fraction"), rel(r["bed.solid_fraction"], rz)),
                     fmt(r["voidage_diagnostics.seen_solid_fraction"]), fmt(force_balance(u)), fmt(rz),
                     "%s / %s" % (fmt(b["granular_temperature_m2_s2"]), fmt(r["granular_temperature_m2_s2"])) if b else "-",
                     "%s / %s" % (fmt(b["granular_pressure_pa.direct"]), fmt(r["granular_pressure_pa.direct"])) if b else "-",
                     "%d/%d" % (r["valid_runs"], r["seeds"]), "; ".join(warnings.get(u, [])) or "none"])
    devs = [abs(rel(r["bed.solid_fraction"], rz_solid_fraction(r[U]))) for r in base]
    text = table(["u_sf [m/s]", "ε_s Eq. 11 (vs R-Z)", "ε_s volume_flux (vs R-Z)", "seen", "force balance",
                  "R-Z", "θ [m²/s²] Eq. 11 / volume_flux", "P direct [Pa] Eq. 11 / volume_flux",
                  "valid runs", "flags"], body)
    text += "\n- largest deviation from Richardson–Zaki: %.1f%% (Eq. 11 %.1f%%)\n" % (
        max(devs), max(abs(rel(r["bed.solid_fraction"], rz_solid_fraction(r[U]))) for r in eq11))
    text += fit_lines(base) + "\n"
    waves_dir = os.path.join(out, "waves", "consistent_on")
    if not os.path.exists(os.path.join(waves_dir, "runs.csv")):
        return text
    rows = []
    flux_runs, base_runs = wave_runs(directory, U), wave_runs(waves_dir, U)
    for u in sorted(set(flux_runs) & set(base_runs)):
        cells = [fmt(u, 2)]
        for f in (lambda s, p: s["voidage_diagnostics"]["wave_amplitude"]["mean"],
                  lambda s, p: s["voidage_diagnostics"]["wave_speed_m_s"]["mean"],
                  lambda s, p: p[0]["solid_fraction"],
                  lambda s, p: upper_bed(s, p, "solid_fraction"),
                  lambda s, p: upper_bed(s, p, "solid_fraction_rms")):
            a = mean_spread([f(s, p) for s, p in base_runs[u]])[0]
            b = mean_spread([f(s, p) for s, p in flux_runs[u]])[0]
            cells.append("%s / %s" % (fmt(a), fmt(b)))
        rows.append(cells)
    text += "(each cell: Eq. 11 / volume_flux, means of the seeds)\n\n" + table(
        ["u_sf [m/s]", "wave rms", "wave speed [m/s]", "ε_s, bottom cell", "ε_s, upper bed (0.5-0.9 h_e)",
         "rms, upper bed"], rows)
    return text


def continuity_models_table(out):
    """OUT/volume_flux_models/NAME (cases/paper/volume_flux_models.toml with liquid.voidage=NAME)
    against Richardson-Zaki, with Eq. 11's deviation for the same model (OUT/voidage/, the axial
    kernel's the 1 d one) in brackets when that sweep is in OUT."""
    directory = os.path.join(out, "volume_flux_models")
    names = sorted(os.listdir(directory)) if os.path.isdir(directory) else []
    eq11_dirs = {"ring_cells": "ring_cells", "own_cell": "own_cell", "axial_kernel": "axial_kernel_1d"}
    body, us = [], None
    for name in names:
        rows = read_sweep(os.path.join(directory, name))
        if rows is None:
            continue
        us = [r[U] for r in rows]
        eq11 = read_sweep(os.path.join(out, "voidage", eq11_dirs.get(name, name)))
        eq11_by_u = {r[U]: r for r in eq11} if eq11 else {}
        cells = [name.replace("_", " ")]
        for r in rows:
            dev = "%+.0f" % rel(r["bed.solid_fraction"], rz_solid_fraction(r[U]))
            o = eq11_by_u.get(r[U])
            cells.append(dev + (" (%+.0f)" % rel(o["bed.solid_fraction"], rz_solid_fraction(r[U])) if o else ""))
        cells.append("%d of %d" % (sum(1 for r in rows if r["valid_runs"] < r["seeds"]), len(rows)))
        body.append(cells)
    if not body:
        return "not run\n"
    return ("(each cell: volume_flux (Eq. 11) against Richardson–Zaki [%])\n\n" +
            table(["model"] + ["%.2f" % u for u in us] + ["points with a flagged run"], body))


def bed_height_table(out):
    """OUT/bed_height/uU (cases/paper/bed_height.toml): the bed against its particle count."""
    rows = []
    for name in sorted(os.listdir(os.path.join(out, "bed_height"))) if os.path.isdir(os.path.join(out, "bed_height")) else []:
        directory = os.path.join(out, "bed_height", name)
        if not os.path.exists(os.path.join(directory, "runs.csv")):
            continue
        for count, runs in sorted(wave_runs(directory, "particles.count").items()):
            def avg(f):
                return mean_spread([f(s, p) for s, p in runs])[0]
            case = open(os.path.join(directory, "case.toml")).read()
            u = float(re.search(r"superficial_velocity_m_s = ([0-9.eE+-]+)", case).group(1))
            mean = "volume_flux" if 'mean_velocity = "volume_flux"' in case else "Eq. 11"
            es = avg(lambda s, p: s["bed"]["solid_fraction"]["mean"])
            rows.append([fmt(u, 2), mean, "%d" % count, "%.3f" % avg(lambda s, p: s["bed"]["height_m"]["mean"]),
                         "%.3f" % es, "%+.0f%%" % rel(es, rz_solid_fraction(u)),
                         "%.3f" % avg(lambda s, p: p[0]["solid_fraction"]),
                         "%.3f" % avg(lambda s, p: upper_bed(s, p, "solid_fraction")),
                         "%.3f" % avg(lambda s, p: s["voidage_diagnostics"]["wave_amplitude"]["mean"]),
                         "%.3f" % avg(lambda s, p: upper_bed(s, p, "solid_fraction_rms")),
                         "%d/%d" % (sum(1 for s, p in runs if s["valid"]), len(runs))])
    if not rows:
        return "not run\n"
    return table(["u_sf [m/s]", "liquid mean velocity", "particles", "h_e [m]", "ε_s (bed)", "vs R-Z", "ε_s, bottom cell",
                  "ε_s, upper bed", "wave rms (bed)", "rms, upper bed", "valid"], rows)


def elastic_tables(out, base, before):
    """The elastic force: the voidage models with it (the axial kernel OUT/axial_elastic,
    OUT/elastic_particle_kernel and the other models in OUT/elastic_models/,
    cases/paper/elastic_models.toml) against Richardson-Zaki, and the axial kernel with it (`base`)
    against the default (`before`: the particle kernel, no elastic force), point by point."""
    us = [r[U] for r in base]
    models = [("axial_elastic", "axial kernel σ = 1 d"),
              ("elastic_particle_kernel", "particle kernel σ = 1 d")]
    edir = os.path.join(out, "elastic_models")
    for name in sorted(os.listdir(edir)) if os.path.isdir(edir) else []:
        models.append((os.path.join("elastic_models", name), name.replace("_", " ")))
    body = []
    for path, name in models:
        rows, devs, flagged = model_deviations(out, path, us)
        if rows is None:
            body.append([name] + ["not run"] * (len(us) + 2))
            continue
        body.append([name] + ["%+.1f" % devs[u] if u in devs else "" for u in us] +
                    ["%.1f%%" % max(abs(d) for d in devs.values()), "%d of %d" % (flagged, len(rows))])
    text = "(each cell: bed ε_s against Richardson–Zaki (v_t) [%]; all with the liquid's continuity)\n\n"
    text += table(["voidage, with the elastic force"] + ["%.2f" % u for u in us] +
                  ["worst", "points with a flagged run"], body)
    if before is None:
        return text + "\n(no OUT/paper: the default not in OUT)\n"
    by_u = {r[U]: r for r in before}
    rows = []
    for r in base:
        u = r[U]
        b = by_u.get(u)
        if b is None:
            continue
        rz = rz_solid_fraction(u)
        pair = lambda key: "%s / %s" % (fmt(r[key]), fmt(b[key]))
        rows.append([fmt(u, 2),
                     "%s (%+.1f%%)" % (pm(r, "bed.solid_fraction"), rel(r["bed.solid_fraction"], rz)),
                     "%s (%+.1f%%)" % (fmt(b["bed.solid_fraction"]), rel(b["bed.solid_fraction"], rz)),
                     pair("voidage_diagnostics.seen_solid_fraction"),
                     pair("voidage_diagnostics.wave_amplitude"), pair("granular_temperature_m2_s2"),
                     pair("granular_pressure_pa.direct"), pair("granular_pressure_pa.eq19"),
                     pair("wall_collision_frequency_hz"),
                     "%d/%d, %d/%d" % (r["valid_runs"], r["seeds"], b["valid_runs"], b["seeds"])])
    text += "\n(each pair: the axial kernel with the elastic force / the particle kernel without it, today's default)\n\n"
    text += table(["u_sf [m/s]", "ε_s axial + elastic (vs R-Z)", "ε_s 3-D kernel (vs R-Z)", "seen", "wave rms",
                   "θ [m²/s²]", "P direct [Pa]", "P Eq. 19 [Pa]", "f_p-w [Hz]", "valid runs"], rows)
    return text


def expansion_band(case_file, u):
    """The band of the bed-expansion references with the wall in them (docs/references.md) at u:
    (least, largest) solid fraction, as `lfb check` prints it for the case."""
    args = [LFB, "check", case_file, "--set", "%s=%g" % (U, u)]
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    m = re.search(r"expansion band\s+solid fraction ([0-9.eE+-]+)-([0-9.eE+-]+), ", text)
    return (float(m.group(1)), float(m.group(2))) if m else (float("nan"),) * 2


def band_distance(es, band):
    """How far eps_s lies outside the band [solid fraction]: 0 inside, + above, - below."""
    lo, hi = band
    return es - hi if es > hi else (es - lo if es < lo else 0.0)


def read_case(directory):
    """The sweep's resolved base case (case.toml) as a dict (tomllib, Python 3.11)."""
    import tomllib
    with open(os.path.join(directory, "case.toml"), "rb") as f:
        return tomllib.load(f)


def elastic_stress_ratio(rows, case):
    """Foscolo and Gibilaro's elastic force as a stress (docs/theory.md): its force per unit
    volume, -C g d (rho_p - rho_L) eps_s d(eps_s)/dz, is -d/dz of P_el = C g d (rho_p - rho_L)
    eps_s^2 / 2, the integral of its modulus over eps_s; P_el at the bed's eps_s over the direct
    wall stress the DEM measures, (least, largest) over the points. None when the force is off."""
    liquid = case["liquid"]
    if liquid.get("elastic_force", "off") == "off" or liquid.get("elastic_coefficient", 0) == 0:
        return None
    p = case["particles"]
    scale = (0.5 * liquid["elastic_coefficient"] * case["gravity"]["acceleration_m_s2"] *
             p["diameter_m"] * (p["density_kg_m3"] - liquid["density_kg_m3"]))
    ratios = [scale * r["bed.solid_fraction"] ** 2 / r["granular_pressure_pa.direct"]
              for r in rows if r["granular_pressure_pa.direct"] > 0]
    return min(ratios), max(ratios)


def grid_locked_runs(directory):
    """'locked/measured' runs of the grid-artefact flag (docs/artefact_flag.md), from each run's
    summary.json; '—' where the runs are not there or predate the flag."""
    locked = measured = 0
    try:
        for _, summary, _ in runs_of(directory):
            g = summary.get("voidage_diagnostics", {}).get("grid_layering")
            if g is None:
                return "—"
            measured += bool(g["measured"])
            locked += bool(g["locked"])
    except FileNotFoundError:
        return "—"
    return "%d/%d" % (locked, measured)


def valid_runs(directory):
    with open(os.path.join(directory, "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    return sum(r["valid"] == "true" for r in runs), len(runs)


def model_row(name, directory):
    """One row of the model table (docs/validation.md, "The liquid models by the yardsticks")."""
    rows = read_sweep(directory)
    case = read_case(directory)
    case_file = os.path.join(directory, "case.toml")
    v_t = case["liquid"]["terminal_velocity_m_s"]
    dynamic_pressure = 0.5 * case["particles"]["density_kg_m3"] * v_t * v_t
    devs = [rel(r["bed.solid_fraction"], rz_solid_fraction(r[U], v_t)) for r in rows]
    dist = [band_distance(r["bed.solid_fraction"], expansion_band(case_file, r[U])) for r in rows]
    n, v_inf, sn = fit_rz(rows, 0.12)
    xc, yc, ic = peak(rows, "granular_pressure_pa.collisional")
    xt, _, it = peak(rows, "granular_temperature_m2_s2")
    nan = float("nan")
    empty = sum(r.get("voidage_diagnostics.empty_slab_share", nan) > 0 for r in rows)
    waves = [r.get("voidage_diagnostics.wave_amplitude", nan) for r in rows]
    elastic = elastic_stress_ratio(rows, case)
    good, total = valid_runs(directory)
    return [name, "%d/%d" % (good, total),
            "%+.1f%% … %+.1f%%" % (min(devs), max(devs)),
            "%d/%d; %+.3f … %+.3f" % (sum(d == 0 for d in dist), len(dist), min(dist), max(dist)),
            "%.2f ± %.2f, %.3f m/s" % (n, sn, v_inf),
            "%s%s, %.2e" % (fmt(xc), "" if ic else " (end)", yc / dynamic_pressure),
            "%s%s" % (fmt(xt), "" if it else " (end)"),
            "%d/%d" % (empty, len(rows)), grid_locked_runs(directory),
            "%s … %s" % (fmt(min(waves)), fmt(max(waves))),
            "—" if elastic is None else "%.0f … %.0f" % elastic]


def model_table(models):
    """The liquid models by the yardsticks of docs/validation.md, one row per (name, sweep dir)."""
    body = [model_row(name, d) for name, d in models if read_sweep(d) is not None]
    return table(["model", "valid runs", "eps_s vs R-Z (v_inf = v_t)",
                  "points in the wall band; distance outside it [eps_s]",
                  "fit n, v_inf (u_sf ≥ 0.12)",
                  "collisional P peak at eps_s, peak / (½ rho_p v_t²) (Zenit: 0.30-0.40)",
                  "theta peak at eps_s", "points with empty cells",
                  "runs locked to the cells (docs/artefact_flag.md)",
                  "cell rms of eps_s (voidage waves), least … largest",
                  "elastic stress / direct wall stress"], body)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "runs/validation"
    base = read_sweep(os.path.join(out, "paper"))
    if base is None:
        sys.exit("validation_tables.py: %s/paper/sweep.csv missing: run scripts/validate_paper.sh" % out)
    print("<!-- made by scripts/validation_tables.py %s -->\n" % out)
    print("### Bed expansion against Richardson–Zaki (default model)\n")
    print("<!-- expansion-table: default -->")  # tests/app/test_paper_trends.sh reads this table
    print(expansion_table(base, run_warnings(os.path.join(out, "paper"))))
    print(fit_lines(base))
    print("### Peaks (default model)\n")
    print(peaks_table(base))
    print("### Standard errors (seed spread included)\n")
    print(stderr_table(base))
    print("### Empty cells inside the bed (default model)\n")
    print(empty_cells_table(os.path.join(out, "paper")))
    if os.path.exists(os.path.join(out, "layering", "sweep.csv")):
        print("### Layering: the paper's literal liquid model at u_sf = 0.24 m/s\n")
        print(layering_table(os.path.join(out, "layering"), os.path.join(out, "paper")))
    print("### Eq. 19 against the exact wall force\n")
    print(estimate_table(base))
    before = read_sweep(os.path.join(out, "no_elastic"))
    # The sections made with the axial kernel and the elastic force (the sensitivity sweeps,
    # paper_literal, the elastic models) are compared with its sweep, the default before the choice.
    axial = read_sweep(os.path.join(out, "axial_elastic"))
    if axial is not None:
        print("### The elastic force (cases/paper/axial_elastic.toml, elastic_models.toml; against the default)\n")
        print(elastic_tables(out, axial, base))
    print("### Voidage models: bed eps_s against Richardson–Zaki (v_t) [%] at each u_sf [m/s]\n")
    print("(Eq. 11 and no elastic force unless the row says otherwise)\n")  # cases/paper/voidage/ pins it
    print(voidage_table(out, base))
    voidage_figure(out, os.path.join(out, "figures"))
    own = read_sweep(os.path.join(out, "voidage", "own_cell"))
    eq11 = read_sweep(os.path.join(out, "interstitial"))
    if own is not None:
        # Both with Eq. 11 (cases/paper/voidage/ pins it), so that only the voidage differs.
        print("### Own cell against the particle kernel (both Eq. 11)\n")
        print(side_by_side(eq11 or base, own, "particle kernel" if eq11 else "default", "own cell"))
        print(expansion_table(own, run_warnings(os.path.join(out, "voidage", "own_cell"))))
    lit = read_sweep(os.path.join(out, "paper_literal"))
    if lit is not None:
        print("### paper_literal formulation\n")
        print(expansion_table(lit, run_warnings(os.path.join(out, "paper_literal")),
                              ("liquid.formulation=paper_literal",)))
        print(fit_lines(lit))
        print(peaks_table(lit))
        if axial is not None:  # paper_literal.toml pins the axial kernel and the elastic force
            print(side_by_side(axial, lit, "consistent", "paper_literal"))
    if axial is not None:  # cases/paper/sensitivity/ pins the axial kernel and the elastic force
        print("### Sensitivity\n")
        print(sensitivity_table(out, axial))
    # The kinematic speeds take the fit of the sweep with the waves' own liquid model; paper_literal
    # with Eq. 11 has no sweep of its own since paper_literal.toml took the continuity (its fit,
    # on docs/validation.md, was made before), so that column reads "—" for it.
    nan2 = (float("nan"),) * 2
    fits = {"consistent": fit_rz(eq11 or base, 0.12)[:2], "paper_literal": nan2}
    print("### Voidage waves (cases/paper/voidage_waves.toml)\n")
    print(waves_tables(out, fits))
    # The continuity's waves, without the elastic force: the fit of the default before (its
    # paper_literal sweep was rerun with the elastic force, so "—" for it, as above).
    fits = {"consistent": fit_rz(before, 0.12)[:2] if before is not None else nan2,
            "paper_literal": nan2}
    print("### Voidage waves with the liquid's continuity (cases/paper/voidage_waves.toml, "
          "--set liquid.mean_velocity=volume_flux)\n")
    print(waves_tables(out, fits, "waves_volume_flux"))
    fits = {"consistent": fit_rz(axial, 0.12)[:2] if axial is not None else nan2,
            "paper_literal": fit_rz(lit, 0.12)[:2] if lit is not None else nan2}
    print("### Voidage waves with the elastic force (voidage_waves.toml --set "
          "liquid.mean_velocity=volume_flux --set liquid.voidage=axial_kernel --set "
          "liquid.elastic_force=foscolo_gibilaro)\n")
    print(waves_tables(out, fits, "waves_elastic"))
    print("### Bed height (cases/paper/bed_height.toml)\n")
    print(bed_height_table(out))
    print("### The liquid's continuity (cases/paper/no_elastic.toml against cases/paper/interstitial.toml)\n")
    print(continuity_tables(out, before, eq11))
    print(continuity_models_table(out))


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--models":
        # scripts/validation_tables.py --models NAME=DIR ...: the model table alone.
        print(model_table([arg.split("=", 1) for arg in sys.argv[2:]]))
    else:
        main()
