#!/usr/bin/env python3
"""flexdyn against MuJoCo and Exudyn, per step, on the same scenes, measured
in one run of this script on one machine (not part of CI):

    cargo build --release && python3 benches/peers.py [--repeats 3]

It creates `.venv-peers` with mujoco and exudyn from PyPI on first use.

Scenes (identical physics in each program):
* rigid chains of N = 2 (the double pendulum) and 20 links: 1 kg, 1 m,
  centre of mass at 0.5 m, I = diag(1e-4, 1/12, 1/12) kg m² about it,
  revolute about z, released horizontal under gravity −y; RK4, h = 1e-4 s.
  flexdyn (maximal coordinates + constraints, with and without projection)
  against MuJoCo's RK4 (minimal coordinates). Agreement: joint 1 at t = 1 s.
* the flexible steel pendulum (config/scenes/flexible_pendulum.yaml: 1 m,
  0.02 × 0.02 m, E = 210 GPa, ρ = 7850 kg/m³): flexdyn with 4 clamped modes
  (rk4, h = 1e-4) against Exudyn's 2-D ANCF cable with 16 elements (its
  implicit generalized-α at h = 1e-4: the ANCF axial modes make its RK44
  diverge even at 1e-5 s), with the Newton settings of Exudyn's own
  flexible-pendulum example and with its defaults. Agreement: tip position
  at t = 0.1 s.

* the N-four-bar (IFToMM A02 generalised to N loops, N = 4, 8, 16, 32;
  the models of `flexdyn bench --scaling`, written by it into a temporary
  directory: 2N + 1 bars of 1 kg, 1 m, cranks vertical, B0 at +1 m/s):
  flexdyn rk4 + projection at h = 1e-3 s against MuJoCo's RK4 at 1e-3 s
  with the loops closed by `connect` equalities (same masses); flexdyn's
  cost here is `bench --scaling`'s CPU time per step. Agreement:
  crank angle at 1 s against the exact one-degree-of-freedom reduction
  [(N+1)/3 + N] m L² φ̈ = −[(N+1)/2 + N] m g L cos φ (RK4 at 1e-5 s here).

For the chains the script also prints a work-precision comparison: the
error of the joint angles at 1 s against CPU time per simulated second, for
MuJoCo's RK4 and flexdyn's rk4 over steps 2e-3…1e-4 s and flexdyn's dopri5
over tolerances, and the cheapest of each program at errors 1e-3, 1e-6, 1e-9.

Cost = CPU time (time.process_time for the peers in this process; the
flexdyn summary's wall_time of a --no-ros --no-record run, whose loop is
single-threaded) divided by the steps; best of --repeats runs.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / ".venv-peers"
FLEXDYN = ROOT / "target" / "release" / "flexdyn"
STEP = 1e-4
DURATION = 1.0
# Exudyn at its default Newton tolerances takes ~40 ms a step here: the
# pendulum comparison stops at 0.1 s.
PENDULUM_TIME = 0.1


def ensure_peers():
    """Re-run this script inside .venv-peers, creating it when missing."""
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    python = VENV / "bin" / "python"
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "mujoco", "exudyn", "numpy"],
                       check=True)
    os.execv(str(python), [str(python), __file__, *sys.argv[1:]])


def chain_urdf(n):
    links = ['<link name="world"/>']
    joints = []
    for i in range(n):
        links.append(f"""<link name="link{i + 1}"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
<inertia ixx="1e-4" ixy="0" ixz="0" iyy="{1 / 12}" iyz="0" izz="{1 / 12}"/></inertial></link>""")
        parent = "world" if i == 0 else f"link{i}"
        x = 0.0 if i == 0 else 1.0
        joints.append(f"""<joint name="j{i + 1}" type="continuous"><parent link="{parent}"/>
<child link="link{i + 1}"/><origin xyz="{x} 0 0"/><axis xyz="0 0 1"/></joint>""")
    return f'<?xml version="1.0"?><robot name="chain{n}">{"".join(links + joints)}</robot>'


def chain_mjcf(n):
    body = ""
    for i in reversed(range(n)):
        pos = "0 0 0" if i == 0 else "1 0 0"
        body = (f'<body name="link{i + 1}" pos="{pos}"><joint type="hinge" axis="0 0 1"/>'
                f'<inertial pos="0.5 0 0" mass="1" diaginertia="1e-4 {1 / 12} {1 / 12}"/>'
                f"{body}</body>")
    return (f'<mujoco><option timestep="{STEP}" integrator="RK4" gravity="0 -9.81 0">'
            f'<flag contact="disable"/></option><worldbody>{body}</worldbody></mujoco>')


LOOP_STEP = 1e-3
LOOP_SIZES = (4, 8, 16, 32)


def n_four_bar_mjcf(n, h):
    """The N-four-bar in MJCF: crank i hinged to the ground at (i, 0, 0),
    coupler i hinged to the tip of crank i-1, `connect` from the tip of
    coupler i to the tip of crank i (the loop closure)."""
    inertial = f'<inertial pos="0.5 0 0" mass="1" diaginertia="1e-4 {1 / 12} {1 / 12}"/>'
    cranks = {}
    for i in range(n + 1):
        coupler = ""
        if i < n:
            coupler = (f'<body name="coupler{i + 1}" pos="1 0 0" euler="0 0 -90">'
                       f'<joint name="coupler{i + 1}" type="hinge" axis="0 0 1"/>{inertial}</body>')
        cranks[i] = (f'<body name="crank{i}" pos="{i} 0 0" euler="0 0 90">'
                     f'<joint name="crank{i}" type="hinge" axis="0 0 1"/>{inertial}{coupler}</body>')
    connects = "".join(f'<connect body1="coupler{i}" body2="crank{i}" anchor="1 0 0"/>'
                       for i in range(1, n + 1))
    return (f'<mujoco><option timestep="{h}" integrator="RK4" gravity="0 -9.81 0">'
            f'<flag contact="disable"/></option><worldbody>{"".join(cranks.values())}'
            f'</worldbody><equality>{connects}</equality></mujoco>')


def exact_crank_angle(n, t_end=DURATION, h=1e-5):
    """phi(t_end) of the exact reduction, phi(0) = pi/2, phi'(0) = -1 rad/s."""
    k = ((n + 1) / 2 + n) * 9.81 / ((n + 1) / 3 + n)
    f = lambda p, w: (w, -k * math.cos(p))
    x = (math.pi / 2, -1.0)
    for _ in range(round(t_end / h)):
        k1 = f(*x)
        k2 = f(x[0] + h / 2 * k1[0], x[1] + h / 2 * k1[1])
        k3 = f(x[0] + h / 2 * k2[0], x[1] + h / 2 * k2[1])
        k4 = f(x[0] + h * k3[0], x[1] + h * k3[1])
        x = tuple(x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(2))
    return x[0]


def mujoco_n_four_bar(n, repeats):
    """(CPU s per step, crank-0 angle at DURATION) of MuJoCo's RK4 at LOOP_STEP."""
    import mujoco
    model = mujoco.MjModel.from_xml_string(n_four_bar_mjcf(n, LOOP_STEP))

    def once():
        data = mujoco.MjData(model)
        for i in range(n + 1):
            data.qvel[model.joint(f"crank{i}").dofadr[0]] = -1.0
        for i in range(1, n + 1):
            data.qvel[model.joint(f"coupler{i}").dofadr[0]] = 1.0
        steps = round(DURATION / LOOP_STEP)
        t0 = time.process_time()
        for _ in range(steps):
            mujoco.mj_step(model, data)
        cost = (time.process_time() - t0) / steps
        return cost, math.pi / 2 + float(data.qpos[model.joint("crank0").qposadr[0]])
    return best(once, repeats)


def n_four_bar_rows(tmp, repeats):
    """flexdyn and MuJoCo on the N-four-bars, one row each per N. flexdyn's
    cost is `bench --scaling`'s CPU time of the steps (this thread's CPU
    clock, best of the repeats, over 0.2 s), the measure MuJoCo's
    process_time gives; its error comes from a `flexdyn run` to 1 s."""
    out = Path(tmp) / "bench"
    subprocess.run([str(FLEXDYN), "bench", "--scaling", "--max-bodies", str(max(LOOP_SIZES)),
                    "--duration", "0.2", "--repeats", str(repeats), "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out / "scaling_loops.csv") as f:
        cost_of = {int(r["loops"]): float(r["cpu_per_step"]) for r in csv.DictReader(f)}
    rows = []
    for n in LOOP_SIZES:
        exact = exact_crank_angle(n)
        scene = out / "loops" / f"n_four_bar_{n}.yaml"
        _, s = flexdyn_run(scene, [])
        phi = math.pi / 2 + s["joints"]["crank0"]["position"]
        cost = cost_of[n]
        mj_cost, mj_phi = mujoco_n_four_bar(n, repeats)
        label = f"N-four-bar N={n}"
        rows.append((label, f"flexdyn rk4 + projection h={LOOP_STEP:g}", cost, cost / mj_cost,
                     f"crank at 1 s: error {abs(phi - exact):.1e} rad"))
        rows.append((label, f"MuJoCo RK4 connect h={LOOP_STEP:g}", mj_cost, 1.0,
                     f"crank at 1 s: error {abs(mj_phi - exact):.1e} rad"))
    return rows

def flexdyn_run(scene, overrides, duration=DURATION):
    """(seconds per step, summary) of one --no-ros run."""
    with tempfile.TemporaryDirectory() as tmp:
        summary = Path(tmp) / "s.json"
        cmd = [str(FLEXDYN), "run", str(scene), "--no-ros", "--no-record", "--quiet",
               "--duration", str(duration), "--summary", str(summary)]
        for o in overrides:
            cmd += ["--set", o]
        subprocess.run(cmd, check=True)
        s = json.loads(summary.read_text())
    return s["wall_time"] / s["steps"], s


def best(f, repeats):
    runs = [f() for _ in range(repeats)]
    return min(runs, key=lambda r: r[0])


def mujoco_chain_at(n, h, repeats):
    """(CPU s per simulated s, joint angles at DURATION) of MuJoCo's RK4 at step h."""
    import mujoco
    xml = chain_mjcf(n).replace(f'timestep="{STEP}"', f'timestep="{h}"')
    model = mujoco.MjModel.from_xml_string(xml)

    def once():
        data = mujoco.MjData(model)
        steps = round(DURATION / h)
        t0 = time.process_time()
        for _ in range(steps):
            mujoco.mj_step(model, data)
        return (time.process_time() - t0) / DURATION, [float(q) for q in data.qpos]
    return best(once, repeats)


def mujoco_chain(n, repeats, h=STEP):
    """(CPU s per step, joint 1 at DURATION) of MuJoCo's RK4 at step h."""
    cost, q = mujoco_chain_at(n, h, repeats)
    return cost * h, q[0]


def work_precision(n, scene, repeats):
    """Error at DURATION (max over the joints, rad) against CPU time per
    simulated second, for MuJoCo RK4 and flexdyn rk4 over a range of steps
    and flexdyn dopri5 over a range of tolerances. Reference: flexdyn dopri5
    at tol 1e-13, checked against tol 1e-12 and MuJoCo RK4 at 1e-5 s."""
    joints = [f"j{i + 1}" for i in range(n)]

    def flexdyn_angles(overrides):
        try:
            cost, s = best(lambda: flexdyn_run(scene, overrides), repeats)
        except subprocess.CalledProcessError:  # diverged (exit 3)
            return float("nan"), [float("nan")] * n
        return cost * s["steps"] / DURATION, [s["joints"][j]["position"] for j in joints]

    # dopri5 takes its own steps; solver.step is its output period (dense
    # output, then projection), here 10 ms.
    dopri = lambda tol: ["solver.integrator=dopri5", f"solver.tolerance={tol}",
                         "solver.step=0.01", "solver.stabilization=projection"]
    _, ref = flexdyn_angles(dopri(1e-13))
    _, ref12 = flexdyn_angles(dopri(1e-12))
    _, mj_fine = mujoco_chain_at(n, 1e-5, 1)
    def err(q):
        e = [abs(a - b) for a, b in zip(q, ref)]
        return max(e) if all(map(math.isfinite, e)) else float("inf")

    print(f"\nwork-precision, rigid chain N={n}, joint angles at {DURATION:g} s; reference flexdyn "
          f"dopri5 tol 1e-13 (tol 1e-12 differs by {err(ref12):.1e}, MuJoCo RK4 at 1e-5 s by "
          f"{err(mj_fine):.1e})")
    rows = []
    for h in (2e-3, 1e-3, 5e-4, 2.5e-4, 1e-4):
        c, q = mujoco_chain_at(n, h, repeats)
        rows.append(("MuJoCo RK4", f"h = {h:g}", err(q), c))
        c, q = flexdyn_angles([f"solver.step={h}", "solver.stabilization=projection"])
        rows.append(("flexdyn rk4 + projection", f"h = {h:g}", err(q), c))
    for tol in (1e-6, 1e-8, 1e-10):
        c, q = flexdyn_angles(dopri(tol))
        rows.append(("flexdyn dopri5 + projection", f"tol {tol:g}", err(q), c))
    print(f"{'program':30} {'setting':12} {'error, rad':>11} {'CPU s per s':>12}")
    for prog, setting, e, c in rows:
        print(f"{prog:30} {setting:12} {e:11.2e} {c:12.4f}")
    for target in (1e-3, 1e-6, 1e-9):
        best_of = {}
        for prog, setting, e, c in rows:
            family = prog.split()[0]
            if e <= target and (family not in best_of or c < best_of[family][1]):
                best_of[family] = (f"{prog}, {setting}", c)
        if "MuJoCo" in best_of and "flexdyn" in best_of:
            (mj, mc), (fx, fc) = best_of["MuJoCo"], best_of["flexdyn"]
            print(f"error ≤ {target:g}: MuJoCo {mc:.4f} s/s ({mj}) against flexdyn {fc:.4f} s/s "
                  f"({fx}): ratio {mc / fc:.2f}")
        else:
            print(f"error ≤ {target:g}: reached by {sorted(best_of) or 'neither'} only")


def exudyn_pendulum(h, loose, repeats, elements=16, tolerance=None):
    """Exudyn's ANCF pendulum (`elements` cable elements) with its
    generalized-α at step h, to PENDULUM_TIME; `loose`: the Newton settings
    of Exudyn's own flexiblePendulumANCF example (modified Newton,
    tolerances 1e-6, sparse solver), else Exudyn's defaults, or full Newton
    to `tolerance` (sparse solver) if given."""
    import exudyn as exu
    from exudyn.beams import GenerateStraightLineANCFCable2D
    from exudyn.itemInterface import Cable2D, SensorNode
    E, rho, b = 2.1e11, 7850.0, 0.02
    area, inertia = b * b, b ** 4 / 12

    def once():
        sc = exu.SystemContainer()
        mbs = sc.AddSystem()
        cable = Cable2D(physicsMassPerLength=rho * area, physicsBendingStiffness=E * inertia,
                        physicsAxialStiffness=E * area, useReducedOrderIntegration=0)
        nodes = GenerateStraightLineANCFCable2D(
            mbs=mbs, positionOfNode0=[0, 0, 0], positionOfNode1=[1, 0, 0], numberOfElements=elements,
            cableTemplate=cable, massProportionalLoad=[0, -9.81, 0],
            fixedConstraintsNode0=[1, 1, 0, 0])[0]
        tip = mbs.AddSensor(SensorNode(nodeNumber=nodes[-1], storeInternal=True,
                                       outputVariableType=exu.OutputVariableType.Position))
        mbs.Assemble()
        settings = exu.SimulationSettings()
        settings.solutionSettings.writeSolutionToFile = False
        settings.timeIntegration.numberOfSteps = round(PENDULUM_TIME / h)
        settings.timeIntegration.endTime = PENDULUM_TIME
        settings.timeIntegration.verboseMode = 0
        settings.timeIntegration.generalizedAlpha.spectralRadius = 0.8
        if loose:
            settings.timeIntegration.newton.useModifiedNewton = True
            settings.timeIntegration.newton.relativeTolerance = 1e-6
            settings.timeIntegration.newton.absoluteTolerance = 1e-6
            settings.linearSolverType = exu.LinearSolverType.EigenSparse
        elif tolerance is not None:
            settings.timeIntegration.newton.useModifiedNewton = False
            settings.timeIntegration.newton.relativeTolerance = tolerance
            settings.timeIntegration.newton.absoluteTolerance = tolerance
            settings.linearSolverType = exu.LinearSolverType.EigenSparse
        t0 = time.process_time()
        mbs.SolveDynamic(settings, exu.DynamicSolverType.GeneralizedAlpha)
        cost = (time.process_time() - t0) / settings.timeIntegration.numberOfSteps
        x, y, _ = mbs.GetSensorValues(tip)
        return cost, (float(x), float(y))
    return best(once, repeats)


def converged_pendulum(pendulum_tip, example_tip):
    """Each formulation's converged tip at PENDULUM_TIME, and each program's
    numerical error at the compared settings against its own converged
    solution: Exudyn's ANCF with 16 and 32 elements, full Newton to 1e-8;
    flexdyn with 8 and 16 in-plane clamped modes (`plane="xy"`) at h = 1e-5."""
    ancf = {n: exudyn_pendulum(STEP, False, 1, elements=n, tolerance=1e-8)[1] for n in (16, 32)}
    urdf = (ROOT / "config" / "robots" / "flexible_pendulum.urdf").read_text()
    ffrf = {}
    with tempfile.TemporaryDirectory() as tmp:
        for count in (8, 16):
            (Path(tmp) / "fp.urdf").write_text(urdf.replace(
                '<modes count="4"', f'<modes count="{count}" plane="xy"'))
            scene = Path(tmp) / "fp.yaml"
            scene.write_text("robot: fp.urdf\ngravity: [0.0, -9.81, 0.0]\n"
                             "solver: {integrator: rk4, step: 1.0e-5, stabilization: projection}\n")
            ffrf[count] = flexdyn_tip(flexdyn_run(scene, [], PENDULUM_TIME)[1])
    dist = lambda a, b: math.hypot(a[0] - b[0], a[1] - b[1])
    print(f"\nconverged tips at {PENDULUM_TIME:g} s: ANCF 16/32 elements {ancf[16]} / {ancf[32]} "
          f"(differ by {dist(ancf[16], ancf[32]):.1e} m); flexdyn 8/16 in-plane modes "
          f"{ffrf[8]} / {ffrf[16]} (differ by {dist(ffrf[8], ffrf[16]):.1e} m); the two "
          f"formulations differ by {dist(ancf[32], ffrf[16]):.1e} m")
    print(f"numerical error against its own converged solution: flexdyn 4 modes rk4 h = 1e-4 "
          f"{dist(pendulum_tip, ffrf[16]):.1e} m; Exudyn ANCF-16 with its example's Newton "
          f"settings {dist(example_tip, ancf[32]):.1e} m")


def flexdyn_tip(summary):
    """World tip position of the pendulum beam from the summary (link pose
    and the tip displacement in the link frame)."""
    link = summary["links"]["beam"]
    qx, qy, qz, qw = link["orientation"]
    u = summary["flexible_links"]["beam"]["tip_displacement"]
    p = [1.0 + u[0], u[1], u[2]]
    # Rotate p by the unit quaternion (x, y, z, w).
    t = [2 * (qy * p[2] - qz * p[1]), 2 * (qz * p[0] - qx * p[2]), 2 * (qx * p[1] - qy * p[0])]
    r = [p[0] + qw * t[0] + (qy * t[2] - qz * t[1]),
         p[1] + qw * t[1] + (qz * t[0] - qx * t[2]),
         p[2] + qw * t[2] + (qx * t[1] - qy * t[0])]
    return tuple(link["position"][k] + r[k] for k in range(2))


def main():
    ensure_peers()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--loops-only", action="store_true",
                        help="only the N-four-bars (no chains, no pendulum)")
    parser.add_argument("--converged", action="store_true",
                        help="also the converged pendulum of each formulation (about 7 min)")
    args = parser.parse_args()
    if not FLEXDYN.exists():
        sys.exit(f"{FLEXDYN} missing: run `cargo build --release` first")
    rows = []
    if args.loops_only:
        with tempfile.TemporaryDirectory() as tmp:
            print_rows(n_four_bar_rows(tmp, args.repeats))
        return
    with tempfile.TemporaryDirectory() as tmp:
        for n in (2, 20):
            urdf = Path(tmp) / f"chain{n}.urdf"
            urdf.write_text(chain_urdf(n))
            scene = Path(tmp) / f"chain{n}.yaml"
            scene.write_text(f"robot: {urdf.name}\ngravity: [0, -9.81, 0]\neffects: [gravity]\n"
                             f"solver: {{integrator: rk4, step: {STEP}}}\n")
            # At STEP, and at the 1e-3 s a user would choose (where the
            # position projection has to correct some steps).
            for h in (STEP, 1e-3):
                mj_cost, mj_q = mujoco_chain(n, args.repeats, h)
                label = f"rigid chain N={n}" + ("" if h == STEP else f" h={h:g}")
                for stab in ("projection", "none"):
                    over = [f"solver.stabilization={stab}", f"solver.step={h}"]
                    cost, s = best(lambda: flexdyn_run(scene, over), args.repeats)
                    q = s["joints"]["j1"]["position"]
                    rows.append((label, f"flexdyn rk4 + {stab}", cost, mj_cost / cost,
                                 f"joint 1 at 1 s: {q:.9f} (MuJoCo {mj_q:.9f}, "
                                 f"diff {abs(q - mj_q):.1e})"))
                rows.append((label, "MuJoCo RK4", mj_cost, 1.0, ""))
            work_precision(n, scene, args.repeats)
        loop_rows = n_four_bar_rows(tmp, args.repeats)
    scene = ROOT / "config" / "scenes" / "flexible_pendulum.yaml"
    cost, s = best(lambda: flexdyn_run(scene, [f"solver.step={STEP}"], PENDULUM_TIME),
                   args.repeats)
    tip = flexdyn_tip(s)
    example_tip = None
    for loose, label in ((True, "Newton tol 1e-6 (its example)"), (False, "default Newton")):
        ex_cost, ex_tip = exudyn_pendulum(STEP, loose, args.repeats if loose else 1)
        if loose:
            example_cost = ex_cost
        example_tip = example_tip or ex_tip
        rows.append(("flexible pendulum", f"Exudyn ANCF-16 gen-α, {label}", ex_cost,
                     ex_cost / cost, f"tip at {PENDULUM_TIME:g} s: ({ex_tip[0]:.6f}, {ex_tip[1]:.6f})"))
    rows.append(("flexible pendulum", "flexdyn 4 modes rk4 + projection", cost, 1.0,
                 f"tip at {PENDULUM_TIME:g} s: ({tip[0]:.6f}, {tip[1]:.6f})"))
    # The same pendulum with 8 clamped modes (the case), its cost
    # against the example-settings Exudyn row (ratio: Exudyn / this row).
    cost8, s8 = best(lambda: flexdyn_run(scene, [f"solver.step={STEP}", "modes=8"], PENDULUM_TIME),
                     args.repeats)
    tip8 = flexdyn_tip(s8)
    rows.append(("flexible pendulum", "flexdyn 8 modes rk4 + projection", cost8,
                 example_cost / cost8, f"tip at {PENDULUM_TIME:g} s: ({tip8[0]:.6f}, {tip8[1]:.6f})"))
    print_rows(rows + loop_rows)
    if args.converged:
        converged_pendulum(tip, example_tip)


def print_rows(rows):
    print(f"{'scene':20} {'program':40} {'µs/step':>9} {'ratio':>7}  agreement")
    for scene, prog, c, ratio, note in rows:
        print(f"{scene:20} {prog:40} {c * 1e6:9.2f} {ratio:7.2f}  {note}")
    print("ratio: for the chains, MuJoCo's cost / this row's (1 = parity); for the "
          "pendulum, this row's cost / flexdyn 4 modes' (Exudyn rows: how many times flexdyn is "
          "faster), and for flexdyn 8 modes Exudyn's (its example's settings) / this row's (≥ 10 is "
          "the target); "
          "for the N-four-bars, this row's cost / MuJoCo's (flexdyn rows: ≤ 2 is the target)")


if __name__ == "__main__":
    main()
