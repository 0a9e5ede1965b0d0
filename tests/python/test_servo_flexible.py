"""issue 14.2: a minimum-jerk move streamed over DDS to a stiff position
servo carrying one flexible steel strip (tests/data/servo_strip.urdf),
checked from the MCAP recording against the physics (docs/ros.md
"Tracking a trajectory"), and the same move on the flexible two-link arm in
topic_based_ros2_control's topic layout (an example, recorded).

The Cyclone peer plays topic_based_ros2_control's TopicBasedSystem: one
sensor_msgs/JointState per controller period on `joint_commands` with
every joint by name and a `position` array only (the joints' one command
interface). It paces itself by the simulated time it reads from
`joint_states` (stamps in simulated time, 100 Hz), as a controller_manager
with use_sim_time does, so the test does not depend on the wall clock.

Runs inside the private network namespace (launch_scripts/netns.sh).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "launch_scripts"))
from flexdyn_cyclone import Peer  # noqa: E402
from node_process import SCENES, start, stop  # noqa: E402

NEEDS_NETNS = True  # conftest: fail outside the private network namespace

DATA = REPO / "tests" / "data"
PERIOD = 0.01       # s, the controller's (command) period: 100 Hz
MOVE = 1.0          # s, 0 -> 1 rad
HOLD = 4.5          # s of holding 1 rad after the move
SETTLE = 0.5        # s after the move before the vibration is measured
RTF = 0.1           # the node's real-time factor
LATENCY = 0.01      # s of simulated time allowed from a joint_states sample to its command's arrival

# The strip (servo_strip.urdf): EI = E h b^3 / 12, rho A, L, the rigid
# inertia about the joint I = m L^2 / 3 and the clamped-mode damping ratio.
E, RHO, L, B, H = 2.1e11, 7850.0, 0.5, 0.0075, 0.02
EI = E * H * B**3 / 12.0
RHO_A = RHO * B * H
INERTIA = RHO_A * L**3 / 3.0
ZETA = 0.01
# Euler-Bernoulli cantilever: f1 = (1.8751^2 / 2 pi) sqrt(EI / (rho A L^4)).
F1 = 1.875104068711961**2 / (2.0 * math.pi) * math.sqrt(EI / (RHO_A * L**4))
# The servo: critically damped for the rigid inertia at 20 x omega_1.
OMEGA_S = 20.0 * 2.0 * math.pi * F1
KP, KD = INERTIA * OMEGA_S**2, 2.0 * INERTIA * OMEGA_S


def min_jerk(t: float) -> float:
    """theta(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = t / MOVE, clamped."""
    tau = min(max(t / MOVE, 0.0), 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


# theta' peaks at tau = 1/2: 15/8 rad/s.
RATE_MAX = 15.0 / 8.0 / MOVE


def stream_move(peer: Peer, node, joints: list[str], t_start: float, t_end: float) -> None:
    """Send theta(k PERIOD) for each joint when the simulated time read
    from joint_states reaches t_start + k PERIOD, until t_end."""
    sent = -1
    t = 0.0
    while t < t_end:
        assert node.poll() is None, node.stderr.read()
        samples = peer.take("joint_states")
        if not samples:
            peer.wait_for("joint_states", 0.002)  # nothing yet: poll again
            continue
        t = samples[-1].header.stamp.to_sec()
        k = math.floor((t - t_start) / PERIOD + 1e-9)
        if k > sent and k >= 0:
            sent = k
            q = min_jerk(k * PERIOD)
            peer.send_commands(joints, position=[q] * len(joints), stamp=t)


def recorded(path: Path, topic: str) -> list:
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [(m.publish_time * 1e-9, msg)
                for _, c, m, msg in reader.iter_decoded_messages(log_time_order=True)
                if c.topic == "/" + topic.lstrip("/")]


def run_move(tmp_path: Path, scene: Path, joints: list[str], *sets: str,
             hold: float = HOLD) -> tuple[Path, float]:
    mcap = tmp_path / "move.mcap"
    peer = Peer()
    peer.reader("joint_states", depth=100)
    node = start(str(scene), "--mcap", str(mcap), *sets)
    try:
        first = peer.wait_for("joint_states", 30)
        assert first is not None, "no joint_states"
        t_start = round(first.header.stamp.to_sec() + 0.2, 2)
        stream_move(peer, node, joints, t_start, t_start + MOVE + hold)
    finally:
        code = stop(node)
        err = node.stderr.read()
    assert code == 130, err
    return mcap, t_start


def zero_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times of the upward zero crossings of y, by linear interpolation."""
    i = np.nonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def peaks(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and values of the maxima of y (parabola through 3 samples)."""
    i = np.nonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]) & (y[1:-1] > 0.0))[0] + 1
    a, b, c = y[i - 1], y[i], y[i + 1]
    d = 0.5 * (a - c) / (a - 2.0 * b + c)
    dt = t[1] - t[0]
    return t[i] + d * dt, b - 0.25 * (a - c) * d


def test_min_jerk_move_tracks_and_rings_at_the_cantilever_frequency(tmp_path):
    """The joint follows the min-jerk move within the bound of docs/ros.md;
    after it, the strip's tip rings at the Euler-Bernoulli cantilever f1
    (within 1 %) and decays with the logarithmic decrement of its damping
    ratio.

    Tracking bound. The peer sends theta(k T) (T = 10 ms) once the node's
    joint_states show simulated time t_start + k T; it reaches the servo a
    latency l later (l = wall latency x realtime factor 0.1; 10 ms of
    simulated time allows 100 ms of wall time). So the setpoint is a
    staircase behind theta(t - t_start) by at most theta'_max (T + l), and
    the servo, which gets no velocity (v_ref = 0), adds the lag of
    I q'' + kd q' + kp q = kp r for a ramp, (kd / kp) theta' = 2 theta' /
    omega_s. Bound: theta'_max (T + l + 2 / omega_s) = 1.875 (0.02 + 6.4e-4)
    = 0.0387 rad. (The strip's root moment over kp, I theta''_max / kp
    ~ 6e-7 rad, is far below.) Held at 1 rad, the servo error is the root
    bending moment of the ringing strip over kp: M0 = EI w''(0) =
    EI lambda^2 w_tip for the first cantilever mode (phi''(0) / phi(L) =
    lambda^2, lambda = 1.8751 / L), so |q - 1| <= EI lambda^2 max|w_tip| / kp
    (10 % margin for the round-off of the fit-free bound).

    Frequency. The servo is a root spring of stiffness kp (and a damper kd)
    instead of a clamp. Rayleigh's quotient with the root compliance 1/kp
    in series (the cantilever mode's root moment M0 = EI phi''(0) =
    2 EI lambda^2 for the mode normalised to int phi^2 = L) gives
    d(omega^2)/omega^2 = -M0^2 / (kp int EI phi''^2) = -4 EI / (kp L):
    d f / f = -2 EI / (kp L) = -1.2e-3 here. The damped frequency is lower
    by 1 - sqrt(1 - zeta^2) = 5e-5. Both are inside the 1 %; the test takes
    f1 with the servo shift as the reference and asserts 1 %.
    Resolution: a plain FFT of the 4 s window resolves 0.25 Hz, 1 % of f1,
    not enough; instead the upward zero crossings (~ 100 periods), each
    placed by linear interpolation between 1 kHz samples (a sinusoid has
    y'' = 0 at its zero crossings, so the error is of third order,
    < (omega dt)^3 dt / 12 = 3e-7 s, 1e-5 of a period), and a linear fit of
    their times over 100 periods: far finer than 1 %.

    Decay. Modal damping -2 zeta omega p' on the clamped mode gives the
    logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2) between
    successive peaks. The servo damper kd at the root adds the energy it
    dissipates per cycle, pi kd omega theta0^2 with theta0 = M0 / kp,
    over 4 pi times the strain energy: zeta_servo = 2 kd omega EI / (kp^2 L)
    = 1.2e-4, +1.2 % of zeta. The decrement is a fit of log(peak) against
    time over ~ 100 peaks of a single mode (the strip keeps one). Tolerance
    3 % (the servo's +1.2 % and the fit).

    rk4 at h = 1e-5 s (servo_strip.yaml): the servo's damper on the joint
    sees the inertia I_eff left to the rigid rotation once the clamped mode
    takes its share (2.9 % of I), a real root near -kd / I_eff = -2.1e5 1/s,
    so rk4 needs h < 1.3e-5 s (`flexdyn check`, src/dynamics/frequency.rs).
    (generalized_alpha at 1e-4 s fails its Newton iteration on this servo.)
    h omega_1 = 1.6e-3: rk4's period and amplitude errors are ~ (h omega)^4.
    """
    mcap, t_start = run_move(
        tmp_path, DATA / "servo_strip.yaml", ["hub"],
        "--set", f"drives.hub={{command: {{mode: position, kp: {KP!r}, kd: {KD!r}}}}}",
        "--set", "record.rate=1000.0", "--set", f"ros.realtime_factor={RTF}")
    js = recorded(mcap, "joint_states")
    assert js, "nothing recorded"
    # Tracking, from the recording.
    bound = RATE_MAX * (PERIOD + LATENCY + 2.0 / OMEGA_S)
    errors = [(t, msg.position[0] - min_jerk(t - t_start)) for t, msg in js
              if t_start <= t <= t_start + MOVE + HOLD]
    worst_t, worst = max(errors, key=lambda e: abs(e[1]))
    print(f"tracking: worst |q - theta| = {abs(worst):.4e} rad at t = {worst_t:.3f} s "
          f"(bound {bound:.4e} rad)")
    assert abs(worst) <= bound, (worst_t, worst)
    # The tip's in-plane deflection after the move.
    d = [(t, msg.links[0].tip_displacement.y) for t, msg in recorded(mcap, "deformations")
         if t >= t_start + MOVE + SETTLE]
    t = np.array([p[0] for p in d])
    y = np.array([p[1] for p in d])
    held = [abs(msg.position[0] - 1.0) for t, msg in js if t >= t_start + MOVE + SETTLE]
    root = EI * (1.875104068711961 / L) ** 2 * np.max(np.abs(y)) / KP
    print(f"held: |q - 1| <= {max(held):.3e} rad, root moment / kp {root:.3e} rad")
    assert held and max(held) <= 1.1 * root, (max(held), root)
    assert len(t) > 3000 and np.all(np.diff(t) > 0)
    assert np.max(np.abs(y)) > 1e-8, "the strip does not ring"
    zc = zero_crossings(t, y)
    period = np.polyfit(np.arange(len(zc)), zc, 1)[0]
    f_servo = F1 * (1.0 - 2.0 * EI / (KP * L))
    print(f"tip: {1.0 / period:.4f} Hz over {len(zc)} periods; cantilever f1 {F1:.4f} Hz, "
          f"with the servo {f_servo:.4f} Hz; amplitude {np.max(np.abs(y)):.3e} m")
    assert abs(1.0 / period - f_servo) <= 0.01 * f_servo
    tp, yp = peaks(t, y)
    slope = np.polyfit(tp, np.log(yp), 1)[0]   # -zeta omega
    delta = -slope * period
    expected = 2.0 * math.pi * ZETA / math.sqrt(1.0 - ZETA**2)
    print(f"log decrement {delta:.5f} over {len(tp)} peaks, 2 pi zeta / sqrt(1 - zeta^2) {expected:.5f}")
    assert abs(delta - expected) <= 0.03 * expected


def test_min_jerk_on_the_two_link_arm_through_the_ros2_control_layout(tmp_path):
    """Example, not a reference: the same move on both joints of the
    flexible two-link arm under position servos, the commands in
    topic_based_ros2_control's layout (config/ros2_control/), runs and is
    recorded with the arm following."""
    mcap, t_start = run_move(tmp_path, SCENES / "two_link_arm_servo.yaml", ["shoulder", "elbow"],
                             "--set", f"ros.realtime_factor={RTF}", hold=1.5)
    js = recorded(mcap, "joint_states")
    end = [msg for t, msg in js if t >= t_start + MOVE + 1.0]
    assert end, "the move was not recorded"
    assert list(end[-1].name) == ["shoulder", "elbow"]
    # Settled on the setpoint (omega_n = 50 rad/s: 1 s is 50 time constants).
    assert [round(q, 3) for q in end[-1].position] == [1.0, 1.0], end[-1].position
    assert recorded(mcap, "deformations")
