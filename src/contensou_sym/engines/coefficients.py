"""The parameters of a contact: MuJoCo's torsional coefficient matched to the law, and the Hertz radius.

**MuJoCo's own torsional friction, matched to the law** (:func:`torsional_coefficient`).  For
``condim`` 4 (and 6) a contact carries the force vector f = (f_n, f_t1, f_t2, f_s) in the contact
frame, f_s the torque about the normal, and MuJoCo's friction cones are (MuJoCo documentation,
*Computation → Friction cones*)

    elliptic   f_n ≥ 0,  f_n² ≥ f_t1²/μ_1² + f_t2²/μ_2² + f_s²/μ_3²,
    pyramidal  f = Σ_i w_i (n ± μ_i e_i),  w ≥ 0   (edges: normal plus one friction direction),

with μ_1 = μ_2 = the sliding coefficient f and μ_3 the *torsional* coefficient (a length; the
documentation reads it as "the diameter of the contact patch").  Pure pivoting (no slip: f_t = 0)
on the cone's boundary, which is where a spinning contact's friction saturates: the elliptic cone
gives |f_s| = μ_3 f_n, and so does the pyramid (all weight on the edges n ± μ_3 e_s).  The law's
pure-pivot moment is N f ε M(0), M(0) = 3π/16 (eq. 1.5 at k = 0), hence

    μ_3 = f ε M(0) = (3π/16) f ε ≈ 0.589 f ε                  (both cones, pure pivoting).

Read literally as the patch diameter, μ_3 = 2ε, the pivoting moment is 2/(f M(0)) ≈ 3.40/f times
the law's (11.3× at f = 0.3), and the spin stops that much earlier.  Away from pure pivoting
neither cone is the law: the elliptic cone couples slip and spin through a quadric, the pyramid
through a polytope; the law through F(k), M(k).

**The Hertz contact radius** (:func:`hertz_radius`, :class:`Hertz`):
ε = (3 N R*/(4 E*))^(1/3), 1/R* = 1/R_1 + 1/R_2 (a flat has 1/R = 0),
1/E* = (1 − ν_1²)/E_1 + (1 − ν_2²)/E_2.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..base.args import choice, real
from ..numeric import moment

__all__ = ["torsional_coefficient", "pivot_moment_ratio", "hertz_radius", "Hertz"]


def torsional_coefficient(eps: float, f: float, *, reading: str = "law") -> float:
    """MuJoCo's condim-4 torsional friction coefficient μ_3 (a length) for a contact of radius ε.

    ``reading="law"``: μ_3 = f ε M(0) = (3π/16) f ε, the value whose pure-pivoting moment μ_3 N
    (the boundary of MuJoCo's elliptic cone f_n² ≥ Σ f_i²/μ_i² at f_t = 0, and of its pyramidal
    cone, all weight on the edges n ± μ_3 e_s) is the law's N f ε M(0), eq. (1.5) at k = 0.
    M(0) is evaluated by the package's law (:func:`contensou_sym.numeric.moment`), not typed in.
    ``reading="diameter"``: μ_3 = 2ε, MuJoCo's documentation read literally (the diameter of the
    contact patch); its pivoting moment is :func:`pivot_moment_ratio` times the law's.
    """
    e = real("eps", eps, positive=True)
    ff = real("f", f, positive=True)
    choice("reading", reading, ("law", "diameter"))
    if reading == "diameter":
        return 2.0 * e
    return ff * e * float(moment(0.0))


def pivot_moment_ratio(f: float) -> float:
    """MuJoCo's pivoting moment with μ_3 = 2ε over the law's: 2/(f M(0)) = 32/(3π f)."""
    ff = real("f", f, positive=True)
    return 2.0 / (ff * float(moment(0.0)))


def hertz_radius(R: float, N: float, E: float, nu: float, E2: float | None = None,
                 nu2: float | None = None) -> float:
    """Hertz contact radius of a ball of radius R pressed with N on a flat: (3 N R/(4 E*))^(1/3),
    1/E* = (1 − ν²)/E + (1 − ν_2²)/E_2 (the flat of the ball's material unless E2, nu2 given)."""
    RR = real("R", R, positive=True)
    NN = real("N", N, positive=True)
    h = Hertz(E, nu, E2, nu2)
    return (3.0 * NN * RR * (h.compliance + h.partner_compliance) / 4.0) ** (1.0 / 3.0)


@dataclass(frozen=True)
class Hertz:
    """ε of every contact from its Hertz radius at its normal force (:class:`~.driver.LawContacts`
    ``eps=Hertz(...)``): Young's modulus ``E`` and Poisson's ratio ``nu`` of the driven geoms,
    ``E2``, ``nu2`` of the geoms they touch that are not driven (default: the same material)."""

    E: float
    nu: float
    E2: float | None = None
    nu2: float | None = None

    def __post_init__(self):
        E = real("E", self.E, positive=True)
        nu = real("nu", self.nu, nonnegative=True, maximum=0.5)
        object.__setattr__(self, "E", E)
        object.__setattr__(self, "nu", nu)
        object.__setattr__(self, "E2", E if self.E2 is None else real("E2", self.E2, positive=True))
        object.__setattr__(self, "nu2", nu if self.nu2 is None else
                           real("nu2", self.nu2, nonnegative=True, maximum=0.5))

    @property
    def compliance(self) -> float:
        """(1 − ν²)/E of the driven geoms."""
        return (1.0 - self.nu * self.nu) / self.E

    @property
    def partner_compliance(self) -> float:
        """(1 − ν_2²)/E_2 of the geoms that are not driven."""
        return (1.0 - self.nu2 * self.nu2) / self.E2
