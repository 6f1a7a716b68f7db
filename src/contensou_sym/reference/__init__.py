"""First-principles reference values in mpmath, at any precision.

Nothing here comes from the derivation: this package imports no SymPy and no other module of
the package.  It integrates the *model* numerically — the Hertz (or, with ``pressure="uniform"``,
the uniform) pressure times Coulomb's
elementary force, summed over the contact disk by 2-D tanh-sinh quadrature — so agreement
with the closed forms of :mod:`contensou_sym.contact` is evidence, not a formula checked
against itself.

The rolling sphere of section 2 (:func:`stop_time`, :func:`trajectory`) is integrated under the
exact law with F and M from the same model (a 1-D θ-quadrature of the chord moments, checked
against the 2-D one), or under the Padé fits (1.4)/(1.6) with ``law="pade"``; under the fits
also its slip distance ∫ v dτ (:func:`slip_distance`).

Precision is only ever set locally (``mp.workdps``); every public function takes ``dps``
(an integer ≥ 15) and returns mpmath numbers rounded to that many digits.  Bad input raises
``ValueError`` naming the argument; a quadrature that does not converge raises
:class:`QuadratureError` rather than return a poor value.
"""


from __future__ import annotations

from .errors import QuadratureError
from .law import force, moment, moment_about_ic, normal_load, transverse_force
from .sphere import (slip_distance, sphere_slip_distance, sphere_stop_time, sphere_trajectory, stop_time,
                     trajectory)

__all__ = ["QuadratureError", "force", "transverse_force", "moment", "moment_about_ic", "normal_load",
           "sphere_stop_time", "sphere_trajectory", "sphere_slip_distance", "stop_time", "trajectory",
           "slip_distance"]
