"""Convergence-study helpers shared by the study scripts."""
import numpy as np


def observed_orders(h, error):
    """Observed orders log(e_k/e_{k+1}) / log(h_k/h_{k+1}) between successive refinements."""
    h = np.asarray(h, dtype=float)
    e = np.asarray(error, dtype=float)
    if h.shape != e.shape or h.ndim != 1 or h.size < 2:
        raise ValueError("h and error must be 1-D arrays of equal length >= 2")
    if np.any(h <= 0) or np.any(e <= 0):
        raise ValueError("h and error must be positive")
    return np.log(e[:-1] / e[1:]) / np.log(h[:-1] / h[1:])


def fitted_order(h, error):
    """Least-squares slope of log(error) against log(h): one order for a whole study."""
    h = np.asarray(h, dtype=float)
    e = np.asarray(error, dtype=float)
    slope, _ = np.polyfit(np.log(h), np.log(e), 1)
    return slope
