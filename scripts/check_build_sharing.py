#!/usr/bin/env python3
"""Lists the dependencies that two of scripts/test-all.sh's builds would compile with different
features.

scripts/test-all.sh runs clippy over the workspace, builds it (libraries, binaries, examples,
tests: dev-dependencies included), and then maturin builds `isoswarm-py` alone, all in the `ci`
profile so that they can share what they compile. Cargo resolves a dependency's features
from the packages a build selects, so a package enabled with other features in the second
build compiles again, and so does every crate above it (nalgebra, rapier2d, isoswarm-core...).
workspace_hack/Cargo.toml pins the union; this script says what it misses. Features resolve
separately for the target and for the host (build scripts and proc-macros), so each package is
compared on each side. Exits 1 when something differs. Needs only cargo and the Python standard
library.
"""

import re
import subprocess
import sys

LINE = re.compile(r"^((?:[│ ]   |[├└]── )*)(.*)$")


def units(*args):
    """{(package, "host"|"target"): set of feature strings} of one `cargo tree` resolve."""
    run = subprocess.run(
        ["cargo", "tree", "--locked", "-f", "{p}|{f}", *args], capture_output=True, text=True
    )
    if run.returncode != 0:
        sys.exit(f"check_build_sharing: `cargo tree {' '.join(args)}` failed:\n{run.stderr}")
    out = run.stdout
    found = {}
    host_at = {}  # depth -> whether the entry on the current path at that depth is host-side
    kind_at = {}  # depth -> dependency kind of the entries at that depth under their parent
    for line in out.splitlines():
        prefix, rest = LINE.match(line).groups()
        depth = len(prefix) // 4
        if not rest:
            continue
        if rest.startswith("["):
            # "[build-dependencies]" heads the children (one level down) of the entry above.
            kind_at[depth + 1] = rest
            continue
        kind_at.pop(depth + 1, None)
        pkg, _, feats = rest.partition("|")
        proc_macro = pkg.endswith(" (proc-macro)")
        pkg = pkg.removesuffix(" (proc-macro)")
        host = (
            host_at.get(depth - 1, False)
            or kind_at.get(depth) == "[build-dependencies]"
            or proc_macro
        )
        host_at[depth] = host
        if "(/" in pkg:  # a workspace member: compiled per build anyway
            continue
        side = "host" if host else "target"
        found.setdefault((pkg, side), set()).add(feats.removesuffix(" (*)"))
    return found


def main():
    # The three resolves of scripts/test-all.sh: the workspace's build and tests, clippy and
    # rustdoc over every member, and maturin's build of the Python package.
    builds = {
        "the workspace build": units(
            "--workspace", "--exclude", "isoswarm-py", "-e", "normal,build,dev"
        ),
        "clippy": units(
            "--workspace", "-F", "isoswarm-py/extension-module", "-e", "normal,build,dev"
        ),
        "the Python build": units(
            "-p", "isoswarm-py", "-F", "isoswarm-py/extension-module", "-e", "normal,build"
        ),
    }
    names = list(builds)
    bad = 0
    shared_total = set()
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            shared = builds[a].keys() & builds[b].keys()
            shared_total |= shared
            for key in sorted(shared):
                if builds[a][key] != builds[b][key]:
                    (pkg, side) = key
                    print(f"{pkg} ({side}): {a} {sorted(builds[a][key])}, "
                          f"{b} {sorted(builds[b][key])}")
                    bad += 1
    if bad:
        print("check_build_sharing: add these features to workspace_hack/Cargo.toml", file=sys.stderr)
        return 1
    print(f"check_build_sharing: {', '.join(names)} agree on the features of all "
          f"{len(shared_total)} dependencies they share")
    return 0


if __name__ == "__main__":
    sys.exit(main())
