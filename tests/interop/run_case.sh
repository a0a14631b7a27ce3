#!/usr/bin/env bash
# One interoperability test: writes MODEL in FORMAT with swept into a fresh
# temporary folder and checks the file with check.mjs (three.js's loaders,
# glTF-Validator, manifold-3d) against the counts, volumes and areas swept
# printed while writing it.
#
#   run_case.sh SWEPT MODEL FORMAT [--up y|z] [--drawn-up y|z] [--scale S] [--unit U]
#
# MODEL is a .swp file, or demo for what `swept demo` writes. FORMAT is obj,
# stl, ply, glb, gltf or 3mf, or stl-ascii or ply-ascii for the same with
# --ascii; or self-test, which runs check.mjs on files of every format made
# from MODEL without swept's writers, intact and broken (self_test.mjs).
# Surfaces other than OBJ are also written as OBJ, the reference their
# bounding box is compared with.
#
# run_model.sh runs all formats of one model in one node process (what
# ctest runs, a test per format reading its result); this runs one, for a
# case of its own or by hand. Without node, or without the pinned packages
# in tests/interop/node_modules (npm ci), the test is skipped (exit 77),
# unless SWEPT_REQUIRE_INTEROP=1 (scripts/test.sh sets it) makes that a
# failure (prerequisites.sh). A model with no named surface has nothing to
# write: skipped too.
set -uo pipefail

if (($# < 3)); then
  echo "usage: $0 SWEPT MODEL FORMAT [--up y|z] [--drawn-up y|z] [--scale S] [--unit U]" >&2
  exit 2
fi
swept=$1 model=$2 spec=$3
# --up, --drawn-up, --scale and --unit go to swept build and tell check.mjs what to expect.
options=("${@:4}")
here="$(cd "$(dirname "$0")" && pwd)"

# shellcheck source=prerequisites.sh
. "$here/prerequisites.sh"

if [ "$spec" = self-test ]; then
  exec node "$here/self_test.mjs" "$swept" "$model"
fi

format=${spec%-ascii}
ascii=()
[ "$format" != "$spec" ] && ascii=(--ascii)

tmp="$(mktemp -d "${TMPDIR:-/tmp}/swept-interop.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

if [ "$model" = demo ]; then
  written="$tmp/swept-demo.$format"
  format_option=()
  [ "$format" != obj ] && format_option=(--format "$format")
  command=("$swept" demo -o "$tmp" --no-png "${format_option[@]}" "${ascii[@]}")
else
  written="$tmp/model.$format"
  command=("$swept" build "$model" -o "$written" "${ascii[@]}" "${options[@]}")
fi
echo "interop: ${command[*]}"
if ! "${command[@]}" > "$tmp/printed.txt" 2> "$tmp/errors.txt"; then
  if [ "$model" != demo ] && "$swept" check "$model" > "$tmp/check.txt" 2>&1 && ! grep -q ' triangles, ' "$tmp/check.txt"; then
    echo "interop: skipped: $(basename "$model") has no named surface to write"
    exit 77
  fi
  cat "$tmp/printed.txt" "$tmp/errors.txt"
  echo "interop: swept failed to write $spec (exit status above)" >&2
  exit 1
fi
cat "$tmp/printed.txt"
if [ ! -f "$written" ]; then
  echo "interop: swept wrote no $written (it wrote: $(ls "$tmp"))" >&2
  exit 1
fi

reference=()
if [ "$format" != obj ] && [ "$model" != demo ]; then
  "$swept" build -q "$model" -o "$tmp/reference.obj" || exit 1
  reference=(--reference "$tmp/reference.obj")
fi
node "$here/check.mjs" "$format" "$written" --summary "$tmp/printed.txt" "${ascii[@]}" "${reference[@]}" "${options[@]}"
