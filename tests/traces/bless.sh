#!/usr/bin/env bash
# Re-records the golden traces of tests/traces/ on purpose, after a deliberate change of
# behaviour: `tests/traces/bless.sh` (all) or `tests/traces/bless.sh grasp_short` (one).
# Each <name>.toml here is run by the release `isoswarm run`; its trace.mcap becomes
# <name>.mcap and its summary.json, without the wall-clock figures, <name>.summary.json, so
# that the review of a re-recording is the `git diff` of the summaries.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$root"
cargo build --release --locked -q -p isoswarm
bin="${CARGO_TARGET_DIR:-$root/target}/release/isoswarm"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
    for f in "$here"/*.toml; do names+=("$(basename "$f" .toml)"); done
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for n in "${names[@]}"; do
    [ -f "$here/$n.toml" ] || { echo "bless.sh: no scenario $here/$n.toml" >&2; exit 1; }
    "$bin" run "$here/$n.toml" --out "$tmp/$n" > /dev/null
    cp "$tmp/$n/trace.mcap" "$here/$n.mcap"
    python3 - "$tmp/$n/summary.json" "$here/$n.summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("wall_seconds", "real_time_factor", "time"):  # wall clock: differs run to run
    s.pop(k, None)
open(sys.argv[2], "w").write(json.dumps(s, indent=2, sort_keys=True) + "\n")
PY
    "$bin" replay "$here/$n.mcap" > /dev/null
    echo "blessed $n: $(stat -c %s "$here/$n.mcap") bytes"
done
