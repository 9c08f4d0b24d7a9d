"""Dynamics benchmark: rtb vs roboticstoolbox-python (the peer) vs raw Pinocchio calls.

Run: ``python benchmarks/bench_dynamics.py``. Every row is one operation on the same
state; the peer runs in its own interpreter (see ``harness.py``). Robots: the DH Puma 560
(the peer's C ``rne``) and the UR5 URDF of example-robot-data (the peer reads a copy
without meshes, which it could not resolve); then ``fdyn`` of 5 s of the Puma 560 from
``qz`` with zero torque.

Timing: :func:`min_time`, the per-call MEDIAN over many short batches, taken the same
way for rtb, the raw call and the peer (whose interpreter gets this function's
source); ``--min`` reports the per-call minimum instead (``timeit``'s convention). rtb and the raw Pinocchio call of a row are timed batch by batch in turn, so a
change of load hits both. The raw column is the plain Pinocchio call on the same model
and state (no friction, no checks); the issue asks rtb to stay within 2.5x of it.

``fdyn`` is timed twice: as it runs by default ('RK45': scipy's RK45 with rtb's leaner
step, :mod:`rtb.robot.rk45`) and with ``solver=scipy.integrate.RK45``, scipy's own step,
which the peer uses too. ``fdyn`` runs on ``nofriction()`` robots (Coulomb friction
removed, viscous kept), the Toolbox's own recipe: with Coulomb friction the joints that start at rest chatter around
q̇ = 0 and RK45 needs over a million steps for 5 s, for either toolbox.
"""

from __future__ import annotations

import inspect
import sys
import tempfile
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from harness import report, run_peer  # noqa: E402

TARGETS = {"rne": 4, "inertia": 8, "accel": 8, "gravload": 5, "coriolis": 5}
RAW_TARGET = 2.5                     # rtb within 2.5x of the raw Pinocchio call
ROUNDS = 200                         # batches per call (fdyn: FDYN_ROUNDS)
FDYN_ROUNDS = 60
FDYN_TARGET = {"fdyn 5 s (nofriction, RK45)": 10}
OPS = ("rne", "inertia", "coriolis", "gravload", "accel")

PEER = """
import numpy as np
import roboticstoolbox as rtb
robots = {"puma": rtb.models.DH.Puma560(), "ur5": rtb.Robot.URDF(UR5_PATH)}
RESULT = {}


def timed(fn):
    try:
        return min_time(fn, rounds=ROUNDS)[0]
    except Exception as exc:        # the peer fails on some robots: report '-'
        print("peer failed:", type(exc).__name__, exc, file=sys.stderr)
        return None


for key, r in robots.items():
    q, qd, qdd, tau = (np.array(x) for x in STATES[key])
    RESULT[key] = {
        "rne": timed(lambda: r.rne(q, qd, qdd)),
        "inertia": timed(lambda: r.inertia(q)),
        "coriolis": timed(lambda: r.coriolis(q, qd)),
        "gravload": timed(lambda: r.gravload(q)),
        "accel": timed(lambda: r.accel(q, qd, tau)),
    }
p = rtb.models.DH.Puma560().nofriction()
RESULT["fdyn"] = min_time(lambda: p.fdyn(5.0, p.qz), rounds=FDYN_ROUNDS)[0]
RESULT["fdyn_steps"] = len(p.fdyn(5.0, p.qz).t)
"""


def _bare_urdf(path: Path) -> str:
    """A copy of ``path`` without visual and collision elements (no mesh look-ups)."""
    tree = ElementTree.parse(path)
    for link in tree.getroot().iter("link"):
        for tag in ("visual", "collision"):
            for e in link.findall(tag):
                link.remove(e)
    out = Path(tempfile.mkdtemp()) / "ur5_bare.urdf"
    tree.write(out)
    return str(out)


def _state(robot, seed):
    rng = np.random.default_rng(seed)
    q = robot.qn if hasattr(robot, "qn") else robot.random_q(seed=seed)
    qd, qdd = rng.uniform(-1, 1, robot.n), rng.uniform(-1, 1, robot.n)
    return q, qd, qdd, robot.rne(q, qd, qdd)


def min_time(*fns, rounds: int = 200, batch_seconds: float = 5e-4) -> list:
    """Per-call median time (s) of each ``fn()`` (the minimum if ``USE_MIN``), over
    ``rounds`` short batches of each, the functions taking turns batch by batch."""
    import statistics
    import time

    sizes = []
    for fn in fns:
        fn()                                # warm-up, then a batch of ~batch_seconds
        number = 1
        while number < 1 << 16:
            t0 = time.perf_counter()
            for _ in range(number):
                fn()
            if time.perf_counter() - t0 >= batch_seconds:
                break
            number *= 2
        sizes.append(number)
    samples = [[] for _ in fns]
    for _ in range(rounds):
        for i, (fn, number) in enumerate(zip(fns, sizes)):
            t0 = time.perf_counter()
            for _ in range(number):
                fn()
            samples[i].append((time.perf_counter() - t0) / number)
    pick = min if USE_MIN else statistics.median
    return [pick(s) for s in samples]


def _calls(robot, q, qd, qdd, tau):
    """Per operation: (rtb's call, the bare Pinocchio call behind it)."""
    import pinocchio as pin

    model, data = robot.pinocchio
    return {
        "rne": (lambda: robot.rne(q, qd, qdd), lambda: pin.rnea(model, data, q, qd, qdd)),
        "inertia": (lambda: robot.inertia(q), lambda: pin.crba(model, data, q)),
        "coriolis": (lambda: robot.coriolis(q, qd),
                     lambda: pin.computeCoriolisMatrix(model, data, q, qd)),
        "gravload": (lambda: robot.gravload(q),
                     lambda: pin.computeGeneralizedGravity(model, data, q)),
        "accel": (lambda: robot.accel(q, qd, tau),
                  lambda: pin.aba(model, data, q, qd, tau)),
    }


def main() -> None:
    from rtb.models import DH, URDF

    print("timing: per-call " + ("minimum" if USE_MIN else "median") + " over short batches")
    robots = {"puma": DH.Puma560(), "ur5": URDF.UR5()}
    states = {k: _state(r, 1) for k, r in robots.items()}
    ur5_path = _bare_urdf(Path(robots["ur5"].urdf_path))
    plain = {k: [x.tolist() for x in s] for k, s in states.items()}
    peer = run_peer(f"STATES = {plain!r}\nUR5_PATH = {ur5_path!r}\nROUNDS = {ROUNDS}\n"
                    f"USE_MIN = {USE_MIN!r}\n"
                    f"FDYN_ROUNDS = {FDYN_ROUNDS}\n" + inspect.getsource(min_time) + PEER)
    for key, title in (("puma", "Puma 560 (DH, friction and motor inertia)"),
                       ("ur5", "UR5 (URDF, example-robot-data inertias)")):
        calls = _calls(robots[key], *states[key])
        rows = []
        for op in OPS:
            ours, raw = min_time(*calls[op], rounds=ROUNDS)
            rows.append((op, ours, peer.get(key, {}).get(op), raw))
        report(f"{title}: rtb vs peer vs raw Pinocchio", rows, target=TARGETS)
        over = [f"{op} {ours / raw:.2f}x" for op, ours, _, raw in rows
                if ours / raw > RAW_TARGET]
        print(f"rtb/raw target ≤{RAW_TARGET}x: " + ("ok" if not over else
                                                  "MISS (" + ", ".join(over) + ")"))

    from scipy.integrate import RK45

    p = DH.Puma560().nofriction()
    ours_fdyn, scipy_fdyn = min_time(lambda: p.fdyn(5.0, p.qz),
                                     lambda: p.fdyn(5.0, p.qz, solver=RK45),
                                     rounds=FDYN_ROUNDS)
    steps = len(p.fdyn(5.0, p.qz).t)
    report("fdyn: 5 s of Puma 560 from qz, zero torque",
           [("fdyn 5 s (nofriction, RK45)", ours_fdyn, peer.get("fdyn"), None),
            ("  same, scipy's own RK45 step", scipy_fdyn, peer.get("fdyn"), None)],
           target=FDYN_TARGET)
    print(f"(solver steps: rtb {steps}, peer {peer.get('fdyn_steps', '-')})")


USE_MIN = "--min" in sys.argv

if __name__ == "__main__":
    main()
