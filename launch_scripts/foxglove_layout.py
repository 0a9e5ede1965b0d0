#!/usr/bin/env python3
"""config/foxglove_layout.json for a node in a namespace.

Foxglove layouts name topics absolutely (`/markers`, `/joint_states`), and
the layout ships for a node without a namespace. A node started with
`ros.namespace: robot1` (or `namespace:=robot1`) publishes its relative
topics under `/robot1/` while `/clock`, `/tf`, `/tf_static` and
`/diagnostics` stay global (docs/interface.md §4); this writes the layout
with every relative topic moved under the namespace:

    python3 launch_scripts/foxglove_layout.py robot1 -o robot1_layout.json

then Layouts → Import from file in Foxglove.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

_HERE = Path(__file__).resolve().parent
# In the repository: <repo>/launch_scripts; installed: <prefix>/lib/flexdyn
# beside <prefix>/share/flexdyn/config.
LAYOUT = next(
    (c / "foxglove_layout.json" for c in (_HERE.parent / "config",
                                          _HERE.parent.parent / "share" / "flexdyn" / "config")
     if (c / "foxglove_layout.json").is_file()),
    _HERE.parent / "config" / "foxglove_layout.json",
)
# Topics the node publishes under their absolute names (docs/interface.md §4).
GLOBAL = {"/clock", "/tf", "/tf_static", "/diagnostics"}


def topic_in(namespace: str, topic: str) -> str:
    """`topic` (absolute, as the layout names it) as the node in `namespace` publishes it."""
    ns = namespace.strip("/")
    if not ns or topic in GLOBAL:
        return topic
    return f"/{ns}{topic}"


def _path_in(namespace: str, path: str) -> str:
    """A message path `/topic.field[0]...` with its topic moved."""
    m = re.match(r"(/[^.\[]+)(.*)", path, re.S)
    return topic_in(namespace, m.group(1)) + m.group(2)


def for_namespace(layout: dict, namespace: str) -> dict:
    """A copy of `layout` with the topics of every panel moved under `namespace`."""
    out = json.loads(json.dumps(layout))
    for panel in out["configById"].values():
        for p in panel.get("paths", []):
            p["value"] = _path_in(namespace, p["value"])
        if "topicPath" in panel:
            panel["topicPath"] = _path_in(namespace, panel["topicPath"])
        if "topics" in panel:
            panel["topics"] = {topic_in(namespace, t): v for t, v in panel["topics"].items()}
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("namespace", help="the node's namespace, e.g. robot1")
    parser.add_argument("-o", "--output", type=Path, help="write here (default: stdout)")
    parser.add_argument("--layout", type=Path, default=LAYOUT, help="layout to start from")
    args = parser.parse_args()
    text = json.dumps(for_namespace(json.loads(args.layout.read_text()), args.namespace), indent=2)
    if args.output:
        args.output.write_text(text + "\n")
    else:
        sys.stdout.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
