#!/usr/bin/env bash
# The DDS tests (the ROS node and flexdyn play), as CI runs them: build the
# binary, make sure the Python peer has Cyclone DDS and the MCAP readers, and
# run pytest inside a private network namespace (launch_scripts/netns.sh), so
# DDS traffic never leaves loopback.
#   bash launch_scripts/run_ros_tests.sh [PYTEST ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --bin flexdyn
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -c 'import cyclonedds, pytest, mcap_ros2, numpy, ruamel.yaml' 2>/dev/null \
  || .venv/bin/pip install --quiet -r tests/python/requirements.txt
exec bash launch_scripts/netns.sh .venv/bin/python -m pytest tests/python/test_ros_node.py \
  tests/python/test_fastdds_interop.py tests/python/test_large_samples.py tests/python/test_launch_file.py \
  tests/python/test_ros_params.py tests/python/test_play.py tests/python/test_sim_services.py \
  tests/python/test_servo_flexible.py tests/python/test_ros2_control_config.py "$@"
