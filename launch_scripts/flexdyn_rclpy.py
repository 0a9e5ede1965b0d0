"""The rclpy branch of flexdyn_peer: the same Peer API on a sourced ROS 2
install in which flexdyn's messages are built (`colcon build`, then
`source install/setup.bash`). Any RMW works; the node picks the service
mapping from RMW_IMPLEMENTATION as rclpy does.

One rclpy node, spun by a SingleThreadedExecutor in a background thread;
subscription callbacks queue the messages that `take` hands out.
"""

import os
import threading
import time
from collections import deque
from typing import Callable, Optional

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from diagnostic_msgs.msg import DiagnosticArray
from flexdyn.msg import ConstraintResiduals, Deformations, SimulationStatus
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import GetParameters, SetParameters
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import SetBool, Trigger
from tf2_msgs.msg import TFMessage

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


def _qos(topic: str, depth: Optional[int] = None) -> QoSProfile:
    """The node's QoS for `topic` (docs/interface.md §4)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth or DEPTH.get(topic, 10),
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if topic in LATCHED else DurabilityPolicy.VOLATILE,
    )


def _to_value(v) -> ParameterValue:
    if isinstance(v, bool):
        return ParameterValue(type=ParameterType.PARAMETER_BOOL, bool_value=v)
    if isinstance(v, int):
        return ParameterValue(type=ParameterType.PARAMETER_INTEGER, integer_value=v)
    if isinstance(v, float):
        return ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=v)
    if isinstance(v, str):
        return ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=v)
    raise TypeError(f"no scalar ParameterValue for {v!r}")


def _from_value(v: ParameterValue):
    return {
        ParameterType.PARAMETER_NOT_SET: None,
        ParameterType.PARAMETER_BOOL: v.bool_value,
        ParameterType.PARAMETER_INTEGER: v.integer_value,
        ParameterType.PARAMETER_DOUBLE: v.double_value,
        ParameterType.PARAMETER_STRING: v.string_value,
    }[v.type]


class Peer:
    """One rclpy node that talks to a flexdyn node in `namespace`."""

    def __init__(self, namespace: str = "", node_name: str = "flexdyn", domain: Optional[int] = None):
        self.namespace = namespace.strip("/")
        self.node_name = node_name
        if not rclpy.ok():
            rclpy.init(domain_id=domain)
        self.node = rclpy.create_node(f"flexdyn_peer_{os.getpid()}", namespace="/" + self.namespace)
        self._queues: dict[str, deque] = {}
        self._subscriptions = {}
        self._publishers = {}
        self._clients = {}
        self._executor = SingleThreadedExecutor()
        self._executor.add_node(self.node)
        self._spinner = threading.Thread(target=self._executor.spin, daemon=True)
        self._spinner.start()

    def _service(self, name: str) -> str:
        ns = f"/{self.namespace}" if self.namespace else ""
        return f"{ns}/{self.node_name}/{name}"

    def reader(self, topic: str, msg_type: Optional[type] = None, depth: Optional[int] = None):
        """Subscribe to `topic` (relative names resolve in the namespace)."""
        if topic not in self._subscriptions:
            queue = self._queues.setdefault(topic, deque())
            self._subscriptions[topic] = self.node.create_subscription(
                msg_type or TYPES[topic], topic, queue.append, _qos(topic, depth))
        return self._subscriptions[topic]

    def take(self, topic: str) -> list:
        """Every message received on `topic` since the last call."""
        self.reader(topic)
        queue = self._queues[topic]
        out = []
        while queue:
            out.append(queue.popleft())
        return out

    def collect(self, topics: list[str], seconds: float) -> dict[str, list[tuple[float, object]]]:
        """(receive wall time, message) per topic for `seconds`."""
        out: dict[str, list] = {t: [] for t in topics}
        for t in topics:
            self.reader(t)
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            for t in topics:
                now = time.monotonic()
                out[t].extend((now, m) for m in self.take(t))
            time.sleep(0.002)
        return out

    def wait_for(self, topic: str, timeout: float = 10.0,
                 predicate: Callable[[object], bool] = lambda _: True):
        """The first message on `topic` that satisfies `predicate`, or None after `timeout` s."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for m in self.take(topic):
                if predicate(m):
                    return m
            time.sleep(0.005)
        return None

    def send_efforts(self, efforts: dict[str, float]) -> None:
        """Publish one joint_commands message (name + effort)."""
        names = list(efforts)
        self.send_commands(names, effort=[float(efforts[n]) for n in names])

    def send_commands(self, names: list[str], position: Optional[list[float]] = None,
                      velocity: Optional[list[float]] = None,
                      effort: Optional[list[float]] = None) -> None:
        """Publish one joint_commands message with the fields given (absent
        ones empty), as topic_based_ros2_control's TopicBasedSystem does."""
        topic = "joint_commands"
        if topic not in self._publishers:
            self._publishers[topic] = self.node.create_publisher(JointState, topic, _qos(topic))
        self._publishers[topic].publish(JointState(name=list(names), position=list(position or []),
                                                   velocity=list(velocity or []),
                                                   effort=list(effort or [])))

    def _call(self, srv_type, name: str, request, timeout: float):
        if name not in self._clients:
            self._clients[name] = self.node.create_client(srv_type, self._service(name))
        client = self._clients[name]
        end = time.monotonic() + timeout
        if not client.wait_for_service(timeout_sec=timeout):
            return None
        future = client.call_async(request)
        while not future.done() and time.monotonic() < end:
            time.sleep(0.005)
        return future.result() if future.done() else None

    def call(self, service: str, data: Optional[bool] = None, timeout: float = 10.0):
        """Call `pause` (data = True/False), `step` or `reset`; the response
        (success, message), or None after `timeout` s."""
        if data is None:
            return self._call(Trigger, service, Trigger.Request(), timeout)
        return self._call(SetBool, service, SetBool.Request(data=data), timeout)

    def get_parameters(self, names: list[str], timeout: float = 10.0):
        """The node's values of `names` (None for an undeclared one), or None
        when it does not answer within `timeout` s."""
        r = self._call(GetParameters, "get_parameters", GetParameters.Request(names=list(names)), timeout)
        return None if r is None else [_from_value(v) for v in r.values]

    def set_parameters(self, values: dict, timeout: float = 10.0):
        """Set each parameter of `values`; (successful, reason) per parameter
        in order, or None when the node does not answer."""
        params = [Parameter(name=n, value=_to_value(v)) for n, v in values.items()]
        r = self._call(SetParameters, "set_parameters", SetParameters.Request(parameters=params), timeout)
        return None if r is None else [(x.successful, x.reason) for x in r.results]

    def close(self) -> None:
        """Stop spinning and destroy the node."""
        self._executor.shutdown()
        self._spinner.join()
        self.node.destroy_node()
