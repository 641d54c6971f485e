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


def extrapolated_fit(h, values, orders=(0.2, 8.0)):
    """Fits values = v0 + C h^p without a reference solution (three or more mesh sizes): the
    order p, the limit v0 and C, least squares over p in `orders`. With three sizes it is the
    classical Richardson estimate; more sizes check it. Raises if successive differences
    change sign (no single power law)."""
    h = np.asarray(h, dtype=float)
    v = np.asarray(values, dtype=float)
    if h.shape != v.shape or h.ndim != 1 or h.size < 3:
        raise ValueError("h and values must be 1-D arrays of equal length >= 3")
    if np.any(h <= 0) or len(set(h)) != h.size:
        raise ValueError("h must be positive and distinct")
    order = np.argsort(-h)
    d = np.diff(v[order])
    if np.any(d == 0) or np.any(np.sign(d) != np.sign(d[0])):
        raise ValueError("the differences between successive mesh sizes change sign: no single power law")

    def fit(p):
        a = np.column_stack([np.ones_like(h), h**p])
        coef, *_ = np.linalg.lstsq(a, v, rcond=None)
        return float(np.sum((a @ coef - v) ** 2)), coef

    # A dense scan finds the basin (the residual is not convex in p), a golden section refines it.
    grid = np.linspace(*orders, 400)
    k = int(np.argmin([fit(p)[0] for p in grid]))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    g = (np.sqrt(5) - 1) / 2
    for _ in range(80):
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        if fit(a)[0] < fit(b)[0]:
            hi = b
        else:
            lo = a
    p = (lo + hi) / 2
    _, (v0, c) = fit(p)
    return float(p), float(v0), float(c)
