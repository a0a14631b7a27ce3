# Sourced by run_case.sh and run_model.sh with $here set to this folder:
# returns (exit 77, a skip) unless node and the packages package.json pins
# are there; with SWEPT_REQUIRE_INTEROP=1 (scripts/test.sh sets it) their
# absence is a failure instead (exit 1).

unavailable() {
  if [ "${SWEPT_REQUIRE_INTEROP:-0}" = 1 ]; then
    echo "interop: $1, and SWEPT_REQUIRE_INTEROP=1 asks for these tests: run scripts/setup.sh" >&2
    exit 1
  fi
  echo "interop: skipped: $1 (scripts/setup.sh installs it)"
  exit 77
}
command -v node > /dev/null || unavailable "node is not installed"
[ -d "$here/node_modules" ] || unavailable "tests/interop/node_modules is missing (npm ci installs it)"
# Every package at the version package.json pins (an install from an older
# lock file would check with other loaders). Read with sed, not node: this
# runs for every test. Packages indent with blanks or tabs (@xmldom/xmldom).
stale=""
while read -r name version; do
  found="$(sed -n 's/^[[:space:]]*"version":[[:space:]]*"\([^"]*\)",*[[:space:]]*$/\1/p' "$here/node_modules/$name/package.json" 2> /dev/null | head -n 1)"
  [ "$found" = "$version" ] || stale+=" ${name} ${found:-missing}, not ${version};"
done < <(sed -n '/"dependencies": {/,/}/s/^ *"\([^"]*\)": "\([^"]*\)",*$/\1 \2/p' "$here/package.json")
[ -z "$stale" ] || unavailable "tests/interop/node_modules holds other versions than package.json pins:$stale"
