"""`colcon build` of the repository as the ROS 2 package flexdyn, with the
messages switched off (their dependencies std_msgs, geometry_msgs and
rosidl_default_generators are not in Debian), into a temporary workspace:
the install tree has what `ros2 run` and `ros2 launch` look for, and the
installed binary runs an installed scene named by its package:// path in
the environment `source install/setup.bash` gives.

cargo builds the binary in the dev profile into the repository's target/
(the CMake cache variables FLEXDYN_CARGO_PROFILE / FLEXDYN_CARGO_TARGET_DIR),
so the test reuses the build the other tests made instead of a second
release build of every dependency. Tools: colcon, python3-colcon-ros,
python3-colcon-cmake, python3-colcon-bash, ament-cmake (Debian;
tests/run_all.sh installs them).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def install(tmp_path_factory) -> Path:
    """The install space of a fresh colcon workspace (isolated layout)."""
    colcon = shutil.which("colcon")
    assert colcon, "colcon not found: apt-get install colcon python3-colcon-ros ament-cmake"
    ws = tmp_path_factory.mktemp("ws")
    cmd = [
        colcon, "--log-base", str(ws / "log"), "build",
        "--base-paths", str(REPO),
        "--build-base", str(ws / "build"),
        "--install-base", str(ws / "install"),
        "--event-handlers", "console_direct+",
        "--cmake-args",
        "-DFLEXDYN_BUILD_MESSAGES=OFF",
        "-DFLEXDYN_CARGO_PROFILE=dev",
        f"-DFLEXDYN_CARGO_TARGET_DIR={REPO / 'target'}",
        # ament's CMake runs Python helpers from Debian's python3-ament-package:
        # the system interpreter, not whichever python3 comes first on PATH.
        "-DPython3_EXECUTABLE=/usr/bin/python3",
    ]
    proc = subprocess.run(cmd, cwd=ws, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    return ws / "install"


def test_packages_found_is_flexdyn_alone(install):
    """colcon sees the repository as one package (tests/fastdds has a
    CMakeLists.txt too, and must not become a second one)."""
    packages = sorted(p.name for p in install.iterdir() if p.is_dir())
    assert packages == ["flexdyn"], packages


def test_install_tree(install):
    prefix = install / "flexdyn"
    expected = [
        "lib/flexdyn/flexdyn",
        "lib/flexdyn/check_node.py",
        "lib/flexdyn/set_realtime_factor.py",
        "lib/flexdyn/watch_residuals.py",
        "lib/flexdyn/foxglove_layout.py",
        "lib/flexdyn/flexdyn_peer.py",
        "lib/flexdyn/flexdyn_cyclone.py",
        "lib/flexdyn/flexdyn_rclpy.py",
        "lib/flexdyn/flexdyn_params.py",
        "share/flexdyn/package.xml",
        "share/flexdyn/launch/flexdyn.launch.py",
        "share/flexdyn/launch/flexdyn_viz.launch.py",
        "share/flexdyn/launch/flexdyn_ros2_control.launch.py",
        "share/flexdyn/config/ros2_control/two_link_arm.ros2_control.xacro",
        "share/flexdyn/config/ros2_control/controllers.yaml",
        "share/flexdyn/config/scenes/flexible_pendulum.yaml",
        "share/flexdyn/config/robots/flexible_pendulum.urdf",
        "share/flexdyn/config/cyclonedds_localhost.xml",
        "share/flexdyn/config/fastdds_localhost.xml",
        "share/flexdyn/config/foxglove_layout.json",
        "share/ament_index/resource_index/packages/flexdyn",
    ]
    missing = [p for p in expected if not (prefix / p).is_file()]
    assert not missing, missing
    for exe in ["lib/flexdyn/flexdyn", "lib/flexdyn/check_node.py", "lib/flexdyn/set_realtime_factor.py"]:
        assert os.access(prefix / exe, os.X_OK), exe
    scenes = sorted(p.name for p in (REPO / "config" / "scenes").glob("*.yaml"))
    installed = sorted(p.name for p in (prefix / "share/flexdyn/config/scenes").glob("*.yaml"))
    assert installed == scenes
    assert (prefix / "share/flexdyn/package.xml").read_bytes() == (REPO / "package.xml").read_bytes()


def test_installed_binary_runs_a_package_scene(install, tmp_path):
    """As a user would after `source install/setup.bash`: the package://
    scene resolves through AMENT_PREFIX_PATH, its robot through the
    installed config/, and the run writes only where it is told."""
    summary = tmp_path / "summary.json"
    script = (
        f"source {install / 'setup.bash'} && "
        f"exec {install / 'flexdyn/lib/flexdyn/flexdyn'} run "
        "package://flexdyn/config/scenes/flexible_pendulum.yaml --no-ros --quiet "
        f"--duration 0.05 --set record.mcap=null --summary {summary}"
    )
    env = {k: v for k, v in os.environ.items() if k != "AMENT_PREFIX_PATH"}
    proc = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    s = json.loads(summary.read_text())
    assert s["time"] == pytest.approx(0.05, abs=1e-9)
    assert list(s["flexible_links"]) == ["beam"], s["flexible_links"].keys()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_an_uninstalled_package_path_names_the_package(install, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "AMENT_PREFIX_PATH"}
    proc = subprocess.run(
        [str(install / "flexdyn/lib/flexdyn/flexdyn"), "check", "package://flexdyn/config/scenes/x.yaml"],
        cwd=tmp_path, env=env, capture_output=True, text=True)
    assert proc.returncode == 1
    assert "package `flexdyn` not found" in proc.stderr and "AMENT_PREFIX_PATH" in proc.stderr
