#!/usr/bin/env bash
# A run killed with SIGKILL at random moments and resumed each time, one stopped with Ctrl-C
# (SIGINT) and one stopped with a second Ctrl-C at once, end with results identical bit for bit to
# the run that was never interrupted; a truncated or corrupted newest checkpoint is refused and
# the one before it used, a checkpoint of another format refused with a message. A killed run
# keeps timeseries.csv up to its last output interval; checkpoints keep one size however long the
# run; run.log holds what the run said, its warnings too. profile_series.csv, whose length follows
# from timeseries.csv's, ends as the uninterrupted run's too.
# Usage: test_resume.sh LFB WORKDIR [TIME_STEP_S]
# (TIME_STEP_S 1e-5, the case's, unless given: the sanitizer builds take 5e-5, a fifth of the
# steps, so that their run of 2 s takes about the wall time of the release build's.)
set -euo pipefail
source "$(dirname "$0")/helpers.sh"
lfb=$1
work=$2
dt=${3:-1e-5}
steps_per_s=$(awk -v dt="$dt" 'BEGIN { printf "%d", 1 / dt + 0.5 }')
checkpoint_steps=$((steps_per_s / 20))  # the checkpoint interval of opts, 0.05 s
rm -rf "$work" && mkdir -p "$work"
# The paper's case shortened to 2 s, a checkpoint every 0.05 s (long enough that five kills, each
# after a random 0-0.4 s more, come before the end even in a fast build).
opts=(--set time.duration_s=2.0 --set output.checkpoint_interval_s=0.05 --set output.collisions=true
      --set output.profile_series=true --set time.time_step_s="$dt" --quiet)
"$lfb" run --out "$work/ref" "${opts[@]}"

same() {  # the outputs of two runs, less what depends on the wall clock or on having resumed
  for f in particles.csv timeseries.csv profiles.csv collisions.csv profile_series.csv; do
    cmp -s "$1/$f" "$2/$f" || { echo "$f differs between $1 and $2"; exit 1; }
  done
  strip='"(wall_time_s|particle_steps_per_s|resumed|threads)"'
  diff <(grep -Ev "$strip" "$1/summary.json") <(grep -Ev "$strip" "$2/summary.json") >/dev/null ||
    { echo "summary.json differs between $1 and $2"; exit 1; }
}

# run.log holds what lfb run says even with --quiet: the liquid's constants, every warning of
# summary.json, the results.
grep -q "^lfb: liquid: C_d0 calibration factor" "$work/ref/run.log" || { echo "run.log lacks the liquid's constants"; exit 1; }
grep -q "^     wall pressure direct .* wall collisions" "$work/ref/run.log" || { echo "run.log lacks the results"; exit 1; }
warnings=$(sed -n '/^  "warnings": \[/,/^  \]/p' "$work/ref/summary.json" | sed -n 's/^    "\(.*\)",\{0,1\}$/\1/p')
[ -n "$warnings" ] || { echo "the 2 s run has no warning to look for in run.log"; exit 1; }
while IFS= read -r w; do
  grep -qF "lfb: warning: $w" "$work/ref/run.log" || { echo "run.log lacks the warning: $w"; exit 1; }
done <<< "$warnings"

newest() { ls "$work/killed/checkpoint/"*.ckpt 2>/dev/null | sort | tail -1; }
# After a SIGKILL, timeseries.csv holds the rows up to the last output interval the run reached,
# whole: the first bytes of the uninterrupted run's file, a row at t = 0 and every 0.01 s to its
# last one (no row lost), at least up to the newest checkpoint (a step is dt).
series_kept() {
  local f=$1/timeseries.csv checkpoint=$2
  [ -f "$f" ] || { echo "no timeseries.csv in $1 after SIGKILL">&2; exit 1; }
  cmp -s -n "$(stat -c %s "$f")" "$f" "$work/ref/timeseries.csv" ||
    { echo "$f after SIGKILL is not the start of the uninterrupted run's">&2; exit 1; }
  [ -z "$(tail -c 1 "$f")" ] || { echo "$f ends inside a row">&2; exit 1; }
  local last rows step=0
  last=$(tail -1 "$f" | cut -d, -f1)
  rows=$(($(wc -l < "$f") - 1))
  awk -v t="$last" -v n="$rows" 'BEGIN { exit !(n == int(t / 0.01 + 0.5) + 1) }' ||
    { echo "$f: $rows rows up to t = $last s, expected one every 0.01 s from 0">&2; exit 1; }
  if [ -n "$checkpoint" ]; then step=$(basename "$checkpoint" .ckpt); step=$((10#${step#step_})); fi
  awk -v t="$last" -v s="$step" -v dt="$dt" 'BEGIN { exit !(t >= s * dt - 1e-9) }' ||
    { echo "$f ends at t = $last s, before the checkpoint of step $step">&2; exit 1; }
  echo "$rows"
}
# Waits until the run has written a checkpoint past `$1` (so that every kill leaves progress
# behind, however slow the build), then a random 0-0.4 s more.
wait_for_progress() {
  for _ in $(seq 1 6000); do
    [ "$(newest)" != "$1" ] && [ -n "$(newest)" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.01
  done
  sleep "0.$((RANDOM % 5))"
}

# Runs into DIR, sends SIGINT once two checkpoints exist, and expects exit status 130.
interrupt_after_two_checkpoints() {
  local dir=$1; shift
  "$lfb" run --out "$dir" "$@" & local run=$!
  for _ in $(seq 1 6000); do
    [ "$(ls "$dir/checkpoint/"*.ckpt 2>/dev/null | wc -l)" -ge 2 ] && break
    sleep 0.01
  done
  kill -INT "$run"
  local status=0; wait "$run" || status=$?
  [ "$status" -eq 130 ] || { echo "SIGINT gave exit status $status in $dir, expected 130"; exit 1; }
}

# Killed five times at random moments, resumed each time. Each resume starts from the newest
# checkpoint the kill left (so a kill costs at most one checkpoint interval, 0.05 s),
# and removes the temporary file of a write the kill cut short (one is planted before each resume,
# named as write_file_atomically names them); none is left at the end.
"$lfb" run --out "$work/killed" "${opts[@]}" & pid=$!
kills=0
expected=()
sizes=()
for k in 1 2 3 4 5; do
  wait_for_progress "$(newest)"
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid"; wait "$pid" 2>/dev/null || true; kills=$((kills + 1))
  fi
  [ -f "$work/killed/summary.json" ] && break
  series_kept "$work/killed" "$(newest)" > /dev/null
  sizes+=("$(stat -c %s "$(newest)")")
  expected+=("$(basename "$(newest)")")
  : > "$work/killed/checkpoint/${expected[-1]}.tmp.1.$k"
  : > "$work/killed/timeseries.csv.tmp.1.$k"
  "$lfb" resume "$work/killed" 2> "$work/resume_$k.err" & pid=$!
done
wait "$pid" 2>/dev/null || true
while [ ! -f "$work/killed/summary.json" ]; do "$lfb" resume "$work/killed" --quiet; done
echo "killed $kills times"
[ "$kills" -ge 5 ] || { echo "the run finished before it was killed 5 times"; exit 1; }
for k in "${!expected[@]}"; do
  grep -q "resuming .* (${expected[$k]})" "$work/resume_$((k + 1)).err" ||
    { echo "resume $((k + 1)) did not start from the newest checkpoint ${expected[$k]}:";
      cat "$work/resume_$((k + 1)).err"; exit 1; }
done
# The checkpoints' size does not grow with the run: what does (the time series, the collisions,
# the bed samples and wall tallies behind the report) is in files beside them. What varies is
# the contact lists (neighbour pairs, contact springs, open wall contacts), which follow the
# bed's packing: 65-74 kB from 0.1 to 1.9 s of this case (measured every 0.1 s), within 25%.
# (Holding the series, the checkpoints grew 560 kB per simulated second, 309 kB at 0.5 s.)
min=${sizes[0]} max=${sizes[0]}
for s in "${sizes[@]}"; do
  if ((s < min)); then min=$s; fi
  if ((s > max)); then max=$s; fi
done
((max * 4 <= min * 5)) || { echo "checkpoints of ${sizes[*]} bytes: they grow with the run"; exit 1; }
grep -c "^lfb: resuming " "$work/killed/run.log" | grep -qx "$kills" ||
  { echo "run.log of the killed run does not hold its $kills resumes"; exit 1; }
left=$(find "$work/killed" -name '*.tmp.*' | wc -l)
[ "$left" -eq 0 ] || { echo "$left temporary files left in the run folder"; exit 1; }
same "$work/ref" "$work/killed"

# Ctrl-C: exit status 130, a checkpoint, the outputs so far; then resumed. (Stopped after its
# second checkpoint, so that one older than the newest exists.)
interrupt_after_two_checkpoints "$work/stopped" "${opts[@]}"
ls "$work/stopped/checkpoint/"*.ckpt >/dev/null
[ -f "$work/stopped/timeseries.csv" ] || { echo "no timeseries.csv after SIGINT"; exit 1; }
[ ! -f "$work/stopped/summary.json" ] || { echo "an interrupted run wrote summary.json"; exit 1; }

# Ctrl-C twice: the second quits at once, writing nothing; the last checkpoint is whole and the
# appended files are cut back to it, so the run resumes to the same bits. (The run is stopped,
# sent SIGINT then SIGTERM, and continued: both arrive before its next step, as two Ctrl-C in a
# row would. Two SIGINTs sent to a stopped process would merge into one.)
"$lfb" run --out "$work/twice" "${opts[@]}" 2> "$work/twice.err" & run=$!
for _ in $(seq 1 6000); do
  [ "$(ls "$work/twice/checkpoint/"*.ckpt 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.01
done
sleep 0.$((RANDOM % 3))
kill -STOP "$run"; kill -INT "$run"; kill -TERM "$run"; kill -CONT "$run"
status=0; wait "$run" || status=$?
[ "$status" -eq 130 ] || { echo "two signals gave exit status $status, expected 130"; exit 1; }
grep -q "stopped at once" "$work/twice.err" || { echo "the second signal did not quit at once:"; cat "$work/twice.err"; exit 1; }
for ck in "$work/twice/checkpoint/"*.ckpt; do  # only the periodic ones, every 0.05 s
  step=$(basename "$ck" .ckpt); step=$((10#${step#step_}))
  ((step % checkpoint_steps == 0)) || { echo "a checkpoint at step $step after the second signal"; exit 1; }
done
series_kept "$work/twice" "$(ls "$work/twice/checkpoint/"*.ckpt | sort | tail -1)" > /dev/null
"$lfb" resume "$work/twice" --quiet
same "$work/ref" "$work/twice"

# A run that writes no checkpoint at all, killed: timeseries.csv has every row up to the last
# output interval (at least 30: it is killed once it has them).
"$lfb" run --out "$work/nockpt" "${opts[@]}" --set output.checkpoint_interval_s=0 & pid=$!
for _ in $(seq 1 6000); do
  [ "$(wc -l < "$work/nockpt/timeseries.csv" 2>/dev/null || echo 0)" -ge 31 ] && break
  sleep 0.01
done
kill -KILL "$pid"; wait "$pid" 2>/dev/null || true
rows=$(series_kept "$work/nockpt" "")
((rows >= 30)) || { echo "only $rows rows kept after SIGKILL"; exit 1; }

# One sphere resting on the bottom (example 01 past its bounces) has a state of fixed size: its
# checkpoints at 25 s and 30 s, say, are of the same size to the byte, though a row of
# timeseries.csv comes every millisecond and a bed sample every 0.01 s.
"$lfb" run "$(dirname "$0")/../../cases/examples/01_bouncing_sphere.toml" --out "$work/sphere" \
  --set time.duration_s=1000 --set output.checkpoint_interval_s=5 --quiet 2>/dev/null & run=$!
for _ in $(seq 1 6000); do
  [ "$(ls "$work/sphere/checkpoint/"*.ckpt 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.01
done
kill -KILL "$run"; wait "$run" 2>/dev/null || true
mapfile -t kept < <(ls "$work/sphere/checkpoint/"*.ckpt | sort | tail -2)
[ "$(stat -c %s "${kept[0]}")" -eq "$(stat -c %s "${kept[1]}")" ] ||
  { echo "the resting sphere's checkpoints differ in size: $(stat -c '%n %s' "${kept[@]}")"; exit 1; }

# The newest checkpoint cut short: refused with a message, the one before it resumes.
newest=$(ls "$work/stopped/checkpoint/"*.ckpt | sort | tail -1)
head -c 1000 "$newest" > "$newest.cut" && mv "$newest.cut" "$newest"
"$lfb" resume "$work/stopped" 2> "$work/resume.err"
grep -q "truncated" "$work/resume.err" || { echo "no word of the truncated checkpoint:"; cat "$work/resume.err"; exit 1; }
same "$work/ref" "$work/stopped"

# The contact memory and the other liquid modes through a checkpoint: wet restitution (a damping
# per contact), friction (tangential springs, rotation), the drag coefficient held per interval,
# the paper's redrawn fluctuations, the liquid's flux from the solids'. Stopped by SIGINT after two
# checkpoints, resumed.
modes=(--set time.duration_s=1.0 --set output.checkpoint_interval_s=0.05 --quiet
       --set time.time_step_s="$dt"
       --set contact.restitution_model=\"wet\" --set contact.friction_coefficient=0.3
       --set liquid.drag_coefficient_update=\"interval\" --set liquid.fluctuations=\"redraw\"
       --set liquid.mean_velocity=\"volume_flux\")
"$lfb" run --out "$work/modes_ref" "${modes[@]}"
interrupt_after_two_checkpoints "$work/modes" "${modes[@]}"
# One byte of the newest checkpoint flipped in the middle (its size stays right): the checksum
# refuses it, with a message, and the one before it resumes.
newest=$(ls "$work/modes/checkpoint/"*.ckpt | sort | tail -1)
middle=$(( $(stat -c %s "$newest") / 2 ))
byte=$(od -An -tu1 -j "$middle" -N1 "$newest" | tr -d ' ')
printf "$(printf '\\%03o' $(( byte ^ 1 )))" | dd of="$newest" bs=1 seek="$middle" conv=notrunc 2>/dev/null
"$lfb" resume "$work/modes" --quiet 2> "$work/corrupt.err"
grep -q "checksum mismatch" "$work/corrupt.err" ||
  { echo "no word of the corrupted checkpoint:"; cat "$work/corrupt.err"; exit 1; }
for f in particles.csv timeseries.csv profiles.csv; do
  cmp -s "$work/modes_ref/$f" "$work/modes/$f" || { echo "$f differs (wet, friction, interval, redraw)"; exit 1; }
done

# A run that goes on past its duration while its bed is not steady (time.max_duration_s): the
# default case's bed is still settling at 2 s and steady before 6 s. Killed inside the extension
# (after a checkpoint past 2 s) and resumed, it stops at the same check and gives the same bits.
ext=(--set time.duration_s=2.0 --set time.max_duration_s=6.0 --set output.checkpoint_interval_s=0.25
     --set output.collisions=true --set output.profile_series=true --set time.time_step_s="$dt"
     --quiet)
"$lfb" run --out "$work/ext_ref" "${ext[@]}"
summary_number() { grep -o "\"$2\": [0-9.e+-]*" "$1/summary.json" | head -1 | awk '{print $2}'; }
ran=$(summary_number "$work/ext_ref" simulated_time_s)
awk -v t="$ran" 'BEGIN { exit !(t > 2.0 && t <= 6.0) }' ||
  { echo "the extended run stopped at t = $ran s, expected past 2 s and at most 6 s"; exit 1; }
grep -q '"steady_state": "steady"' "$work/ext_ref/summary.json" ||
  { echo "the extended run ended without a steady state"; exit 1; }
"$lfb" run --out "$work/ext" "${ext[@]}" & pid=$!
for _ in $(seq 1 60000); do
  last=$(ls "$work/ext/checkpoint/"*.ckpt 2>/dev/null | sort | tail -1 || true)
  [[ -n $last && $(basename "$last") > $(printf 'step_%012d.ckpt' $((2 * steps_per_s))) ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
kill -KILL "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true
[ ! -f "$work/ext/summary.json" ] || { echo "the extended run finished before it was killed"; exit 1; }
"$lfb" resume "$work/ext" --quiet
same "$work/ext_ref" "$work/ext"
echo "extended to t = $ran s, killed past 2 s, resumed: identical"

# An interrupted run is not overwritten by a new one without --force.
stop_after_first_checkpoint KILL "$lfb" "$work/half" "${opts[@]}"
status=0; "$lfb" run --out "$work/half" "${opts[@]}" 2>/dev/null || status=$?
[ "$status" -eq 2 ] || { echo "a new run over an interrupted one gave $status, expected 2"; exit 1; }

# A checkpoint of another format (an older lfb's) is refused with a message saying so.
for ck in "$work/half/checkpoint/"*.ckpt; do printf '7' | dd of="$ck" bs=1 seek=7 conv=notrunc 2>/dev/null; done
status=0; "$lfb" resume "$work/half" --quiet 2> "$work/format.err" || status=$?
[ "$status" -eq 2 ] || { echo "resume of an older format gave $status, expected 2"; exit 1; }
grep -q "written by another version of lfb (format 7, this one reads 9)" "$work/format.err" ||
  { echo "no word of the checkpoint's format:"; cat "$work/format.err"; exit 1; }

# A finished run has nothing to resume.
status=0; "$lfb" resume "$work/ref" --quiet 2>/dev/null || status=$?
[ "$status" -eq 2 ] || { echo "resume of a finished run gave $status, expected 2"; exit 1; }
echo "resume: identical after $kills kills, after SIGINT, and past a truncated checkpoint"
