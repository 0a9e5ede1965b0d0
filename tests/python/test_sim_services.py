"""The simulator services in the shape of simulation_interfaces (issue 14.3,
docs/interface.md §4 "Simulator services") against a Cyclone DDS peer.

Runs inside the private network namespace (launch_scripts/netns.sh); the
request and response types are written here in the Cyclone request mapping
(client_guid and sequence_number first, filled in by Peer.call_service),
with the standard type names.
"""

import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import int64, sequence, uint8, uint16, uint64

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "launch_scripts"))
from flexdyn_cyclone import Peer  # noqa: E402
from node_process import SCENES, start, stop  # noqa: E402

NEEDS_NETNS = True  # conftest: fail outside the private network namespace

PKG = "simulation_interfaces"
STOPPED, PLAYING, PAUSED = 0, 1, 2
OK = 1


def _t(name: str, kind: str) -> str:
    return f"{PKG}::{kind}::dds_::{name}_"


@dataclass
class SimulationState(IdlStruct, typename=_t("SimulationState", "msg")):
    state: uint8 = 0


@dataclass
class Result(IdlStruct, typename=_t("Result", "msg")):
    result: uint8 = 0
    error_message: str = ""


@dataclass
class SimulatorFeatures(IdlStruct, typename=_t("SimulatorFeatures", "msg")):
    features: sequence[uint16] = field(default_factory=list)
    spawn_formats: sequence[str] = field(default_factory=list)
    custom_info: str = ""


@dataclass
class GetSimulatorFeatures_Request(IdlStruct, typename=_t("GetSimulatorFeatures_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
class GetSimulatorFeatures_Response(IdlStruct, typename=_t("GetSimulatorFeatures_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    features: SimulatorFeatures = field(default_factory=SimulatorFeatures)


@dataclass
class GetSimulationState_Request(IdlStruct, typename=_t("GetSimulationState_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
class GetSimulationState_Response(IdlStruct, typename=_t("GetSimulationState_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    state: SimulationState = field(default_factory=SimulationState)
    result: Result = field(default_factory=Result)


@dataclass
class SetSimulationState_Request(IdlStruct, typename=_t("SetSimulationState_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    state: SimulationState = field(default_factory=SimulationState)


@dataclass
class SetSimulationState_Response(IdlStruct, typename=_t("SetSimulationState_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    result: Result = field(default_factory=Result)


@dataclass
class ResetSimulation_Request(IdlStruct, typename=_t("ResetSimulation_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    scope: uint8 = 0


@dataclass
class ResetSimulation_Response(IdlStruct, typename=_t("ResetSimulation_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    result: Result = field(default_factory=Result)


@dataclass
class StepSimulation_Request(IdlStruct, typename=_t("StepSimulation_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    steps: uint64 = 1


@dataclass
class StepSimulation_Response(IdlStruct, typename=_t("StepSimulation_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    result: Result = field(default_factory=Result)


def set_state(peer: Peer, state: int):
    return peer.call_service("set_simulation_state",
                             SetSimulationState_Request(state=SimulationState(state=state)),
                             SetSimulationState_Response)


def get_state(peer: Peer) -> int:
    r = peer.call_service("get_simulation_state", GetSimulationState_Request(),
                          GetSimulationState_Response)
    assert r is not None and r.result.result == OK
    return r.state.state


def step(peer: Peer, steps: int):
    return peer.call_service("step_simulation", StepSimulation_Request(steps=steps),
                             StepSimulation_Response, timeout=30.0)


def test_step_simulation_takes_exactly_the_steps_asked():
    peer = Peer()
    node = start(str(SCENES / "command_pendulum.yaml"))
    try:
        assert peer.wait_for("status", 20) is not None
        f = peer.call_service("get_simulator_features", GetSimulatorFeatures_Request(),
                              GetSimulatorFeatures_Response)
        assert f is not None and {20, 24, 25, 26, 31, 32} <= set(f.features.features)
        assert get_state(peer) == PLAYING
        # Playing: stepping is refused (RESULT_OPERATION_FAILED).
        r = step(peer, 5)
        assert r is not None and r.result.result == 4, r
        # Stopped = reset and paused: a status at t = 0 with 0 steps.
        assert set_state(peer, STOPPED).result.result == OK
        s = peer.wait_for("status", 10, lambda s: s.header.stamp.to_sec() == 0.0)
        assert s is not None and s.steps == 0
        assert get_state(peer) == STOPPED
        assert set_state(peer, STOPPED).result.result == 101  # already there
        time.sleep(0.3)
        peer.take("status")
        # 100 steps of 0.1 ms: the status due at t = 0.01 s says 100, and
        # nothing further runs.
        r = step(peer, 100)
        assert r is not None and r.result.result == OK, r
        s = peer.wait_for("status", 10, lambda s: s.steps >= 100)
        assert s is not None and s.steps == 100 and s.header.stamp.to_sec() == 0.01, s
        time.sleep(0.5)
        assert all(x.steps <= 100 for x in peer.take("status"))
        assert get_state(peer) == PAUSED
        r = step(peer, 100)
        assert r is not None and r.result.result == OK, r
        s = peer.wait_for("status", 10, lambda s: s.steps >= 200)
        assert s is not None and s.steps == 200, s
        assert set_state(peer, PLAYING).result.result == OK
        assert peer.wait_for("status", 10, lambda s: s.steps > 1000) is not None
    finally:
        code = stop(node)
        err = node.stderr.read()
    assert code == 130, err


def test_reset_then_run_reproduces_the_first_run_bit_for_bit():
    peer = Peer()
    peer.reader("joint_states", depth=1000)
    node = start(str(SCENES / "command_pendulum.yaml"))
    try:
        assert peer.wait_for("joint_states", 20) is not None
        first = peer.collect(["joint_states"], 1.0)["joint_states"]
        r = peer.call_service("reset_simulation", ResetSimulation_Request(scope=0),
                              ResetSimulation_Response)
        assert r is not None and r.result.result == OK, r
        bad = peer.call_service("reset_simulation", ResetSimulation_Request(scope=1),
                                ResetSimulation_Response)
        assert bad is not None and bad.result.result == 0  # time alone: unsupported
        again = peer.collect(["joint_states"], 1.5)["joint_states"]
    finally:
        code = stop(node)
        err = node.stderr.read()
    assert code == 130, err

    def by_stamp(samples):
        return {(s.header.stamp.sec, s.header.stamp.nanosec):
                (tuple(s.position), tuple(s.velocity), tuple(s.effort)) for _, s in samples}

    a, b = by_stamp(first), by_stamp(again)
    common = sorted(set(a) & set(b))
    assert len(common) > 30, (len(a), len(b))
    # The pendulum moves (released horizontal under gravity) ...
    assert a[common[-1]][0] != a[common[0]][0]
    # ... and the run after the reset is the same run, bit for bit.
    assert all(a[k] == b[k] for k in common), [k for k in common if a[k] != b[k]][:3]
