"""The Dormand–Prince 5(4) step behind ``fdyn``: scipy's RK45, with less NumPy per step.

``fdyn`` hands this class to ``scipy.integrate.solve_ivp`` as its ``method``. It is
scipy's ``RK45`` (the tableau, the initial step, the dense output and the events all
come from there) with one method replaced: the step. SciPy's step is written for any
number of stages and spends most of a step in calls on tiny arrays (about 75 µs per
step here, against a 7 µs right-hand side for a 6-joint arm), so for a robot it, not
the dynamics, sets the time of a forward-dynamics run. This step takes the same
arithmetic in fewer calls: one scaled copy of the tableau per attempt, one dot per
stage, the error norm from one dot product.

The method is unchanged: the stages of Dormand & Prince (1980), local extrapolation
(the 5th-order solution is kept, the embedded 4th-order one only measures the error),
and the step-size controller of Hairer, Nørsett & Wanner, *Solving Ordinary Differential
Equations I*, 2nd ed., §II.4, eqs. (4.11)–(4.13), with scipy's safety factor 0.9 and
growth bounds [0.2, 10] (no growth right after a rejection). The tests hold its steps
and states against ``scipy.integrate.RK45``'s.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import RK45

SAFETY = 0.9                 # the factor on the optimal step (Hairer et al., (4.13))
MIN_FACTOR, MAX_FACTOR = 0.2, 10.0


class DormandPrince45(RK45):
    """``scipy.integrate.RK45`` with a leaner step, for a right-hand side that already
    returns a float64 array of the state's shape (as ``fdyn``'s does).

    Parameters are ``RK45``'s; ``solve_ivp(fun, t_span, y0, method=DormandPrince45)``.
    """

    def __init__(self, fun, t0, y0, t_bound, **options):
        super().__init__(fun, t0, y0, t_bound, **options)
        self._rhs = fun              # unwrapped: one Python call less per stage
        s = self.n_stages
        # one table for a whole attempt: rows 1..s-1 the stages (A), row s the
        # solution weights (B), row s+1 the error weights (E, over s+1 stages)
        table = np.zeros((s + 2, s + 1))
        table[:s, :self.A.shape[1]] = self.A
        table[s, :s] = self.B
        table[s + 1] = self.E
        self._table = table
        self._nodes = [float(c) for c in self.C]
        self._root_n = math.sqrt(self.n)

    def _step_impl(self):
        t, y, K, rhs = self.t, self.y, self.K, self._rhs
        s, nodes, table = self.n_stages, self._nodes, self._table
        rtol, atol, direction = self.rtol, self.atol, self.direction
        min_step = 10 * abs(math.nextafter(t, direction * math.inf) - t)
        h_abs = min(max(self.h_abs, min_step), self.max_step)
        abs_y = np.abs(y)
        rejected = False
        while True:
            if h_abs < min_step:
                return False, self.TOO_SMALL_STEP
            t_new = t + h_abs * direction
            if direction * (t_new - self.t_bound) > 0:
                t_new = self.t_bound
            h = t_new - t
            h_abs = abs(h)
            hT = h * table
            K[0] = self.f
            for i in range(1, s):
                K[i] = rhs(t + nodes[i] * h, y + hT[i, :i].dot(K[:i]))
            y_new = y + hT[s, :s].dot(K[:s])
            f_new = rhs(t + h, y_new)
            K[s] = f_new
            self.nfev += s
            r = hT[s + 1].dot(K) / (atol + rtol * np.maximum(abs_y, np.abs(y_new)))
            error_norm = math.sqrt(r.dot(r)) / self._root_n
            if error_norm < 1:
                if error_norm == 0:
                    factor = MAX_FACTOR
                else:
                    factor = min(MAX_FACTOR, SAFETY * error_norm ** self.error_exponent)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            h_abs *= max(MIN_FACTOR, SAFETY * error_norm ** self.error_exponent)
            rejected = True
        self.h_previous, self.y_old = h, y
        self.t, self.y, self.h_abs, self.f = t_new, y_new, h_abs, f_new
        return True, None
