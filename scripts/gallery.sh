#!/usr/bin/env bash
# Renders the README's pictures (docs/images/*.png) with `swept render`,
# headless, into docs/images/ or the folder given. The test suite runs it
# into a fresh folder and compares what it makes with the committed
# pictures (DocGallery.*, a golden-image tolerance), so after a deliberate
# change to the renderer or to these models, run it again and commit the
# pictures:
#   ./scripts/gallery.sh                      # with build/swept, into docs/images/
#   SWEPT=path/to/swept ./scripts/gallery.sh OUT
# Every picture is 480x360 (a few tens of KiB) and uses only the models in
# examples/, so a fresh clone makes the same pictures.
set -euo pipefail
cd "$(dirname "$0")/.."
swept="${SWEPT:-build/swept}"
out="${1:-docs/images}"
mkdir -p "$out"
size=480x360

render() {  # NAME MODEL [OPTIONS...]
  local name="$1" model="$2"
  shift 2
  "$swept" render "$model" -o "$out/$name.png" --size "$size" --quiet "$@"
}

render demo examples/demo.swp
render vase examples/vase.swp
render knot examples/knot.swp --view 0,15
render curve-kinds examples/curve-kinds.swp
render de-casteljau examples/de-casteljau.swp --view 0,0 --show curves,controls
render teapot examples/teapot.swp --up z
render ribbon examples/ribbon.swp
render screw examples/screw.swp --show surfaces,grid,axes,shadow
render bottle examples/bottle.swp --up z --show surfaces,grid,axes,shadow
render washer examples/washer.swp --view 30,35
render nameplate examples/nameplate.swp --up z --view 20,40
render coin examples/coin.swp --up z --view 20,40
render cookie-cutter examples/cookie-cutter.swp --up z --view 30,35
render glyph examples/glyph.swp
