"""Rigid-body dynamics of :class:`rtb.robot.robot.Robot`: rne, inertia, coriolis, accel, ...

One implementation for every description (DH, MDH, ETS, URDF; fixed links, branches).
The numbers come from Pinocchio (``rtb/adapters/pinocchio/dynamics.py``) on the robot's
compiled model, whose body inertias come from the links' ``m``, ``r``, ``I`` and whose
``armature`` is the motor inertia ``G² Jm``. Friction follows the Toolbox (Corke, *RVC*
§9.1; the MATLAB ``Link.friction``)::

    friction(q̇) = −|G| (B |G| q̇ + Tc⁺ [q̇ > 0] + Tc⁻ [q̇ < 0])
    rne(q, q̇, q̈) = M(q) q̈ + C(q, q̇) q̇ + g(q) − friction(q̇)       (M includes G² Jm)
    accel(q, q̇, τ) = M(q)⁻¹ (τ + friction(q̇) − C(q, q̇) q̇ − g(q))

so ``accel(q, qd, rne(q, qd, qdd)) == qdd``. ``gravity`` is the gravitational
acceleration in the world frame (default ``[0, 0, -9.81]``).

Trajectories: every method takes one state (arrays of shape (n,)) or m states (arrays of
shape (m, n)); results are then (m, n) or (m, n, n).
"""

from __future__ import annotations

import numpy as np

from rtb.errors import NoDynamicsError, RTBTypeError, RTBValueError, ShapeError
from rtb.robot.dynamics_extra import DynamicsExtraMixin

_nd = np.ndarray
_f64 = np.dtype(np.float64)


class DynamicsMixin(DynamicsExtraMixin):
    """Dynamics methods mixed into :class:`rtb.robot.robot.Robot`."""

    _dyn_kernels = None        # the instance's DynamicsKernels, set by _dyn()

    # --- the kernels, cached per compiled engine -------------------------------------
    def _dyn(self):
        eng = self._pin
        k = self.__dict__.get("_dyn_kernels")
        if k is not None and k.engine is eng:
            return k
        self._require_dynamics()
        from rtb.adapters.pinocchio.dynamics import DynamicsKernels

        k = DynamicsKernels(eng, self)
        self.__dict__["_dyn_kernels"] = k
        return k

    def _require_dynamics(self) -> None:
        if any(lk.hasdynamics for lk in self.links):
            return
        moving = [lk.name for lk in self.links if lk.v is not None]
        raise NoDynamicsError(
            f"robot {self.name!r} has no inertial data: none of its links "
            f"{moving} has m, r or I set, so its dynamics would be all zeros. Use a model "
            "with dynamic parameters (e.g. rtb.models.DH.Puma560()) or set m, r and I on "
            "its links")

    # --- argument handling --------------------------------------------------------------
    def _states(self, names, values):
        """Validate joint arrays that go together: each (n,) or (m, n), same m.

        Returns ``(arrays, one)``: the arrays as float64 (m, n) and True if one state
        was given. ``None`` values become zeros.
        """
        n = self.n
        out = []
        m = None
        one = True
        for name, x in zip(names, values):
            if x is None:
                out.append(None)
                continue
            if type(x) is not _nd or x.dtype != _f64:
                try:
                    x = np.asarray(x, dtype=np.float64)
                except (TypeError, ValueError) as exc:
                    raise RTBTypeError(f"{self.name}: {name} must be numbers, "
                                       f"got {type(x).__name__}") from exc
            if x.ndim == 1 and x.shape[0] == n:
                x = x[None, :]
            elif x.ndim == 2 and x.shape[1] == n:
                one = False
            elif x.size == n and x.ndim == 2 and x.shape[1] == 1:
                x = x.reshape(1, n)
            else:
                raise ShapeError(f"{self.name}: {name} must have shape ({n},) or (m, {n}),"
                                 f" got {x.shape}")
            if not np.isfinite(x).all():
                raise RTBValueError(f"{self.name}: {name} must be finite, got NaN or inf")
            if m is None or m == 1:
                m = x.shape[0] if m is None or x.shape[0] != 1 else m
            elif x.shape[0] not in (1, m):
                raise ShapeError(f"{self.name}: {name} has {x.shape[0]} rows but the other "
                                 f"arguments have {m}")
            out.append(x)
        m = 1 if m is None else m
        out = [np.zeros((m, n)) if x is None else
               (np.broadcast_to(x, (m, n)) if x.shape[0] != m else x) for x in out]
        return out, one and m == 1

    def _gravity_arg(self, gravity):
        if gravity is None:
            return None
        g = np.asarray(gravity, dtype=np.float64).reshape(-1)
        if g.shape != (3,) or not np.isfinite(g).all():
            raise ShapeError(f"{self.name}: gravity must be 3 finite numbers, "
                             f"got {gravity!r}")
        return g

    # --- inverse dynamics -------------------------------------------------------------
    def rne(self, q, qd=None, qdd=None, gravity=None, fext=None):
        """Joint forces/torques for a motion: inverse dynamics by recursive Newton–Euler.

        Parameters
        ----------
        q, qd, qdd : array_like (n,) or (m, n)
            Joint coordinates (rad or m), velocities (/s), accelerations (/s²); omitted
            ``qd``/``qdd`` are zero.
        gravity : array_like (3,), optional
            Gravitational acceleration in the world frame (m/s²); default
            ``robot.gravity``.
        fext : array_like (6,) or (m, 6), optional
            Wrench ``[Fx Fy Fz Mx My Mz]`` the end-effector exerts on its environment,
            in the end-effector link's frame (N, N m).

        Returns
        -------
        ndarray (n,) or (m, n)
            ``τ = M q̈ + C q̇ + g − friction(q̇)``, motor inertia ``G² Jm`` included.

        Examples
        --------
        >>> import rtb
        >>> puma = rtb.models.DH.Puma560()
        >>> puma.rne(puma.qn, [0] * 6, [0] * 6).round(4).tolist()     # gravity only
        [0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0]
        """
        k = self._dyn_kernels
        if k is None or k.engine is not self._engine:
            k = self._dyn()
        if gravity is None and fext is None and type(q) is _nd and q.ndim == 1:
            # fast path: Pinocchio checks the sizes and NaN in gives NaN out, so the
            # kernel's check of the result covers the inputs; on None or an error the
            # slow path below validates and says what is wrong
            try:
                tau = k.rne_fast(q, qd, qdd)
            except (ValueError, TypeError, IndexError, AttributeError):
                tau = None
            if tau is not None:
                return tau
        from rtb.robot.symbolic import dispatch            # SymPy/CasADi input?
        out = dispatch(self, "rne", q, qd=qd, qdd=qdd, gravity=gravity, fext=fext)
        if out is not NotImplemented:
            return out
        (Q, QD, QDD), one = self._states(("q", "qd", "qdd"), (q, qd, qdd))
        W = None
        if fext is not None:
            W = np.asarray(fext, dtype=np.float64)
            if W.shape[-1:] != (6,) or W.ndim > 2 or not np.isfinite(W).all():
                raise ShapeError(f"{self.name}: fext must be a finite 6-vector [F; M] or "
                                 f"(m, 6), got shape {W.shape}")
            W = np.broadcast_to(W.reshape(-1, 6), (len(Q), 6))
        with k.gravity(self._gravity_arg(gravity)):
            tau = k.rne_rows(Q, QD, QDD, W)
        return tau[0] if one else tau

    def gravload(self, q=None, gravity=None):
        """Joint forces/torques that hold the robot still against gravity.

        Parameters
        ----------
        q : array_like (n,) or (m, n), optional
            Joint coordinates; default ``robot.q``.
        gravity : array_like (3,), optional
            Gravitational acceleration in the world frame (m/s²).

        Returns
        -------
        ndarray (n,) or (m, n)
        """
        k = self._dyn_kernels
        if k is None or k.engine is not self._engine:
            k = self._dyn()
        if q is None:
            q = self.q
        if gravity is None and type(q) is _nd and q.shape == self._qshape \
                and q.dtype == _f64:
            s = sum(q.tolist())
            if s - s == 0.0:
                return k.gravload(q)
        (Q,), one = self._states(("q",), (q,))
        with k.gravity(self._gravity_arg(gravity)):
            out = np.array([k.gravload(x) for x in Q])
        return out[0] if one else out

    def inertia(self, q=None):
        """Joint-space inertia matrix M(q), symmetric, motor inertia ``G² Jm`` included.

        Parameters
        ----------
        q : array_like (n,) or (m, n), optional
            Joint coordinates; default ``robot.q``.

        Returns
        -------
        ndarray (n, n) or (m, n, n)
            A singular M (links that move carry no mass) is returned as it is;
            :meth:`accel` and :meth:`fdyn`, which need M⁻¹, raise NoDynamicsError.
        """
        k = self._dyn_kernels
        if k is None or k.engine is not self._engine:
            k = self._dyn()
        if q is None:
            q = self.q
        if type(q) is _nd and q.shape == self._qshape and q.dtype == _f64:
            s = sum(q.tolist())
            if s - s == 0.0:
                return k.inertia(q)
        (Q,), one = self._states(("q",), (q,))
        out = np.array([k.inertia(x) for x in Q])
        return out[0] if one else out

    def coriolis(self, q, qd):
        """Coriolis/centripetal matrix C(q, q̇): ``C q̇`` is the velocity-coupling torque.

        Pinocchio's Christoffel form, so that Ṁ − 2C is skew-symmetric; friction is not
        included (as in the Toolbox).

        Parameters
        ----------
        q, qd : array_like (n,) or (m, n)

        Returns
        -------
        ndarray (n, n) or (m, n, n)
        """
        k = self._dyn_kernels
        if k is None or k.engine is not self._engine:
            k = self._dyn()
        if type(q) is _nd and type(qd) is _nd and q.shape == qd.shape == self._qshape \
                and q.dtype == qd.dtype == _f64:
            s = sum(q.tolist()) + sum(qd.tolist())
            if s - s == 0.0:
                return k.coriolis(q, qd)
        (Q, QD), one = self._states(("q", "qd"), (q, qd))
        out = np.array([k.coriolis(a, b) for a, b in zip(Q, QD)])
        return out[0] if one else out

    def itorque(self, q, qdd):
        """Inertial torque ``M(q) q̈`` (motor inertia included, no gravity or velocity).

        Parameters
        ----------
        q, qdd : array_like (n,) or (m, n)

        Returns
        -------
        ndarray (n,) or (m, n)
        """
        k = self._dyn()
        (Q, QDD), one = self._states(("q", "qdd"), (q, qdd))
        out = np.array([k.inertia(a) @ b for a, b in zip(Q, QDD)])
        return out[0] if one else out

    # --- forward dynamics ---------------------------------------------------------------
    def accel(self, q, qd, tau, gravity=None):
        """Joint accelerations under applied torques: forward dynamics by ABA.

        The inverse of :meth:`rne`, motor inertia and friction included.

        Parameters
        ----------
        q, qd, tau : array_like (n,) or (m, n)
            Joint coordinates, velocities and applied forces/torques (N m or N).
        gravity : array_like (3,), optional
            Gravitational acceleration in the world frame (m/s²).

        Returns
        -------
        ndarray (n,) or (m, n)

        Raises
        ------
        NoDynamicsError
            If M(q) is singular (links that move carry no mass or inertia).
        """
        k = self._dyn_kernels
        if k is None or k.engine is not self._engine:
            k = self._dyn()
        if gravity is None and type(q) is _nd and q.ndim == 1:
            try:                      # fast path, as in rne; None: bad input or a
                qdd = k.accel_fast(q, qd, tau)      # singular M(q), said below
            except (ValueError, TypeError, IndexError, AttributeError):
                qdd = None
            if qdd is not None:
                return qdd
        (Q, QD, TAU), one = self._states(("q", "qd", "tau"), (q, qd, tau))
        with k.gravity(self._gravity_arg(gravity)):
            out = np.array([k.accel(a, b, c) for a, b, c in zip(Q, QD, TAU)])
        return out[0] if one else out

    def cinertia(self, q=None):
        """Operational-space (Cartesian) inertia ``Mx = (J M⁻¹ Jᵀ)⁻¹``, J = ``jacob0``.

        Equals the Toolbox's ``J⁻ᵀ M J⁻¹`` for a square, non-singular J.

        Parameters
        ----------
        q : array_like (n,) or (m, n), optional

        Returns
        -------
        ndarray (6, 6) or (m, 6, 6)
        """
        k = self._dyn()
        (Q,), one = self._states(("q",), (self.q if q is None else q,))
        out = []
        for x in Q:
            J = self.jacob0(x)
            A = J @ np.linalg.solve(k.inertia(x), J.T)
            if np.linalg.matrix_rank(A) < 6:
                raise RTBValueError(
                    f"{self.name}: the operational-space inertia is undefined at "
                    f"q={np.round(x, 6).tolist()}: J M⁻¹ Jᵀ has rank "
                    f"{np.linalg.matrix_rank(A)} < 6 (a singular pose or fewer than 6 "
                    "joints)")
            Mx = np.linalg.inv(A)
            out.append((Mx + Mx.T) / 2)
        out = np.array(out)
        return out[0] if one else out

    # --- derivatives ----------------------------------------------------------------------
    def rne_derivatives(self, q, qd=None, qdd=None):
        """Partial derivatives of :meth:`rne`: ``(∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈)``, each (n, n).

        Pinocchio's analytical RNEA derivatives, plus the viscous friction ``G² B`` on
        the diagonal of ∂τ/∂q̇ (Coulomb friction is piecewise constant); ∂τ/∂q̈ = M(q).

        Parameters
        ----------
        q, qd, qdd : array_like (n,)

        Returns
        -------
        tuple of three ndarray (n, n)
        """
        k = self._dyn()
        (Q, QD, QDD), one = self._states(("q", "qd", "qdd"), (q, qd, qdd))
        if not one:
            raise ShapeError(f"{self.name}: rne_derivatives takes one state, got {len(Q)}")
        return k.rne_derivatives(Q[0], QD[0], QDD[0])

    def accel_derivatives(self, q, qd, tau):
        """Partial derivatives of :meth:`accel`: ``(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)``, each (n, n).

        Pinocchio's analytical ABA derivatives, with the viscous friction by the chain
        rule; ∂q̈/∂τ = M(q)⁻¹.

        Parameters
        ----------
        q, qd, tau : array_like (n,)

        Returns
        -------
        tuple of three ndarray (n, n)
        """
        k = self._dyn()
        (Q, QD, TAU), one = self._states(("q", "qd", "tau"), (q, qd, tau))
        if not one:
            raise ShapeError(f"{self.name}: accel_derivatives takes one state, "
                             f"got {len(Q)}")
        return k.accel_derivatives(Q[0], QD[0], TAU[0])

    def friction(self, qd):
        """Joint friction forces/torques at velocity q̇, the Toolbox's convention.

        ``−|G| (B |G| q̇ + Tc⁺ [q̇ > 0] + Tc⁻ [q̇ < 0])``: negative for q̇ > 0, to be
        added to the motor torque; ``B`` and ``Tc`` are referred to the motor.

        Parameters
        ----------
        qd : array_like (n,) or (m, n)

        Returns
        -------
        ndarray (n,) or (m, n)
        """
        (QD,), one = self._states(("qd",), (qd,))
        tau = self._dyn().friction(QD)
        return tau[0] if one else tau

    # --- simulation --------------------------------------------------------------------
    def fdyn(self, T, q0, torqfun=None, qd0=None, solver="RK45", dt=None, progress=False,
             solver_args=None, smooth=None, **args):
        """Integrate the forward dynamics from ``(q0, qd0)`` for ``T`` seconds.

        Parameters
        ----------
        T : float
            Duration (s).
        q0, qd0 : array_like (n,)
            Initial joint coordinates and velocities (default zero velocity).
        torqfun : callable, optional
            ``tau = torqfun(robot, t, q, qd, **args)``, the applied joint torques (n,);
            default zero.
        solver : str or scipy.integrate.OdeSolver subclass
            A ``scipy.integrate.solve_ivp`` method ('RK45', 'RK23', 'DOP853', 'LSODA' ...).
            'RK45' is scipy's RK45 with a leaner step (:mod:`rtb.robot.rk45`: the same
            method, steps and dense output, about 30% less time per step); pass the
            class ``scipy.integrate.RK45`` for scipy's own.
        dt : float, optional
            Report the solution every ``dt`` seconds (dense output) instead of at the
            solver's own steps.
        progress : bool
            Print the integration's progress.
        solver_args : dict, optional
            More keywords for ``solve_ivp`` (``rtol``, ``atol``, ``max_step`` ...).
        smooth : float, optional
            A velocity ε > 0 (rad/s or m/s): integrate with the Coulomb friction's step
            at q̇ = 0 smoothed to ``tanh(q̇/ε)`` (see Notes); default exact.
        **args :
            Passed to ``torqfun``.

        Returns
        -------
        FdynResult
            With ``t`` (M,), ``q`` (M, n) and ``qd`` (M, n).

        Notes
        -----
        Coulomb friction makes the dynamics discontinuous at q̇ = 0: a joint at rest
        whose static torque is below its Coulomb level chatters about q̇ = 0 and an
        adaptive solver takes tiny steps (Puma 560 from ``qz``: about 12,000 RK45 steps
        for 0.05 s, the same count as roboticstoolbox-python's ``fdyn``). For such
        runs integrate ``nofriction()`` (Coulomb off, viscous kept; the Toolbox's
        recipe), or smooth the step: ``smooth=ε`` uses ``Cs tanh(q̇/ε) + Ca |tanh(q̇/ε)|``
        for the Coulomb torque (``Cs``, ``Ca`` half the difference and half the sum of
        ``|G| Tc⁺`` and ``|G| Tc⁻``), equal to it for ``|q̇| ≫ ε`` and 0 at rest
        (a joint then creeps under a static load instead of sticking).
        The default tolerances are scipy's (``rtol=1e-3``, ``atol=1e-6``), as in the
        Toolbox; tighten them through ``solver_args`` for accurate trajectories.

        Examples
        --------
        >>> import rtb
        >>> puma = rtb.models.DH.Puma560().nofriction()
        >>> res = puma.fdyn(0.5, puma.qn, lambda r, t, q, qd: -10 * qd, dt=0.1)
        >>> res.q.shape
        (6, 6)
        """
        from rtb.robot.dynamics_extra import integrate

        return integrate(self, T, q0, torqfun, qd0, solver, dt, progress,
                         solver_args or {}, args, smooth)
