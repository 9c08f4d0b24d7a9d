"""fdyn's Dormand–Prince step (rtb.robot.rk45) against scipy's RK45 and against exact
solutions: the same steps, the same states, the same failures."""

import numpy as np
import pytest
from scipy.integrate import RK45, solve_ivp

import rtb
from rtb.robot.rk45 import DormandPrince45


def both(fun, t_span, y0, **kw):
    return (solve_ivp(fun, t_span, y0, method=RK45, **kw),
            solve_ivp(fun, t_span, y0, method=DormandPrince45, **kw))


def oscillator(t, y):
    return np.array([y[1], -y[0]])


@pytest.mark.parametrize("kw", [{}, dict(rtol=1e-8, atol=1e-10), dict(max_step=0.05),
                                dict(first_step=3.0)])        # a first step rejected
def test_same_steps_and_states_as_scipy(kw):
    ref, ours = both(oscillator, (0.0, 10.0), np.array([1.0, 0.0]), **kw)
    assert ours.status == ref.status == 0
    assert len(ours.t) == len(ref.t) and ours.nfev == ref.nfev
    np.testing.assert_allclose(ours.t, ref.t, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ours.y, ref.y, rtol=0, atol=1e-9)


def test_rejections_and_backward_time_match_scipy():
    def stiffish(t, y):
        return np.array([50.0 * (y[0] - np.cos(t)), y[0] * y[1] * 0.1])   # stable backwards

    ref, ours = both(stiffish, (2.0, -1.0), np.array([0.0, 1.0]), first_step=0.5)
    assert ours.t[-1] == -1.0 and len(ours.t) == len(ref.t) and ours.nfev == ref.nfev
    np.testing.assert_allclose(ours.y, ref.y, rtol=1e-9, atol=1e-12)


def test_accuracy_against_the_exact_solution():
    t = np.linspace(0.0, 2 * np.pi, 50)
    sol = solve_ivp(oscillator, (0.0, 2 * np.pi), np.array([1.0, 0.0]),
                    method=DormandPrince45, t_eval=t, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(sol.y[0], np.cos(t), atol=1e-8)
    np.testing.assert_allclose(sol.y[1], -np.sin(t), atol=1e-8)
    dense = solve_ivp(oscillator, (0.0, 3.0), np.array([1.0, 0.0]),
                      method=DormandPrince45, dense_output=True, rtol=1e-10, atol=1e-12)
    s = np.linspace(0.0, 3.0, 37)
    np.testing.assert_allclose(dense.sol(s)[0], np.cos(s), atol=1e-8)


def test_events_work_through_the_inherited_dense_output():
    def crossing(t, y):
        return y[0]

    sol = solve_ivp(oscillator, (0.0, 5.0), np.array([1.0, 0.0]), method=DormandPrince45,
                    events=crossing, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(sol.t_events[0], [np.pi / 2, 3 * np.pi / 2], atol=1e-8)


def test_blow_up_fails_as_scipy_does():
    def blow_up(t, y):                  # y = 1/(1 - t): infinite at t = 1
        return y * y

    ref, ours = both(blow_up, (0.0, 2.0), np.array([1.0]))
    assert ours.status == ref.status == -1 and ours.message == ref.message
    assert abs(ours.t[-1] - 1.0) < 1e-3


def test_fdyn_default_is_this_step_and_agrees_with_scipys():
    p = rtb.models.DH.Puma560().nofriction()
    ours = p.fdyn(2.0, p.qn, qd0=np.full(6, 0.3))
    ref = p.fdyn(2.0, p.qn, qd0=np.full(6, 0.3), solver=RK45)
    assert len(ours.t) == len(ref.t) > 5
    np.testing.assert_allclose(ours.t, ref.t, rtol=1e-10)
    np.testing.assert_allclose(ours.q, ref.q, atol=1e-9)
    np.testing.assert_allclose(ours.qd, ref.qd, atol=1e-9)
    on_grid = p.fdyn(2.0, p.qn, qd0=np.full(6, 0.3), dt=0.1)
    grid_ref = p.fdyn(2.0, p.qn, qd0=np.full(6, 0.3), dt=0.1, solver=RK45)
    np.testing.assert_allclose(on_grid.q, grid_ref.q, atol=1e-9)
