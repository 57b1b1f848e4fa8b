#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Rebuilds the seed corpora under tests/fuzz/corpus/ from the scripts the
# project already has, each file named by its SHA-1 (libFuzzer's naming), so
# that copies collapse. Usage: make_corpus.sh [BTSYNTH] — with a btsynth
# binary it also records a trace of every sample for the trace checker.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
btsynth="${1:-}"
scripts=()
while IFS= read -r -d '' f; do scripts+=("$f"); done < <(
  find "$root/samples" "$root/tests/golden" "$root/../shared/spec/examples" -name '*.bts' -size -8k -print0 2>/dev/null | sort -z)

add() {   # add DIR FILE
  local sum; sum="$(sha1sum < "$2" | cut -c1-40)"
  cp "$2" "$1/$sum"
}
for t in parser interpreter; do
  rm -rf "$here/corpus/$t"
  mkdir -p "$here/corpus/$t"
  for f in "${scripts[@]}"; do add "$here/corpus/$t" "$f"; done
done
if [ -n "$btsynth" ]; then
  rm -rf "$here/corpus/trace_check"
  mkdir -p "$here/corpus/trace_check"
  tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
  for f in "$root"/samples/*.bts; do
    # Pictures and exports would land in the sample folder: run a copy.
    (cd "$tmp" && cp "$f" s.bts && timeout 60 "$btsynth" s.bts --trace t.jsonl > /dev/null 2>&1 || true)
    # Traces are long; the checker's paths show up in their first lines.
    if [ -s "$tmp/t.jsonl" ]; then head -c 6000 "$tmp/t.jsonl" | sed '$d' > "$tmp/cut.jsonl"; add "$here/corpus/trace_check" "$tmp/cut.jsonl"; fi
  done
fi
du -sh "$here/corpus"/*
