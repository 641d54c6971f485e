import numpy as np
import pytest

from activesurf.convergence import fitted_order, observed_orders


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
