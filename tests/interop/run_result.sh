#!/usr/bin/env bash
# Reports one model's result in one format, as run_model.sh recorded it
# (its log, and its exit status: 0 passed, 77 skipped, else failed).
#
#   run_result.sh RESULTS FORMAT
set -uo pipefail

if (($# != 2)); then
  echo "usage: $0 RESULTS FORMAT" >&2
  exit 2
fi
log="$1/$2.log"
status="$1/$2.status"
if [ ! -f "$status" ]; then
  # Skipped for want of node or the packages, as the run was.
  here="$(cd "$(dirname "$0")" && pwd)"
  # shellcheck source=prerequisites.sh
  . "$here/prerequisites.sh"

  echo "interop: no result for $2 in $1: the model's Interop.*.run test recorded none (see its output)" >&2
  exit 1
fi
cat "$log"
exit "$(cat "$status")"
