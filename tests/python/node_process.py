"""The flexdyn node as a child process for the DDS tests (test_ros_*.py,
test_fastdds_*.py, ...): that we are in the private network namespace,
start and stop the node."""

from __future__ import annotations

import os
import signal
import subprocess
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# The binary the DDS tests start: FLEXDYN_BIN (e.g. target/release/flexdyn,
# already built) or the dev build.
BIN = Path(os.environ.get("FLEXDYN_BIN", REPO / "target" / "debug" / "flexdyn"))
SCENES = REPO / "config" / "scenes"
# The nodes' working directory: a scene's relative `record.mcap` lands here.
WORK = Path(tempfile.mkdtemp(prefix="flexdyn-node-"))
NOT_ISOLATED = (
    "DDS tests run only inside a private network namespace, so that no packet leaves "
    "the machine: bash launch_scripts/netns.sh .venv/bin/python -m pytest ... "
    "(tests/run_all.sh and launch_scripts/run_ros_tests.sh do)"
)


def isolated() -> bool:
    """Only `lo` exists: we are in a private network namespace (/proc/net/dev
    is per namespace; /sys/class/net is not remounted by `unshare -n`)."""
    lines = Path("/proc/net/dev").read_text().splitlines()[2:]
    return [line.split(":")[0].strip() for line in lines] == ["lo"]


def require_isolated() -> None:
    """Fail the calling test (never skip it) outside the network namespace,
    before it opens a DDS socket."""
    if not isolated():
        pytest.fail(NOT_ISOLATED, pytrace=False)


def udp_ports(pid: int) -> set[int]:
    """The local ports of the UDP sockets process `pid` holds (its socket
    inodes in /proc/PID/fd matched against /proc/net/udp)."""
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    ports = set()
    for line in Path("/proc/net/udp").read_text().splitlines()[1:]:
        fields = line.split()
        if fields[9] in inodes:
            ports.add(int(fields[1].split(":")[1], 16))
    return ports


def wait_for_user_port(proc: subprocess.Popen, timeout: float = 30.0) -> int:
    """Wait until the node `proc` has bound its unicast user-traffic port
    (7411 + 2 × participant id in domain 0, next to its discovery port
    7410 + 2 × id) and return it, so that a participant started next cannot
    choose the same port."""
    import time

    end = time.monotonic() + timeout
    while time.monotonic() < end:
        ports = udp_ports(proc.pid)
        for p in sorted(ports):
            if p >= 7411 and (p - 7411) % 2 == 0 and p - 1 in ports:
                return p
        time.sleep(0.01)
    raise AssertionError(f"the node bound no user-traffic port in {timeout} s")


def start(*args: str, env: dict | None = None) -> subprocess.Popen:
    """`flexdyn run --quiet ARGS` with the Cyclone request mapping (unless
    `env` sets another RMW_IMPLEMENTATION), in a temporary working directory."""
    full_env = {**os.environ, "RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp", **(env or {})}
    return subprocess.Popen(
        [str(BIN), "run", "--quiet", *args],
        cwd=WORK,
        env=full_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def stop(proc: subprocess.Popen, sig: int = signal.SIGINT, timeout: float = 10.0) -> int:
    """Signal the node (unless it ended) and return its exit code."""
    if proc.poll() is None:
        proc.send_signal(sig)
    try:
        return proc.wait(timeout)
    finally:
        if proc.poll() is None:
            proc.kill()
