"""Newton's method with a forward-difference Jacobian and backtracking (a numerical method for
the equilibria of heliflight.autorotation and heliflight.ground; no physics)."""

import numpy as np

DIFFERENCE_STEP = 1e-7  # relative, as heliflight.trim's


def newton(residual, z, tolerance, max_iterations=60, on_step=None):
    """(z, residual at z, largest |residual|) after Newton steps on ``residual(z)`` (a vector of
    scaled equations; least squares if not square) until the largest |residual| is below
    ``tolerance``, a step cannot reduce it, or ``max_iterations``; the caller checks the norm.
    ``on_step(z, norm)``, if given, is called after each accepted step."""
    z = np.asarray(z, dtype=float).copy()
    r = residual(z)
    norm = np.max(np.abs(r))
    for _ in range(max_iterations):
        if norm < tolerance:
            break
        jacobian = np.empty((r.size, z.size))
        for j in range(z.size):
            step = DIFFERENCE_STEP * max(1.0, abs(z[j]))
            moved = z.copy()
            moved[j] += step
            jacobian[:, j] = (residual(moved) - r) / step
        step = np.linalg.lstsq(jacobian, r, rcond=None)[0]
        fraction = 1.0
        for _ in range(20):  # backtracking: the first step that reduces the residual
            trial = z - fraction * step
            r_trial = residual(trial)
            if np.all(np.isfinite(r_trial)) and np.max(np.abs(r_trial)) < norm:
                break
            fraction /= 2
        else:
            break
        z, r, norm = trial, r_trial, np.max(np.abs(r_trial))
        if on_step is not None:
            on_step(z, norm)
    return z, r, norm
