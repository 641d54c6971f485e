import numpy as np
import pytest

from activesurf.convergence import extrapolated_fit, fitted_order, observed_orders


def test_observed_orders_recover_an_exact_power_law():
    h = np.array([0.4, 0.2, 0.1, 0.05])
    e = 3.0 * h**2.5
    assert np.allclose(observed_orders(h, e), 2.5)
    assert fitted_order(h, e) == pytest.approx(2.5)


def test_observed_orders_see_a_change_of_rate():
    h = np.array([0.4, 0.2, 0.1])
    e = h**2 + 1e-2  # saturates: the second order is lower
    p = observed_orders(h, e)
    assert p[1] < p[0] < 2


def test_bad_input_is_rejected():
    with pytest.raises(ValueError):
        observed_orders([0.1], [1.0])
    with pytest.raises(ValueError):
        observed_orders([0.1, 0.05], [1.0, 0.0])


def test_extrapolated_fit_recovers_order_and_limit_without_a_reference():
    h = np.array([0.3, 0.15, 0.075])
    p, v0, c = extrapolated_fit(h, 1.875 - 0.2 * h**3)
    assert p == pytest.approx(3.0, abs=1e-6) and v0 == pytest.approx(1.875, abs=1e-9) and c == pytest.approx(-0.2, rel=1e-5)
    # Four sizes, not halving, second order from above.
    h = np.array([0.31, 0.16, 0.077, 0.04])
    p, v0, _ = extrapolated_fit(h, 2.0 + 0.5 * h**2)
    assert p == pytest.approx(2.0, abs=1e-6) and v0 == pytest.approx(2.0, abs=1e-9)


def test_extrapolated_fit_refuses_what_is_no_power_law():
    with pytest.raises(ValueError, match="change sign"):
        extrapolated_fit([0.3, 0.15, 0.075], [1.0, 1.1, 1.05])
    with pytest.raises(ValueError):
        extrapolated_fit([0.3, 0.15], [1.0, 1.1])
