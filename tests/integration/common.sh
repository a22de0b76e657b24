# Shared by the integration tests: a temp dir, JSON field access, and a
# relative comparison. Sourced; $1 of the test is build/bin, $2 the source tree.
set -euo pipefail
bin=$1; src=$2
if [ "$(id -u)" != 0 ]; then echo "skipped: needs root for a private network namespace"; exit 77; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
# same FILE_A FILE_B KEY...: every KEY equal to 1e-6 relative.
same() {
  python3 - "$@" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
bad = [k for k in sys.argv[3:] if abs(a[k] - b[k]) > 1e-6 * max(abs(a[k]), abs(b[k]), 1e-300)]
for k in sys.argv[3:]:
    print(f"  {k}: {a[k]!r} vs {b[k]!r}")
sys.exit(1 if bad else 0)
PY
}
