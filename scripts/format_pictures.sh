#!/usr/bin/env bash
# Pictures of swept's mesh files as the programs users open them with show
# them, for the formats page: examples/screw.swp (two surfaces, y-up) and
# examples/vase-and-knot.swp (an open surface and a closed tube), built
# with ./build/swept, imported by Blender (glTF and STL) and loaded by
# three.js in headless Chromium.
#
#   scripts/format_pictures.sh [OUTDIR]        (default: docs/formats/)
#
# Writes into OUTDIR (PNG, 960x720, each under about 300 KB):
#   blender-glb.png       screw.glb imported into Blender (glTF importer)
#   blender-stl.png       screw.stl (swept's default for STL, --up z) in Blender
#   blender-stl-up-y.png  screw.stl built with --up y: the y-up model as drawn,
#                         lying on its side in Blender's z-up world
#   threejs-glb.png       screw.glb in three.js (GLTFLoader, WebGLRenderer)
#   threejs-glb-vase-and-knot.png  vase-and-knot.glb in three.js
# and prints, per picture, the objects, triangle counts, materials and
# bounds the program reports.
#
# Needs ./build/swept (cmake --build build --target swept; or set SWEPT).
# Installs what is missing, with apt-get (as root) and npm:
#   blender   Debian 12's 3.4.1: ~166 MB download, ~625 MB on disk
#   chromium  ~122 MB download, ~400 MB on disk (optipng with it: < 1 MB)
#   three and playwright-core, pinned in scripts/format_pictures/package-lock.json:
#             ~41 MB, installed with npm ci into the temporary folder
#             (npm keeps its usual cache in ~/.npm)
# Installing takes a few minutes; the run itself about a minute on 2 cores
# (Blender's Workbench on Mesa's software GL, falling back to Cycles on the
# CPU; three.js on SwiftShader's software WebGL in Chromium).
#
# Writes nothing outside OUTDIR but a temporary folder, removed at the end
# (the programs' HOME, caches and profiles are pointed into it), besides
# what apt-get and npm's cache install. Re-runnable: the pictures are
# replaced. Stops at the first failing step, saying which.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
helpers="$here/format_pictures"
swept="${SWEPT:-$root/build/swept}"
started=$SECONDS

step() { printf '\n== %s\n' "$*"; }
die() {
    printf 'format_pictures.sh: %s\n' "$*" >&2
    exit 1
}

case "${1:-}" in
-h | --help)
    sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'
    exit 0
    ;;
esac
[[ $# -le 1 ]] || die "usage: scripts/format_pictures.sh [OUTDIR]"
outdir="${1:-$root/docs/formats}"

[[ -x "$swept" ]] || die "no swept at $swept: build it first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target swept), or set SWEPT"
for model in screw vase-and-knot; do
    [[ -f "$root/examples/$model.swp" ]] || die "examples/$model.swp is missing"
done

# What is missing, from Debian.
packages=()
command -v blender >/dev/null || packages+=(blender)
[[ -n "${CHROMIUM:-}" ]] || [[ -x /usr/lib/chromium/chromium ]] || command -v chromium >/dev/null || packages+=(chromium)
command -v optipng >/dev/null || packages+=(optipng)
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
if ((${#packages[@]})); then
    step "installing ${packages[*]} (apt-get)"
    [[ $(id -u) -eq 0 ]] || die "needs ${packages[*]}: run as root, or install them: sudo apt-get install --no-install-recommends ${packages[*]}"
    apt-get update -qq || die "apt-get update failed"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null ||
        die "apt-get install ${packages[*]} failed"
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/format-pictures.XXXXXX")" || die "cannot make a temporary folder"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/home" "$work/tmp" "$work/models" "$work/png" "$work/three"
# Blender, Chromium and node keep their settings, caches and profiles here.
render_env=(env HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_CACHE_HOME="$work/home/.cache"
    TMPDIR="$work/tmp")

step "three and playwright-core (npm ci, pinned)"
cp "$helpers/package.json" "$helpers/package-lock.json" "$helpers/threejs_render.mjs" "$helpers/threejs_page.html" "$work/three/"
(cd "$work/three" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) || die "npm ci in a copy of scripts/format_pictures failed"

step "building the models with $("$swept" --version 2>/dev/null | head -n1)"
build() { # MODEL OUT [OPTIONS...]
    local model="$1" out="$2"
    shift 2
    "$swept" build -q "$root/examples/$model.swp" -o "$work/models/$out" "$@" || die "swept build examples/$model.swp -o $out $* failed"
    printf '  %-24s %8d bytes\n' "$out" "$(stat -c %s "$work/models/$out")"
}
build screw screw.glb
build screw screw.stl
build screw screw-up-y.stl --up y
build vase-and-knot vase-and-knot.glb

blender_picture() { # IN OUT: Workbench, or Cycles where Workbench gets no OpenGL context
    step "Blender: $1 -> $2"
    local engine
    for engine in workbench cycles; do
        rm -f "$work/png/$2"
        if "${render_env[@]}" blender -b --factory-startup --python-exit-code 1 \
            --python "$helpers/blender_render.py" -- "$work/models/$1" "$work/png/$2" "$engine" \
            >"$work/blender.log" 2>&1 && [[ -s "$work/png/$2" ]]; then
            grep -E '^(blender_render\.py:|  )' "$work/blender.log" | grep -v '^blender_render.py: wrote' || true
            return 0
        fi
        tail -n 30 "$work/blender.log" >&2
        printf 'format_pictures.sh: Blender with %s could not render %s\n' "$engine" "$1" >&2
    done
    die "Blender could not render $1"
}
threejs_picture() { # IN OUT
    step "three.js: $1 -> $2"
    "${render_env[@]}" node "$work/three/threejs_render.mjs" "$work/models/$1" "$work/png/$2" ||
        die "three.js in Chromium could not render $1"
    [[ -s "$work/png/$2" ]] || die "three.js wrote no $2"
}
blender_picture screw.glb blender-glb.png
blender_picture screw.stl blender-stl.png
blender_picture screw-up-y.stl blender-stl-up-y.png
threejs_picture screw.glb threejs-glb.png
threejs_picture vase-and-knot.glb threejs-glb-vase-and-knot.png

step "optimising the PNGs into $outdir"
mkdir -p "$outdir" || die "cannot make $outdir"
for png in "$work"/png/*.png; do
    optipng -quiet -o2 -strip all "$png" || die "optipng failed on $(basename "$png")"
    cp "$png" "$outdir/" || die "cannot write $outdir/$(basename "$png")"
    size=$(stat -c %s "$png")
    printf '  %-32s %7d bytes%s\n' "$(basename "$png")" "$size" "$( ((size <= 300000)) || echo '  (over 300 KB)')"
done
printf '\nformat_pictures.sh: done in %d s\n' $((SECONDS - started))
