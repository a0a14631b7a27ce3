#!/usr/bin/env bash
# The interoperability tests of one model, all formats in one run (one
# node process: starting node, three.js and manifold-3d costs more than
# checking most models' files). Writes RESULTS/FORMAT.log and
# RESULTS/FORMAT.status, which run_result.sh reports as the test of that
# model and format (ctest: this is the fixture Interop.MODEL.run, each
# Interop.MODEL.FORMAT reads its result).
#
#   run_model.sh SWEPT MODEL RESULTS FORMAT...
#
# MODEL and FORMAT as for run_case.sh. Skipped (77) without node or the
# pinned packages, unless SWEPT_REQUIRE_INTEROP=1 (prerequisites.sh).
set -uo pipefail

if (($# < 4)); then
  echo "usage: $0 SWEPT MODEL RESULTS FORMAT..." >&2
  exit 2
fi
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$3"

# shellcheck source=prerequisites.sh
. "$here/prerequisites.sh"

exec node "$here/run_model.mjs" "$@"
