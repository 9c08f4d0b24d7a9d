"""Dynamic parameters of a robot: payload, friction variants, perturbation, payload
capacity, the parameter table, and the integrator behind ``fdyn``.

Conventions are the Toolbox's (MATLAB ``SerialLink.pay``, ``paycap``, ``payload``,
``nofriction``, ``perturb``), noted per method.
"""

from __future__ import annotations

import copy
from typing import NamedTuple

import numpy as np

from rtb.errors import RTBTypeError, RTBValueError, ShapeError


class FdynResult(NamedTuple):
    """The result of :meth:`fdyn`: times (M,), joint coordinates and velocities (M, n)."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray


class DynamicsExtraMixin:
    """Parameter-level dynamics methods, mixed into Robot through ``DynamicsMixin``."""

    # --- copies ------------------------------------------------------------------------
    def _dyn_copy(self, prefix: str):
        """A deep copy of the robot (links included), without its compiled model.

        Caches of compiled state are left out: the engine, and every attribute holding
        an ``(engine, ...)`` tuple (the dynamics and IK caches); the copy rebuilds them.
        """
        eng = self.__dict__.get("_engine")
        skip = {k for k, v in self.__dict__.items()
                if k in ("_engine", "_paths", "_dyn_kernels")
                or (isinstance(v, tuple) and v and eng is not None and v[0] is eng)}
        saved = {k: self.__dict__.pop(k) for k in skip}
        try:
            new = copy.deepcopy(self)
        finally:
            self.__dict__.update(saved)
        new._invalidate()
        new.name = prefix + self.name
        return new

    def nofriction(self, coulomb: bool = True, viscous: bool = False):
        """A copy of the robot with Coulomb and/or viscous friction set to zero.

        Parameters
        ----------
        coulomb : bool
            Zero the Coulomb friction ``Tc`` (default True).
        viscous : bool
            Zero the viscous friction ``B`` (default False).

        Returns
        -------
        Robot
            A new robot named ``"NF/" + name``; this robot is unchanged.
        """
        new = self._dyn_copy("NF/")
        for lk in new.links:
            if coulomb:
                lk.Tc = [0.0, 0.0]
            if viscous:
                lk.B = 0.0
        return new

    def perturb(self, p: float = 0.1, seed=None):
        """A copy of the robot with each link's mass and inertia scaled at random.

        Each ``m`` and each ``I`` is multiplied by its own factor drawn uniformly from
        [1 − p, 1 + p] (the Toolbox's ``perturb``).

        Parameters
        ----------
        p : float
            Relative size of the perturbation, 0 <= p < 1.
        seed : int, optional
            Seed of the random generator.

        Returns
        -------
        Robot
            A new robot named ``"P/" + name``.
        """
        p = float(p)
        if not 0.0 <= p < 1.0:
            raise RTBValueError(f"perturb: p must be in [0, 1), got {p}")
        rng = np.random.default_rng(seed)
        new = self._dyn_copy("P/")
        for lk in new.links:
            if not lk.hasdynamics:
                continue
            lk.m = lk.m * rng.uniform(1 - p, 1 + p)
            lk.I = lk.I * rng.uniform(1 - p, 1 + p)
        return new

    def payload(self, m: float, p=None) -> None:
        """Add a point-mass payload to the end-effector link (in place).

        The point mass ``m`` at ``p`` (in the end-effector link's frame) is combined
        with that link's own mass, centre of mass and inertia (parallel-axis theorem).
        Each call replaces the previous payload; ``payload(0)`` removes it.

        Parameters
        ----------
        m : float
            Payload mass (kg), >= 0.
        p : array_like (3,), optional
            Position of the payload in the end-effector link's frame (m); default origin.
        """
        m = float(m)
        if not np.isfinite(m) or m < 0:
            raise RTBValueError(f"{self.name}: payload mass must be >= 0, got {m}")
        p = np.zeros(3) if p is None else np.asarray(p, dtype=np.float64).reshape(-1)
        if p.shape != (3,) or not np.isfinite(p).all():
            raise ShapeError(f"{self.name}: payload position p must be 3 numbers, got "
                             f"{p.shape}")
        link = self.ee_links[0]
        own = self.__dict__.setdefault("_payload_own", {})
        if link.name not in own:
            own[link.name] = (link.m, link.r.copy(), link.I.copy(), link.hasdynamics)
        m0, r0, I0, had = own[link.name]
        if m == 0.0:
            link.m, link.r, link.I = m0, r0.copy(), I0.copy()
            link._hasdyn = had
            del own[link.name]
            return
        mc = m0 + m
        rc = (m0 * r0 + m * p) / mc
        E = np.eye(3)
        d0, dp = r0 - rc, p - rc
        link.m = mc
        link.r = rc
        link.I = (I0 + m0 * (d0 @ d0 * E - np.outer(d0, d0))
                  + m * (dp @ dp * E - np.outer(dp, dp)))

    # --- payload wrench ----------------------------------------------------------------
    def pay(self, W, q=None, J=None, frame=1):
        """Joint forces/torques due to a wrench at the end-effector: ``τ = −Jᵀ W``.

        The Toolbox's ``pay`` (sign and argument order included).

        Parameters
        ----------
        W : array_like (6,) or (m, 6)
            Wrench ``[Fx Fy Fz Mx My Mz]`` (N, N m).
        q : array_like (n,) or (m, n), optional
            Joint coordinates (default ``robot.q``), when ``J`` is not given.
        J : array_like (6, n) or (m, 6, n), optional
            The Jacobian in the frame of ``W``; default computed at ``q``.
        frame : {1, 0}
            1: ``W`` in the end-effector frame (``jacobe``, tool included); 0: in the
            world frame (``jacob0``).

        Returns
        -------
        ndarray (n,) or (m, n)
        """
        W = np.asarray(W, dtype=np.float64)
        if W.shape[-1:] != (6,) or W.ndim > 2:
            raise ShapeError(f"{self.name}: W must be a 6-vector or (m, 6), got {W.shape}")
        if J is None:
            (Q,), one = self._states(("q",), (self.q if q is None else q,))
            jac = _jacobian_fn(self, frame)
            J = np.array([jac(x) for x in Q])
        else:
            J = np.asarray(J, dtype=np.float64)
            one = J.ndim == 2
            J = J[None] if one else J
            if J.shape[1:] != (6, self.n):
                raise ShapeError(f"{self.name}: J must be (6, {self.n}) or "
                                 f"(m, 6, {self.n}), got {J.shape[1:] if one else J.shape}")
        Wm = np.broadcast_to(W.reshape(-1, 6), (len(J), 6))
        tau = -np.einsum("kij,ki->kj", J, Wm)
        return tau[0] if one and W.ndim == 1 else tau

    def paycap(self, w, tauR, frame=1, q=None):
        """Static payload capacity: the largest multiple of the wrench direction ``w``.

        The Toolbox's ``paycap``: with τ_B the gravity load and τ_P the joint torques
        per unit of the wrench ``w/|w|``, joint j allows ``(τmax_j − τ_B,j)/τ_P,j`` if
        τ_P,j > 0 else ``(τmin_j − τ_B,j)/τ_P,j``; the capacity is the minimum over the
        joints.

        Parameters
        ----------
        w : array_like (6,)
            Wrench direction.
        tauR : array_like (2, n) or (n, 2) or (n,)
            Joint torque limits: rows (or columns) [max, min]; (n,) means ±tauR.
        frame : {1, 0}
            Frame of ``w``: 1 end-effector, 0 world.
        q : array_like (n,) or (m, n), optional

        Returns
        -------
        wmax : float or ndarray (m,)
            Magnitude of the largest permissible wrench.
        joint : int or ndarray (m,)
            Index of the joint that reaches its limit first.
        """
        n = self.n
        w = np.asarray(w, dtype=np.float64).reshape(-1)
        if w.shape != (6,) or not np.linalg.norm(w) > 0:
            raise ShapeError(f"{self.name}: w must be a non-zero 6-vector, "
                             f"got {w.tolist()}")
        lim = np.asarray(tauR, dtype=np.float64)
        if lim.shape == (n,):
            lim = np.array([np.abs(lim), -np.abs(lim)])
        elif lim.shape == (n, 2) and n != 2:
            lim = lim.T
        if lim.shape != (2, n):
            raise ShapeError(f"{self.name}: tauR must be (2, {n}) [max; min], ({n}, 2) or "
                             f"({n},), got {lim.shape}")
        (Q,), one = self._states(("q",), (self.q if q is None else q,))
        tauB = np.atleast_2d(self.gravload(Q))
        tauP = np.atleast_2d(self.pay(w / np.linalg.norm(w), q=Q, frame=frame))
        with np.errstate(divide="ignore", invalid="ignore"):
            WM = np.where(tauP > 0, (lim[0] - tauB) / tauP, (lim[1] - tauB) / tauP)
        WM[np.isinf(WM)] = np.inf
        WM[np.isnan(WM)] = np.inf
        j = np.argmin(WM, axis=1)
        wmax = WM[np.arange(len(WM)), j]
        return (float(wmax[0]), int(j[0])) if one else (wmax, j)

    # --- the parameter table -------------------------------------------------------------
    def dynamics(self, file=None) -> None:
        """Print the dynamic parameters, one row per link (a Unicode table)."""
        print(dynamics_table(self), file=file)


def _jacobian_fn(robot, frame):
    if frame in (1, "1", "e", "n", "ee"):
        return robot.jacobe
    if frame in (0, "0", "base", "world"):
        return robot.jacob0
    raise RTBValueError(f"{robot.name}: frame must be 1 (end-effector) or 0 (world), "
                        f"got {frame!r}")


def _g(x) -> str:
    return f"{x:.4g}" if x != 0 else "0"


_I6 = ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))     # [Ixx Iyy Izz Ixy Iyz Ixz]


def dynamics_table(robot) -> str:
    """The dynamic parameter table of ``robot`` as a string (box drawing)."""
    head = ["link", "m", "r", "I", "Jm", "B", "Tc", "G"]
    rows = []
    for lk in robot.links:
        if not (lk.hasdynamics or lk.v is not None):
            continue
        I = lk.I
        rows.append([
            lk.name, _g(lk.m), ", ".join(_g(x) for x in lk.r),
            ", ".join(_g(I[i, j]) for i, j in _I6),
            _g(lk.Jm), _g(lk.B), f"{_g(lk.Tc[0])}, {_g(lk.Tc[1])}", _g(lk.G)])
    w = [max(len(r[c]) for r in rows + [head]) for c in range(len(head))]

    def line(a, b, c):
        return a + b.join("─" * (x + 2) for x in w) + c

    def row(r, align):
        cells = [f" {s:{align}{x}} " for s, x in zip(r, w)]
        cells[0] = f" {r[0]:>{w[0]}} "
        return "│" + "│".join(cells) + "│"

    out = [line("┌", "┬", "┐"), row(head, "^"), line("├", "┼", "┤")]
    out += [row(r, "<") for r in rows]
    out.append(line("└", "┴", "┘"))
    return "\n".join(out)


# --- the integrator behind fdyn ---------------------------------------------------------
def integrate(robot, T, q0, torqfun, qd0, solver, dt, progress, solver_args, args,
              smooth=None):
    """Integrate ``robot``'s forward dynamics with ``scipy.integrate.solve_ivp``."""
    from scipy.integrate import solve_ivp

    T = _positive_float(T, "T", "a number of seconds")
    if torqfun is not None and not callable(torqfun):
        raise RTBTypeError(f"fdyn: torqfun must be callable as torqfun(robot, t, q, qd), "
                           f"got {type(torqfun).__name__}")
    if torqfun is None and args:
        raise RTBTypeError(f"fdyn: keyword arguments {sorted(args)} are passed to torqfun, "
                           "but no torqfun was given (the older toolbox's Q= is torqfun= "
                           "here, its Q_args= plain keywords)")
    if smooth is not None:
        smooth = _positive_float(smooth, "smooth", "a velocity (rad/s or m/s)")
    n = robot.n
    q0 = np.array(robot._as_q(q0), dtype=np.float64)
    qd0 = np.zeros(n) if qd0 is None else np.array(robot._as_q(qd0), dtype=np.float64)
    k = robot._dyn()
    k.accel(q0, qd0, np.zeros(n))              # raises now if M(q0) is singular
    rhs = k.make_rhs(robot, torqfun, args, smooth)
    if progress:
        rhs = _with_progress(rhs, T)
    t_eval = None
    if dt is not None:
        dt = _positive_float(dt, "dt", "a number of seconds")
        t_eval = np.arange(int(np.floor(T / dt + 1e-9)) + 1) * dt
    if solver == "RK45":
        from rtb.robot.rk45 import DormandPrince45 as solver     # scipy's RK45, leaner step
    sol = solve_ivp(rhs, (0.0, T), np.r_[q0, qd0], method=solver, t_eval=t_eval,
                    **solver_args)
    if progress:
        print()
    Y = sol.y.T
    if sol.status < 0 or not np.isfinite(Y).all():
        bad = Y[~np.isfinite(Y).all(axis=1)]
        last = Y[-1] if not len(bad) else Y[np.argmax(~np.isfinite(Y).all(axis=1)) - 1]
        k.accel(last[:n], last[n:], np.zeros(n))      # a singular M(q) says so here
        raise RTBValueError(f"fdyn: the integration failed at t = {sol.t[-1]:.6g} s: "
                            f"{sol.message}")
    return FdynResult(sol.t, np.ascontiguousarray(Y[:, :n]), np.ascontiguousarray(Y[:, n:]))


def _positive_float(x, name: str, kind: str) -> float:
    """``x`` as a positive finite float, or an error naming fdyn's argument ``name``."""
    try:
        v = float(x)
    except (TypeError, ValueError) as exc:
        raise RTBTypeError(f"fdyn: {name} must be {kind}, got {x!r}") from exc
    if not v > 0 or not np.isfinite(v):
        raise RTBValueError(f"fdyn: {name} must be positive and finite, got {x!r}")
    return v


def _with_progress(rhs, T):
    state = {"next": 0.0}

    def wrapped(t, y):
        if t >= state["next"]:
            print(f"\rfdyn: t = {t:.3f} / {T:g} s ({100 * t / T:3.0f}%)", end="",
                  flush=True)
            state["next"] = t + T / 50
        return rhs(t, y)

    return wrapped
