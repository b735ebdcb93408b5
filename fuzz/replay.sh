#!/usr/bin/env bash
# Replays every regression input on its target (a crash or a sanitizer report fails the test).
# Usage: replay.sh REGRESSIONS_DIR CHECK_REPLAY PARTICLE_FILE_REPLAY
set -euo pipefail
dir=$1
export TMPDIR=$(mktemp -d)
trap 'rm -rf "$TMPDIR"' EXIT
replay() {
  local files=()
  [ -d "$dir/$1" ] && mapfile -t files < <(find "$dir/$1" -type f | sort)
  [ ${#files[@]} -eq 0 ] && return 0
  "$2" "${files[@]}" > /dev/null
  echo "$1: ${#files[@]} inputs replayed"
}
replay fuzz_check "$2"
replay fuzz_particle_file "$3"
