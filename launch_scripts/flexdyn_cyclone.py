"""The Cyclone DDS branch of flexdyn_peer: a ROS 2 peer of the flexdyn node
without ROS (`pip install cyclonedds`), with IDL types under their ROS 2 DDS
names (`pkg::msg::dds_::Name_`, topics `rt/<name>`). Keep Cyclone on loopback
as the node is: `CYCLONEDDS_URI=file://<repo>/config/cyclonedds_localhost.xml`
(set here by default when unset).

Services use the Cyclone request mapping (start the node with
RMW_IMPLEMENTATION=rmw_cyclonedds_cpp); the parameter services are in
flexdyn_params.py. Messages come back as objects with the ROS field names.
"""


import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

_HERE = Path(__file__).resolve().parent
# In the repository: <repo>/launch_scripts; installed: <prefix>/lib/flexdyn
# beside <prefix>/share/flexdyn/config.
for _config in (_HERE.parent / "config", _HERE.parent.parent / "share" / "flexdyn" / "config"):
    if (_config / "cyclonedds_localhost.xml").is_file():
        os.environ.setdefault("CYCLONEDDS_URI", f"file://{_config / 'cyclonedds_localhost.xml'}")
        break

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float32, float64, int32, int64, sequence, uint8, uint32, uint64
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration


def _t(pkg: str, name: str, kind: str = "msg") -> str:
    return f"{pkg}::{kind}::dds_::{name}_"


@dataclass
class Time(IdlStruct, typename=_t("builtin_interfaces", "Time")):
    sec: int32 = 0
    nanosec: uint32 = 0

    def to_sec(self) -> float:
        return self.sec + 1e-9 * self.nanosec


@dataclass
class Header(IdlStruct, typename=_t("std_msgs", "Header")):
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
class Clock(IdlStruct, typename=_t("rosgraph_msgs", "Clock")):
    clock: Time = field(default_factory=Time)


@dataclass
class String(IdlStruct, typename=_t("std_msgs", "String")):
    data: str = ""


@dataclass
class JointState(IdlStruct, typename=_t("sensor_msgs", "JointState")):
    header: Header = field(default_factory=Header)
    name: sequence[str] = field(default_factory=list)
    position: sequence[float64] = field(default_factory=list)
    velocity: sequence[float64] = field(default_factory=list)
    effort: sequence[float64] = field(default_factory=list)


@dataclass
class Point(IdlStruct, typename=_t("geometry_msgs", "Point")):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
class Vector3(IdlStruct, typename=_t("geometry_msgs", "Vector3")):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
class Quaternion(IdlStruct, typename=_t("geometry_msgs", "Quaternion")):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0
    w: float64 = 1.0


@dataclass
class Transform(IdlStruct, typename=_t("geometry_msgs", "Transform")):
    translation: Vector3 = field(default_factory=Vector3)
    rotation: Quaternion = field(default_factory=Quaternion)


@dataclass
class TransformStamped(IdlStruct, typename=_t("geometry_msgs", "TransformStamped")):
    header: Header = field(default_factory=Header)
    child_frame_id: str = ""
    transform: Transform = field(default_factory=Transform)


@dataclass
class TFMessage(IdlStruct, typename=_t("tf2_msgs", "TFMessage")):
    transforms: sequence[TransformStamped] = field(default_factory=list)


# visualization_msgs/MarkerArray (the `markers` topic) and what it holds.
@dataclass
class Pose(IdlStruct, typename=_t("geometry_msgs", "Pose")):
    position: Point = field(default_factory=Point)
    orientation: Quaternion = field(default_factory=Quaternion)


@dataclass
class ColorRGBA(IdlStruct, typename=_t("std_msgs", "ColorRGBA")):
    r: float32 = 0.0
    g: float32 = 0.0
    b: float32 = 0.0
    a: float32 = 0.0


@dataclass
class Duration(IdlStruct, typename=_t("builtin_interfaces", "Duration")):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
class CompressedImage(IdlStruct, typename=_t("sensor_msgs", "CompressedImage")):
    header: Header = field(default_factory=Header)
    format: str = ""
    data: sequence[uint8] = field(default_factory=list)


@dataclass
class UVCoordinate(IdlStruct, typename=_t("visualization_msgs", "UVCoordinate")):
    u: float32 = 0.0
    v: float32 = 0.0


@dataclass
class MeshFile(IdlStruct, typename=_t("visualization_msgs", "MeshFile")):
    filename: str = ""
    data: sequence[uint8] = field(default_factory=list)


@dataclass
class Marker(IdlStruct, typename=_t("visualization_msgs", "Marker")):
    header: Header = field(default_factory=Header)
    ns: str = ""
    id: int32 = 0
    type: int32 = 0
    action: int32 = 0
    pose: Pose = field(default_factory=Pose)
    scale: Vector3 = field(default_factory=Vector3)
    color: ColorRGBA = field(default_factory=ColorRGBA)
    lifetime: Duration = field(default_factory=Duration)
    frame_locked: bool = False
    points: sequence[Point] = field(default_factory=list)
    colors: sequence[ColorRGBA] = field(default_factory=list)
    texture_resource: str = ""
    texture: CompressedImage = field(default_factory=CompressedImage)
    uv_coordinates: sequence[UVCoordinate] = field(default_factory=list)
    text: str = ""
    mesh_resource: str = ""
    mesh_file: MeshFile = field(default_factory=MeshFile)
    mesh_use_embedded_materials: bool = False


@dataclass
class MarkerArray(IdlStruct, typename=_t("visualization_msgs", "MarkerArray")):
    markers: sequence[Marker] = field(default_factory=list)


@dataclass
class Deformation(IdlStruct, typename=_t("flexdyn", "Deformation")):
    link: str = ""
    reference: str = ""
    natural_frequencies: sequence[float64] = field(default_factory=list)
    modal_coordinates: sequence[float64] = field(default_factory=list)
    modal_velocities: sequence[float64] = field(default_factory=list)
    node_positions: sequence[Point] = field(default_factory=list)
    tip_displacement: Vector3 = field(default_factory=Vector3)
    strain_energy: float64 = 0.0


@dataclass
class Deformations(IdlStruct, typename=_t("flexdyn", "Deformations")):
    header: Header = field(default_factory=Header)
    links: sequence[Deformation] = field(default_factory=list)


@dataclass
class ConstraintResiduals(IdlStruct, typename=_t("flexdyn", "ConstraintResiduals")):
    header: Header = field(default_factory=Header)
    stabilization: str = ""
    position_norm: float64 = 0.0
    velocity_norm: float64 = 0.0
    names: sequence[str] = field(default_factory=list)
    position: sequence[float64] = field(default_factory=list)
    velocity: sequence[float64] = field(default_factory=list)
    projection_iterations: uint32 = 0


@dataclass
class SimulationStatus(IdlStruct, typename=_t("flexdyn", "SimulationStatus")):
    header: Header = field(default_factory=Header)
    integrator: str = ""
    step_size: float64 = 0.0
    steps: uint64 = 0
    realtime_factor: float64 = 0.0
    step_wall_time: float64 = 0.0
    deadline_misses: uint64 = 0
    kinetic_energy: float64 = 0.0
    potential_energy: float64 = 0.0
    elastic_energy: float64 = 0.0
    state: str = ""
    worst_lateness: float64 = 0.0
    dropped_messages: uint64 = 0


@dataclass
class KeyValue(IdlStruct, typename=_t("diagnostic_msgs", "KeyValue")):
    key: str = ""
    value: str = ""


@dataclass
class DiagnosticStatus(IdlStruct, typename=_t("diagnostic_msgs", "DiagnosticStatus")):
    level: uint8 = 0
    name: str = ""
    message: str = ""
    hardware_id: str = ""
    values: sequence[KeyValue] = field(default_factory=list)


@dataclass
class DiagnosticArray(IdlStruct, typename=_t("diagnostic_msgs", "DiagnosticArray")):
    header: Header = field(default_factory=Header)
    status: sequence[DiagnosticStatus] = field(default_factory=list)


# Services, in the Cyclone RMW mapping (the node uses it when
# RMW_IMPLEMENTATION=rmw_cyclonedds_cpp): every request and reply starts
# with the client's GUID prefix and a sequence number.
@dataclass
class SetBool_Request(IdlStruct, typename=_t("std_srvs", "SetBool_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    data: bool = False


@dataclass
class Trigger_Request(IdlStruct, typename=_t("std_srvs", "Trigger_Request", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    structure_needs_at_least_one_member: uint8 = 0


@dataclass
class SetBool_Response(IdlStruct, typename=_t("std_srvs", "SetBool_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    success: bool = False
    message: str = ""


@dataclass
class Trigger_Response(IdlStruct, typename=_t("std_srvs", "Trigger_Response", "srv")):
    client_guid: uint64 = 0
    sequence_number: int64 = 0
    success: bool = False
    message: str = ""


TYPES = {
    "/clock": Clock,
    "joint_states": JointState,
    "joint_commands": JointState,
    "/tf": TFMessage,
    "/tf_static": TFMessage,
    "robot_description": String,
    "deformations": Deformations,
    "constraint_residuals": ConstraintResiduals,
    "status": SimulationStatus,
    "/diagnostics": DiagnosticArray,
}
LATCHED = {"/tf_static", "robot_description"}
DEPTH = {"/clock": 1, "/tf_static": 1, "robot_description": 1}


def _qos(topic: str, depth: Optional[int] = None) -> Qos:
    durability = (
        Policy.Durability.TransientLocal if topic in LATCHED else Policy.Durability.Volatile
    )
    return Qos(
        Policy.Reliability.Reliable(duration(seconds=1)),
        durability,
        Policy.History.KeepLast(depth or DEPTH.get(topic, 10)),
    )


class Peer:
    """One DDS participant that talks to a flexdyn node in `namespace`."""

    def __init__(self, namespace: str = "", node_name: str = "flexdyn", domain: Optional[int] = None):
        self.namespace = namespace.strip("/")
        self.node_name = node_name
        domain = int(os.environ.get("ROS_DOMAIN_ID", "0")) if domain is None else domain
        self.dp = DomainParticipant(domain)
        self._readers: dict[str, DataReader] = {}
        self._types: dict[str, type] = dict(TYPES)
        self._writers: dict[str, DataWriter] = {}
        self._seq = 0
        self._guid = (os.getpid() << 16) | 0x5EE

    def _dds_name(self, topic: str, prefix: str = "rt") -> str:
        if topic.startswith("/"):
            return f"{prefix}{topic}"
        ns = f"/{self.namespace}" if self.namespace else ""
        return f"{prefix}{ns}/{topic}"

    def reader(self, topic: str, msg_type: Optional[type] = None,
               depth: Optional[int] = None) -> "DataReader":
        """A reader for `topic` (created on first use, with the node's QoS);
        `msg_type` for a topic this module does not know; `depth` keeps more
        samples than the node's history, for a reader that polls less often
        than messages arrive."""
        if msg_type is not None:
            self._types[topic] = msg_type
        if topic not in self._readers:
            tp = Topic(self.dp, self._dds_name(topic), self._types[topic], qos=_qos(topic))
            self._readers[topic] = DataReader(self.dp, tp, qos=_qos(topic, depth))
        return self._readers[topic]

    def take(self, topic: str) -> list:
        """Every sample received on `topic` since the last call (without the
        invalid samples Cyclone delivers when a writer goes away)."""
        return [s for s in self.reader(topic).take(N=1000) if isinstance(s, self._types[topic])]

    def collect(self, topics: list[str], seconds: float) -> dict[str, list[tuple[float, object]]]:
        """(receive wall time, sample) per topic for `seconds`."""
        out: dict[str, list] = {t: [] for t in topics}
        for t in topics:
            self.reader(t)
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            for t in topics:
                now = time.monotonic()
                out[t].extend((now, s) for s in self.take(t))
            time.sleep(0.002)
        return out

    def wait_for(
        self, topic: str, timeout: float = 10.0, predicate: Callable[[object], bool] = lambda _: True
    ):
        """The first sample on `topic` that satisfies `predicate`, or None after `timeout` s."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for s in self.take(topic):
                if predicate(s):
                    return s
            time.sleep(0.005)
        return None

    def send_efforts(self, efforts: dict[str, float]) -> None:
        """Publish one joint_commands message (name + effort)."""
        names = list(efforts)
        self.send_commands(names, effort=[float(efforts[n]) for n in names])

    def send_commands(self, names: list[str], position: Optional[list[float]] = None,
                      velocity: Optional[list[float]] = None, effort: Optional[list[float]] = None,
                      stamp: float = 0.0) -> None:
        """Publish one joint_commands message with the fields given (absent
        ones empty), as topic_based_ros2_control's TopicBasedSystem::write
        does: every joint by name, one array per command interface, the
        header stamped `stamp` s."""
        topic = "joint_commands"
        if topic not in self._writers:
            tp = Topic(self.dp, self._dds_name(topic), JointState, qos=_qos(topic))
            self._writers[topic] = DataWriter(self.dp, tp, qos=_qos(topic))
        sec = int(stamp // 1)
        header = Header(stamp=Time(sec=sec, nanosec=int(round((stamp - sec) * 1e9))))
        self._writers[topic].write(JointState(header=header, name=list(names),
                                              position=list(position or []),
                                              velocity=list(velocity or []),
                                              effort=list(effort or [])))

    def call(self, service: str, data: Optional[bool] = None, timeout: float = 10.0):
        """Call the node's `pause` (data = True/False), `step` or `reset`
        service; the response (success, message), or None after `timeout` s."""
        if data is None:
            return self.request(service, Trigger_Request, Trigger_Response, timeout)
        return self.request(service, SetBool_Request, SetBool_Response, timeout, data=data)

    def request(self, service: str, req_t: type, resp_t: type, timeout: float = 10.0, **fields):
        """`call_service` with a `req_t` request of `fields`."""
        return self.call_service(service, req_t(**fields), resp_t, timeout)

    def call_service(self, name: str, request, response_type: type, timeout: float = 10.0):
        """Call the node's service `name` (relative to `~/`) with `request`,
        an IDL request in the Cyclone mapping (client_guid and
        sequence_number first, filled in here); the `response_type` reply
        to it, or None after `timeout` s."""
        ns = f"/{self.namespace}" if self.namespace else ""
        base = f"{ns}/{self.node_name}/{name}"
        key = f"srv:{base}"
        if key not in self._writers:
            q = Qos(Policy.Reliability.Reliable(duration(seconds=1)), Policy.History.KeepLast(10))
            tp = Topic(self.dp, f"rq{base}Request", type(request), qos=q)
            self._writers[key] = DataWriter(self.dp, tp, qos=q)
            tp = Topic(self.dp, f"rr{base}Reply", response_type, qos=q)
            self._readers[key] = DataReader(self.dp, tp, qos=q)
            time.sleep(1.0)  # let the endpoints match before the first request
        self._seq += 1
        request.client_guid, request.sequence_number = self._guid, self._seq
        self._writers[key].write(request)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for r in self._readers[key].take(N=100):
                if r.sequence_number == self._seq:
                    return r
            time.sleep(0.005)
        return None

    def get_parameters(self, names: list[str], timeout: float = 10.0):
        """The node's values of `names` (None for an undeclared one), or
        None when it does not answer within `timeout` s."""
        from flexdyn_params import Parameters

        return Parameters(self, timeout).get(names)

    def set_parameters(self, values: dict, timeout: float = 10.0):
        """Set each parameter of `values`; (successful, reason) per
        parameter in order, or None when the node does not answer."""
        from flexdyn_params import Parameters

        return Parameters(self, timeout).set(values)

    def close(self) -> None:
        """Leave the domain (the participant's readers and writers with it)."""
        self._readers.clear()
        self._writers.clear()
        self.dp = None
