"""config/foxglove_layout.json: every panel the layout places has a
configuration, and every topic a panel reads is one that flexdyn records
(so the layout works on a .mcap, a replay or a live node alike)."""

import json
import re

from conftest import ROOT, raw_messages, record

LAYOUT = ROOT / "config" / "foxglove_layout.json"


def leaves(node):
    if isinstance(node, str):
        return [node]
    return leaves(node["first"]) + leaves(node["second"])


def topics_read(config: dict) -> set[str]:
    """The topic of every message path and 3D topic entry in the panel configs."""
    found = set()
    for panel in config.values():
        paths = [p["value"] for p in panel.get("paths", [])]
        if "topicPath" in panel:
            paths.append(panel["topicPath"])
        found |= {re.match(r"(/[^.\[]+)", p).group(1) for p in paths}
        found |= set(panel.get("topics", {}))
    return found


def test_layout_panels_read_recorded_topics(flexdyn, tmp_path):
    layout = json.loads(LAYOUT.read_text())
    config = layout["configById"]
    placed = leaves(layout["layout"])
    assert sorted(placed) == sorted(config)
    assert {p.split("!")[0] for p in placed} == {"3D", "Plot", "RawMessages"}
    mcap, _ = record(flexdyn, tmp_path, "--duration", 0.02)
    recorded = {topic for topic, _, _ in raw_messages(mcap)}
    assert topics_read(config) <= recorded, topics_read(config) - recorded


def test_layout_for_a_namespace_reads_the_namespaced_recording(flexdyn, tmp_path):
    """issue 14.4: the layout works under a namespace too. Foxglove names
    topics absolutely, so launch_scripts/foxglove_layout.py moves every
    relative topic under the namespace; the result reads only topics a run
    in that namespace records, and still shows `markers` (the tubes) in the
    3D panel."""
    import subprocess
    import sys

    out = tmp_path / "robot1_layout.json"
    subprocess.run(
        [sys.executable, str(ROOT / "launch_scripts" / "foxglove_layout.py"), "robot1", "-o", str(out)],
        check=True,
    )
    config = json.loads(out.read_text())["configById"]
    assert config["3D!flexdyn"]["topics"]["/robot1/markers"]["visible"] is True
    mcap, _ = record(flexdyn, tmp_path, "--duration", 0.02, "--set", "ros.namespace=robot1")
    recorded = {topic for topic, _, _ in raw_messages(mcap)}
    assert "/robot1/markers" in recorded and "/markers" not in recorded
    assert topics_read(config) <= recorded, topics_read(config) - recorded
