# What the shell tests of the program share (sourced by the scripts beside it).

# Starts `lfb run --out DIR ARGS...` in the background, waits for its first checkpoint and stops
# it with SIGNAL: a run directory with a checkpoint and no summary.
# Usage: stop_after_first_checkpoint SIGNAL LFB DIR ARGS...
stop_after_first_checkpoint() {
  local signal=$1 lfb=$2 dir=$3; shift 3
  "$lfb" run --out "$dir" "$@" & local run=$!
  for _ in $(seq 1 6000); do
    ls "$dir/checkpoint/"*.ckpt > /dev/null 2>&1 && break
    sleep 0.01
  done
  kill "-$signal" "$run"; wait "$run" 2>/dev/null || true
}
