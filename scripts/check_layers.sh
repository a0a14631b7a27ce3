#!/usr/bin/env bash
# Checks that includes follow the layers of the library, one way:
#
#   math < curve < sampling < frame < surface, mesh < scene, io < view < render < apps
#
# Every header and source under include/swept/<layer>/, src/<layer>/ and apps/
# may include headers of its own layer and of the layers before it, never of
# a layer after it. Siblings: surface may include mesh (generators produce a
# Mesh) but mesh never includes surface (the mesh knows nothing of how it was
# made); scene and io may include each other. A public header (include/)
# never includes a private one (src/), and no file of a layer includes a
# top-level header of include/swept/ (the front door that includes the
# layers), except version.h, which anything may include.
#
# Usage: scripts/check_layers.sh [ROOT]      check the tree at ROOT (default: this checkout)
#        scripts/check_layers.sh --self-test  plant violations in a scratch tree and check they are caught
# Prints file:line for every violation and exits 1 if there is one.
set -uo pipefail

rank() {
  case "$1" in
    math) echo 0 ;;
    curve) echo 1 ;;
    sampling) echo 2 ;;
    frame) echo 3 ;;
    surface | mesh) echo 4 ;;
    scene | io) echo 5 ;;
    view) echo 6 ;;
    render) echo 7 ;;
    apps) echo 8 ;;
    *) echo -1 ;;
  esac
}

# The layer of a file, from its path relative to the root: include/swept/X/...,
# src/X/..., apps/... or python/... (the module, as high as the programs);
# "front" for a top-level header of include/swept/.
layerOfPath() {
  case "$1" in
    include/swept/*/*) local rest="${1#include/swept/}"; echo "${rest%%/*}" ;;
    include/swept/*) echo front ;;
    src/*/*) local rest="${1#src/}"; echo "${rest%%/*}" ;;
    apps/* | python/*) echo apps ;;  # the programs, and the Python module's bindings
    *) echo none ;;
  esac
}

# The layer of an included header named swept/...: its first folder.
layerOfInclude() {
  local rest="${1#swept/}"
  case "$rest" in
    version.h) echo math ;;  # generated, below everything
    */*) echo "${rest%%/*}" ;;
    *) echo front ;;
  esac
}

# Collapses a/b/../c to a/c.
normalize() {
  local IFS=/ part out=()
  for part in $1; do
    case "$part" in
      "" | .) ;;
      ..) [ "${#out[@]}" -gt 0 ] && unset 'out[${#out[@]}-1]' ;;
      *) out+=("$part") ;;
    esac
  done
  echo "${out[*]}"
}

check() {
  local root="$1" failures=0 file from fromRank line text inc to toRank target why
  local includePattern='^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]([^">]+)[">]'
  cd "$root" || return 2
  while IFS= read -r file; do
    from="$(layerOfPath "$file")"
    fromRank="$(rank "$from")"
    [ "$from" = front ] && fromRank=8
    while IFS=: read -r line text; do
      [[ "$text" =~ $includePattern ]] || continue
      inc="${BASH_REMATCH[1]}"
      why=""
      if [[ "$inc" == swept/* ]]; then
        to="$(layerOfInclude "$inc")"
        toRank="$(rank "$to")"
        if [ "$to" = front ] && [ "$from" != front ] && [ "$from" != apps ]; then
          why="layer $from includes the top-level header $inc"
        elif [ "$to" != front ] && [ "$toRank" -lt 0 ]; then
          why="$inc is in no known layer"
        elif [ "$to" != front ] && [ "$toRank" -gt "$fromRank" ]; then
          why="layer $from includes $inc of layer $to, which comes after it"
        elif [ "$from" = mesh ] && [ "$to" = surface ]; then
          why="layer mesh includes $inc of its sibling surface (only surface may include mesh)"
        fi
      elif [[ "$text" == *\"* ]]; then
        # A quoted path relative to the file: a private header beside it.
        target="$(normalize "$(dirname "$file")/$inc")"
        if [ -f "$target" ]; then
          to="$(layerOfPath "$target")"
          if [[ "$file" == include/* && "$target" != include/* ]]; then
            why="public header includes the private header $target"
          elif [ "$to" != none ] && [ "$to" != "$from" ]; then
            why="layer $from includes $target of layer $to by a relative path"
          fi
        fi
      fi
      if [ -n "$why" ]; then
        echo "$file:$line: $why"
        failures=$((failures + 1))
      fi
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]' "$file")
  done < <(find include/swept src apps python -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' -o -name '*.h.in' \) \
             2>/dev/null | LC_ALL=C sort)
  if [ "$failures" -gt 0 ]; then
    echo "check_layers: $failures include(s) against the layer order" >&2
    return 1
  fi
  echo "check_layers: every include follows the layer order"
  return 0
}

selfTest() {
  local scratch status=0 out
  scratch="$(mktemp -d)"
  trap 'rm -rf "$scratch"' RETURN
  mkdir -p "$scratch"/include/swept/{math,curve,mesh,surface,view,render} "$scratch"/src/{curve,surface} "$scratch"/apps
  printf '#pragma once\n#include <vector>\n#include "swept/math/vec.h"\n' >"$scratch/include/swept/curve/ok.h"
  printf '#include "swept/render/renderer.h"\n#include "swept/curve/ok.h"\n' >"$scratch/apps/main.cpp"
  printf '#include "swept/mesh/mesh.h"\n#include "grid.h"\n' >"$scratch/src/surface/revolve.cpp"
  printf '#pragma once\n' >"$scratch/src/surface/grid.h"
  printf '#pragma once\n#include "swept/version.h"\n' >"$scratch/include/swept/math/vec.h"
  if ! out="$(check "$scratch")"; then
    echo "self-test: a clean tree was rejected:" >&2
    echo "$out" >&2
    return 1
  fi
  # One violation of each kind, each on a known line.
  printf '#pragma once\n\n#include "swept/curve/ok.h"\n' >"$scratch/include/swept/math/bad.h"
  printf '#include "swept/surface/revolve.h"\n' >"$scratch/include/swept/mesh/bad.h"
  printf '#pragma once\n#include "swept/render/renderer.h"\n' >"$scratch/include/swept/view/bad.h"
  printf '#pragma once\n#include "../../../src/surface/grid.h"\n' >"$scratch/include/swept/surface/bad.h"
  printf '#include "../surface/grid.h"\n' >"$scratch/src/curve/bad.cpp"
  printf '#include <swept/swept.h>\n' >"$scratch/include/swept/render/bad.h"
  out="$(check "$scratch" 2>/dev/null)" && status=1
  local expected
  for expected in include/swept/math/bad.h:3: include/swept/mesh/bad.h:1: include/swept/view/bad.h:2: \
                  include/swept/surface/bad.h:2: src/curve/bad.cpp:1: include/swept/render/bad.h:1:; do
    if ! grep -q "^$expected" <<<"$out"; then
      echo "self-test: the planted violation at $expected was not reported" >&2
      status=1
    fi
  done
  if [ "$(grep -c . <<<"$out")" -ne 6 ]; then
    echo "self-test: expected exactly the 6 planted violations, got:" >&2
    echo "$out" >&2
    status=1
  fi
  [ "$status" -eq 0 ] && echo "check_layers self-test: every planted violation was caught, the clean tree passed"
  return "$status"
}

if [ "${1:-}" = --self-test ]; then
  selfTest
  exit $?
fi
check "${1:-$(cd "$(dirname "$0")/.." && pwd)}"
