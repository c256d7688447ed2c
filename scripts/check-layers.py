#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fail when an include points up a layer (docs/ARCHITECTURE.md).

The library's layers, lowest first: util and math, model, analysis, sim, control, study, io, bridge. A file of
include/tiltrotor/LAYER/ or src/LAYER/ may include "tiltrotor/OTHER/..." only for OTHER at its own
level or below. apps/, python/, bench/, tests/ and examples/ sit above every layer and may include
any. Usage: scripts/check-layers.py [SOURCE_DIR]; prints each offending line, exits 1 if any.
"""
import re
import sys
from pathlib import Path

LEVEL = {"util": 0, "math": 0, "model": 1, "analysis": 2, "sim": 3, "control": 4, "study": 5, "io": 6,
         "bridge": 7}
INCLUDE = re.compile(r'^\s*#\s*include\s+"tiltrotor/([a-z_]+)/')


def layer_of(path, root):
    parts = path.relative_to(root).parts
    if parts[:2] == ("include", "tiltrotor") and len(parts) > 3:
        return parts[2]
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    return None


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    bad, checked = [], 0
    for path in sorted(list((root / "include" / "tiltrotor").rglob("*")) + list((root / "src").rglob("*"))):
        if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
            continue
        layer = layer_of(path, root)
        if layer is None:
            continue
        if layer not in LEVEL:
            bad.append(f"{path.relative_to(root)}: layer '{layer}' is not in the table of scripts/check-layers.py")
            continue
        checked += 1
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = m.group(1)
            if target not in LEVEL:
                bad.append(f"{path.relative_to(root)}:{n}: includes unknown layer '{target}': {line.strip()}")
            elif LEVEL[target] > LEVEL[layer]:
                bad.append(f"{path.relative_to(root)}:{n}: {layer} (level {LEVEL[layer]}) includes {target} "
                           f"(level {LEVEL[target]}), a layer above it: {line.strip()}")
    for b in bad:
        print(b)
    print(f"check-layers: {checked} files, {len(bad)} upward include(s)")
    return 1 if bad or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
