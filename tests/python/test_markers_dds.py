"""issue 14.4: a peer subscribing to `markers` with reliable QoS (RViz's and
Foxglove's default) receives the marker array with each flexible link's
centre line and tube mesh (TRIANGLE_LIST), the same messages the recording
holds for the same simulated times (docs/interface.md §4).

Runs inside the private network namespace (launch_scripts/netns.sh)."""

import math
import sys
import time
from pathlib import Path

from conftest import decoded

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "launch_scripts"))
from flexdyn_cyclone import MarkerArray, Peer  # noqa: E402
from node_process import SCENES, start, stop  # noqa: E402

NEEDS_NETNS = True  # conftest: fail outside the private network namespace

TRIANGLE_LIST, LINE_STRIP = 11, 4


def _stamp_ns(header) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def test_reliable_peer_receives_the_tubes_the_recording_holds(tmp_path):
    peer = Peer()
    peer.reader("markers", MarkerArray)
    mcap = tmp_path / "arm.mcap"
    node = start(str(SCENES / "two_link_arm.yaml"), "--duration", "0", "--mcap", str(mcap))
    got = []
    try:
        assert peer.wait_for("markers", 20) is not None
        deadline = time.monotonic() + 30
        while len(got) < 20 and time.monotonic() < deadline:
            got.extend(s for _, s in peer.collect(["markers"], 0.2)["markers"])
    finally:
        code = stop(node)
        err = node.stderr.read()
    assert code == 130, err
    assert len(got) >= 20, len(got)

    for array in got:
        kinds = [(m.ns, m.id, m.type, m.header.frame_id) for m in array.markers]
        assert kinds == [
            ("flexdyn/beams", 0, LINE_STRIP, "upper_arm"),
            ("flexdyn/beams", 1, LINE_STRIP, "forearm"),
            ("flexdyn/tubes", 0, TRIANGLE_LIST, "upper_arm"),
            ("flexdyn/tubes", 1, TRIANGLE_LIST, "forearm"),
        ], kinds
        for line, tube in zip(array.markers[:2], array.markers[2:]):
            assert tube.frame_locked and (tube.scale.x, tube.scale.y, tube.scale.z) == (1, 1, 1)
            # Rectangle sections: four corners around each node, 2·4 triangles
            # per element and 2 per end cap, one colour per point.
            nodes = len(line.points)
            assert len(tube.points) == 3 * (8 * (nodes - 1) + 4)
            assert len(tube.colors) == len(tube.points)
            # Every vertex is a corner of the 0.02 × 0.01 m section around
            # one of the published node positions.
            corner = math.hypot(0.01, 0.005)
            for v in tube.points:
                d = min(math.dist((v.x, v.y, v.z), (p.x, p.y, p.z)) for p in line.points)
                assert abs(d - corner) < 1e-12, d
            assert all(c.g == 0.0 and abs(c.r + c.b - 1.0) < 1e-6 for c in tube.colors)

    # The recording holds the same arrays at the same simulated times.
    recorded = {
        _stamp_ns(m.markers[0].header): m for topic, _, m in decoded(mcap) if topic == "/markers"
    }
    matched = 0
    for array in got:
        rec = recorded.get(_stamp_ns(array.markers[0].header))
        if rec is None:
            continue
        matched += 1
        for live, kept in zip(array.markers, rec.markers):
            assert (live.ns, live.id, live.type) == (kept.ns, kept.id, kept.type)
            assert [(p.x, p.y, p.z) for p in live.points] == [(p.x, p.y, p.z) for p in kept.points]
            assert [(c.r, c.g, c.b, c.a) for c in live.colors] == [
                (c.r, c.g, c.b, c.a) for c in kept.colors
            ]
    # A recorder that falls behind drops frames (counted on `status`), so
    # not every received array need be in the file; most are.
    assert matched >= len(got) // 2, (matched, len(got))
