"""The Contensou–Zhuravlev law inside MuJoCo: a ball sliding and spinning on a plane.

Optional: needs the extra ``mujoco`` (``pip install "contensou-sym[mujoco]"``); :mod:`mujoco` is
imported inside the functions that run a model, never at import of this module or of the package.

Three pieces.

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

**The law driving a contact** (:class:`LawContact`).  MuJoCo keeps the ball–plane pair at
``condim`` 1 (frictionless: it computes the normal force N only); the friction force and pivoting
moment of :func:`contensou_sym.numeric.contact_friction` are added each step as a generalised
force, ``mjData.qfrc_applied`` through ``mj_applyFT`` at the contact point (a force at a point
plus a torque about the normal, mapped by the body's Jacobian: exactly the wrench the law
describes, whatever the body's frame).  The ball's free joint has its angular velocity in the body
frame; ``mj_applyFT`` maps a world-frame torque into it.  ``qfrc_applied`` is chosen over ``mjcb_passive`` (a
process-wide C callback, so it would act on every model in the process and re-enter Python once
per integrator stage) and over ``xfrc_applied`` (a wrench at the body's centre of mass, so the
moment of the contact force about it would have to be formed by hand).  With MuJoCo's default
semi-implicit Euler integrator a force held over the step is what ``mjcb_passive`` would add.

The law is applied *implicitly* (backward Euler in the contact velocities): an explicit force
F(k) with k = v/(ε|ω|) is stiff near the end of slip (dF/dv = (3π/8) N f/(ε|ω|) grows without
bound as ω → 0) and chatters at any practical step.  With s, w the slip speed and spin at the
start of the step, a and b the contact's mobilities along the slip and about the normal
(from A = J M⁻¹ Jᵀ, MuJoCo's ``mj_jac`` and ``mj_solveM``), P = h a N f and Q = h b N f ε, the
end-of-step velocities solve

    s⁺ = s − P F(k),   w⁺ = w − Q M(k),   k = s⁺/(ε w⁺),

one equation in k, g(k) = ε k w⁺(k) − s⁺(k) = 0, with g increasing wherever w⁺ ≥ 0 (F increases,
M decreases): a unique root, found by bracketing in ln k.  If no root with s⁺, w⁺ > 0 exists, the
required (s/P, w/Q) lies under the law's (F(k), M(k)) curve and the contact sticks (s⁺ = w⁺ = 0,
the force that stops it).  The wrench applied is then −N f F(k) t and −N f ε M(k) n sign ω,
which is ``contact_friction(s⁺ t, ±w⁺, ε, N, f, law=..., at_rest="zero")`` (the same kernels;
``tests/test_mujoco.py`` compares them), formed from the root's F, M instead of a second call.  The slip direction t and the sense of spin are those at the start of
the step (for the ball both are constant: eq. (2.6) has dα/dτ = 0).

Each step runs ``mj_step1`` (kinematics, contacts, velocities of the current state), then
:meth:`LawContact.apply`, then ``mj_step2`` (constraint forces, integration): the contact point,
the Jacobian and the body's orientation are those of the state the velocities belong to.  After
a whole ``mj_step`` they would be those of the state before, and a ball spinning at ω would see
the wrench turned by ω h about the normal (0.2 rad at 100 rad/s and h = 2 ms: the slip direction
then drifts, which the law's dα/dτ = 0 forbids).

N lags one step: MuJoCo computes the normal force in ``mj_step2``, after the wrench is set, so
step n uses the contact force of step n − 1 (``mj_contactForce`` after ``mj_step2``; before the
first step an ``mj_forward``).  On a level plane the friction is tangential and leaves N = mg
unchanged; the scene lets the ball settle into the soft contact before it is launched, so the lag
only repeats the steady value (measured: N = mg to 5 digits during the run).

**The Hertz contact radius** (:func:`hertz_radius`): ε = (3 N R/(4 E*))^(1/3),
1/E* = (1 − ν_1²)/E_1 + (1 − ν_2²)/E_2 (ball on a flat).

The scene (:func:`ball_scene`) ships as ``data/ball_scene.xml``; :func:`comparison` runs every row
of the comparison (the package's float64 exact solution, MuJoCo driven by the exact and the Padé
law, MuJoCo's own friction with condim 3, 4, 6, both cones, default and tightened solver
parameters, torsional coefficient from :func:`torsional_coefficient` and as the patch diameter).

Units SI.  The package's sphere solution lives in τ = (3πNf/(2m)) t (so t = 2τ/(3π f g) here),
u = R|ω_z|, μ = ε/R (:mod:`contensou_sym.numeric.sphere`).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from importlib import resources
from typing import Any
from xml.etree import ElementTree

import numpy as np

from ..base.args import choice, integer, real
from ..numeric import force_pade, friction, moment, moment_pade

__all__ = ["torsional_coefficient", "hertz_radius", "pivot_moment_ratio", "implicit_step", "LawContact",
           "SceneResult", "ball_scene", "package_solution", "comparison", "ROWS", "STOP_FRACTION",
           "require_mujoco"]

#: A speed counts as stopped below this fraction of its start (spin: |ω_z|; slip: |v|).
STOP_FRACTION = 1e-3
G = 9.81
STEEL_DENSITY = 7800.0
TIGHT_SOLREF = (0.004, 1.0)     # timeconst ≥ 2 h at the default h = 2 ms (MuJoCo's floor)
TIGHT_IMPRATIO = 10.0
_LN_K_RANGE = (-60.0, 60.0)     # F(e^-60) ≈ 1e-26, 1 − F(e^60) ≈ 1e-53: the ends of the law
_GRID = 16                      # points per bracketing grid of ln k
_WARM = 0.25                    # half-width of the first grid around the previous step's ln k
_Z_TOL = 4e-3                   # bracket width in ln k before the final linear interpolation
                                # (its error ≈ width²/8 · |g''/g'| ≲ 1e-6 in ln k)


def require_mujoco() -> Any:
    """The :mod:`mujoco` module, or ``ModuleNotFoundError`` with the one line that says how to get it."""
    try:
        import mujoco
    except ModuleNotFoundError:
        raise ModuleNotFoundError(
            'contensou_sym.mujoco needs MuJoCo: pip install "contensou-sym[mujoco]"') from None
    return mujoco


# ------------------------------------------------------------------ parameters ------------------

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
    EE = real("E", E, positive=True)
    vv = real("nu", nu, nonnegative=True, maximum=0.5)
    E2_ = EE if E2 is None else real("E2", E2, positive=True)
    v2_ = vv if nu2 is None else real("nu2", nu2, nonnegative=True, maximum=0.5)
    e_star = 1.0 / ((1 - vv * vv) / EE + (1 - v2_ * v2_) / E2_)
    return (3.0 * NN * RR / (4.0 * e_star)) ** (1.0 / 3.0)


# ------------------------------------------------------------------ the law as a MuJoCo contact --

def _law_functions(law: Any):
    """(F(k), M(k)) on arrays for ``law`` = "exact", "pade" or an object with force/moment."""
    if isinstance(law, str):
        choice("law", law, ("exact", "pade"))
        if law == "exact":
            return friction
        return lambda k: (force_pade(k), moment_pade(k))
    if not (callable(getattr(law, "force", None)) and callable(getattr(law, "moment", None))):
        raise ValueError(f"law must be 'exact', 'pade' or an object with force(k) and moment(k), got {law!r}")
    return lambda k: (law.force(k), law.moment(k))


def implicit_step(s: float, w: float, P: float, Q: float, eps: float, law: Any = "exact",
                  z_guess: float | None = None) -> tuple[float, float, float, float, float]:
    """End-of-step (s⁺, w⁺, F_eff, M_eff, ln k⁺) of the backward-Euler friction step (module docstring).

    s, w ≥ 0 slip speed and spin magnitude now; P, Q > 0 the velocity changes per unit F and M
    over the step.  F_eff = (s − s⁺)/P, M_eff = (w − w⁺)/Q are the dimensionless force and
    moment applied: F(k⁺), M(k⁺) of the law when sliding, inside the rest set when it sticks.
    The root of g(z) = ε e^z w⁺ − s⁺ in z = ln k is bracketed on grids of :data:`_GRID` points
    (first around ``z_guess``, the previous step's root, if given), then interpolated linearly.
    """
    FM = _law_functions(law)
    if s <= 0.0 and w <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, -math.inf
    if s <= 0.0:                                   # pure pivot: k = 0, F = 0
        m0 = float(FM(np.zeros(1))[1][0])
        wp = max(w - Q * m0, 0.0)
        return 0.0, wp, 0.0, (w - wp) / Q, -math.inf
    if w <= 0.0:                                   # pure slide: k = ∞, F = 1, M = 0
        sp = max(s - P, 0.0)
        return sp, 0.0, (s - sp) / P, 0.0, math.inf

    def g_on(z: np.ndarray):
        F, M = FM(np.exp(z))
        sp, wp = s - P * np.asarray(F), w - Q * np.asarray(M)
        return np.where(wp >= 0, eps * np.exp(z) * wp - sp, -np.inf), sp, wp

    full = _LN_K_RANGE
    lo, hi = full
    ends = None                                    # (g, s⁺, w⁺) at the bracket's ends, if known
    if z_guess is not None and full[0] < z_guess < full[1]:
        z = np.linspace(z_guess - _WARM, z_guess + _WARM, _GRID)
        g, sp, wp = g_on(z)
        if g[0] <= 0 < g[-1]:
            i = int(np.searchsorted(g > 0, True))
            lo, hi = z[i - 1], z[i]
            ends = (g[i - 1:i + 1], sp[i - 1:i + 1], wp[i - 1:i + 1])
    rounds = 0
    while hi - lo > _Z_TOL and rounds < 12:
        z = np.linspace(lo, hi, _GRID)
        g, sp, wp = g_on(z)
        rounds += 1
        i = int(np.searchsorted(g > 0, True))      # first grid point past the root (g increasing)
        if i == 0:
            hi, ends = lo, None                    # root at or below the lower end
            break
        if i == _GRID:
            lo, ends = hi, None                    # root at or above the upper end
            break
        lo, hi = z[i - 1], z[i]
        ends = (g[i - 1:i + 1], sp[i - 1:i + 1], wp[i - 1:i + 1])
    if lo < hi:
        g, sp, wp = ends if ends is not None else g_on(np.array([lo, hi]))
        zr = hi if not np.isfinite(g[0]) else lo + (hi - lo) * (-g[0]) / (g[1] - g[0])
    else:
        zr = lo
    F, M = FM(np.array([math.exp(zr)]))
    F, M = float(F[0]), float(M[0])
    sp, wp = s - P * F, w - Q * M
    if sp <= 0 or wp <= 0:                          # no root with both positive: the contact sticks
        return 0.0, 0.0, s / P, w / Q, zr
    return sp, wp, F, M, zr


class LawContact:
    """Drives the contacts between geom ``body_geom`` and the rest with the law (class docstring of
    the module): call :meth:`apply` before each ``mj_step``, :meth:`after_step` after it.

    ``eps`` contact radius, ``f`` friction coefficient, ``law`` "exact", "pade" or a law object
    (:func:`contensou_sym.numeric.law`); the geoms must be at ``condim`` 1.  ``substeps`` > 1
    splits the backward-Euler friction step into that many (the contact's velocities only; the
    mean force over the step is applied): the law's own time-discretisation error shrinks like
    h/substeps while MuJoCo keeps its step h.
    """

    def __init__(self, model: Any, data: Any, body_geom: str, eps: float, f: float, law: Any = "exact",
                 substeps: int = 1):
        mj = require_mujoco()
        self._mj, self.m, self.d = mj, model, data
        self.geom = mj.mj_name2id(model, mj.mjtObj.mjOBJ_GEOM, body_geom)
        if self.geom < 0:
            raise ValueError(f"body_geom must name a geom of the model, got {body_geom!r}")
        self.body = int(model.geom_bodyid[self.geom])
        self.eps = real("eps", eps, positive=True)
        self.f = real("f", f, nonnegative=True)
        self.law = law
        _law_functions(law)
        self.substeps = integer("substeps", substeps, minimum=1)
        self._law_name = law if isinstance(law, str) else None
        nv = model.nv
        self._jacp, self._jacr = np.zeros((3, nv)), np.zeros((3, nv))
        self._minvjt = np.zeros((4, nv))
        self._wrench = np.zeros(6)
        self.normal_force = None    # N of the last step (the one-step lag)
        self._z = math.nan          # ln k⁺ of the last step (warm start of the root search)
        self.last = None            # (s⁺, ω⁺, F, M) of the last step
        mj.mj_forward(model, data)
        self.after_step()

    def _contact(self) -> int | None:
        for i in range(self.d.ncon):
            c = self.d.contact[i]
            if self.geom in (c.geom1, c.geom2) and c.efc_address >= 0:
                return i
        return None

    def after_step(self) -> None:
        """Store the normal force MuJoCo computed in the step just taken (used at the next)."""
        i = self._contact()
        if i is None:
            self.normal_force = 0.0
            return
        self._mj.mj_contactForce(self.m, self.d, i, self._wrench)
        self.normal_force = float(self._wrench[0])

    def kinematics(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
        """(contact point, normal n, slip velocity (tangential, 3-vector), spin ω·n) of the body's
        material point at the contact, relative to the other geom (taken at rest), or None."""
        i = self._contact()
        if i is None:
            return None
        mj, m, d = self._mj, self.m, self.d
        c = d.contact[i]
        n = np.array(c.frame[:3])
        if c.geom1 == self.geom:     # the frame's normal points from geom1 to geom2
            n = -n
        p = np.array(c.pos)
        mj.mj_jac(m, d, self._jacp, self._jacr, p, self.body)
        v = self._jacp @ d.qvel
        vt = v - n * (n @ v)
        spin = float(n @ (self._jacr @ d.qvel))
        return p, n, vt, spin

    def apply(self) -> None:
        """Set ``qfrc_applied`` to the law's wrench for the coming step (backward Euler).

        Call it between ``mj_step1`` and ``mj_step2``: the contact, the Jacobian and the body's
        orientation must be those of the current state (after a full ``mj_step`` they are those
        of the state before it, and a body spinning at ω would see the wrench turned by ω h).
        """
        mj, m, d = self._mj, self.m, self.d
        d.qfrc_applied[:] = 0.0
        kin = self.kinematics()
        N = self.normal_force or 0.0
        if kin is None or N <= 0.0 or self.f == 0.0:
            return
        p, n, vt, spin = kin
        s = float(np.linalg.norm(vt))
        w = abs(spin)
        if s == 0.0 and w == 0.0:
            return
        t = vt / s if s > 0 else np.zeros(3)
        # mobilities a = tᵀ J_p M⁻¹ J_pᵀ t along the slip, b = nᵀ J_r M⁻¹ J_rᵀ n about the normal
        rows = np.stack([t @ self._jacp, n @ self._jacr])
        x = np.zeros((2, m.nv))
        mj.mj_solveM(m, d, x, rows)
        a, b = float(rows[0] @ x[0]), float(rows[1] @ x[1])
        h = m.opt.timestep
        P, Q = h * a * N * self.f, h * b * N * self.f * self.eps
        if s > 0 and P <= 0 or w > 0 and Q <= 0:
            return
        Ps, Qs = (P if P > 0 else 1.0) / self.substeps, (Q if Q > 0 else 1.0) / self.substeps
        sp, wp = s, w
        for _ in range(self.substeps):     # backward Euler on the contact's own velocities
            sp, wp, F_eff, M_eff, self._z = implicit_step(
                sp, wp, Ps, Qs, self.eps, self.law, self._z if math.isfinite(self._z) else None)
        if self.substeps > 1:              # the mean force and moment over the step
            F_eff, M_eff = (s - sp) / (Ps * self.substeps), (w - wp) / (Qs * self.substeps)
        sgn = math.copysign(1.0, spin)
        # F_eff, M_eff are the law's F(k⁺), M(k⁺) at the end-of-step velocities while it slides
        # (the same kernels as contact_friction(s⁺ t, ±w⁺, ε, N, f), which the tests compare),
        # and the force that stops the contact inside the law's rest set when it sticks
        fvec = -N * self.f * F_eff * t
        torque = -N * self.f * self.eps * M_eff * sgn * n
        self.last = (sp, sgn * wp, F_eff, M_eff)
        mj.mj_applyFT(m, d, fvec, torque, p, self.body, d.qfrc_applied)


# ------------------------------------------------------------------ the ball scene --------------

@dataclass(frozen=True)
class SceneResult:
    """One run of the ball scene (seconds, rad/s, m/s); a stop time is None if not reached."""

    row: str
    spin_stop_time: float | None
    slip_stop_time: float | None
    final_velocity: float
    steps: int
    seconds_per_step: float

    def as_dict(self) -> dict:
        return asdict(self)


def _scene_xml(R: float, f: float, condim: int, friction3: tuple[float, float, float],
               cone: str, timestep: float, solref: tuple[float, float] | None,
               impratio: float) -> str:
    text = resources.files("contensou_sym").joinpath("engines/data/ball_scene.xml").read_text()
    root = ElementTree.fromstring(text)
    opt = root.find("option")
    opt.set("timestep", repr(timestep))
    opt.set("cone", cone)
    opt.set("impratio", repr(impratio))
    opt.set("gravity", f"0 0 {-G!r}")
    body = root.find("worldbody/body")
    body.set("pos", f"0 0 {R!r}")
    for geom in root.iter("geom"):
        geom.set("condim", str(condim))
        geom.set("friction", " ".join(repr(x) for x in friction3))
        if solref is not None:
            geom.set("solref", " ".join(repr(x) for x in solref))
        if geom.get("name") == "ball":
            geom.set("size", repr(R))
    return ElementTree.tostring(root, encoding="unicode")


def _crossing(t1: float, y1: float, t2: float, y2: float, level: float) -> float:
    """The time where a speed falling from y1 (at t1) to y2 < level (at t2) crosses ``level``:
    linear in ln y between the two states (the decay is exponential at the end of slip)."""
    if not (y1 > level and y2 > 0 and math.isfinite(y1)):
        return t2
    return t1 + (t2 - t1) * math.log(y1 / level) / math.log(y1 / y2)


def ball_scene(R: float, eps: float, f: float, spin: float, slip: float, friction: Any = "exact", *,
               condim: int = 4, cone: str = "elliptic", solver: str = "default",
               torsion: str = "law", roll: float = 1e-4, timestep: float = 0.002,
               substeps: int = 1, t_max: float | None = None, settle: float = 0.3,
               row: str | None = None) -> SceneResult:
    """Run the ball scene: a homogeneous steel ball of radius R on a level plane, launched with spin
    ω_z = ``spin`` (rad/s) and slip ``slip`` (m/s, along x, no rolling: ẋ = slip, ω_x = ω_y = 0).
    A stop time is the first t with the speed below :data:`STOP_FRACTION` of its start, measured
    on the states of the steps (velocity of the ball's material point at the contact) and placed
    between the two states that bracket it, linearly in ln(speed).

    ``friction``: "exact" or "pade" (or a law object): MuJoCo at condim 1 driven by the law
    (:class:`LawContact`); "native": MuJoCo's own friction with ``condim`` 3, 4 or 6, ``cone``
    "elliptic" or "pyramidal", ``solver`` "default" (solref 0.02 1, impratio 1) or "tight"
    (solref 0.004 1, impratio 10), torsional coefficient by ``torsion`` ("law" or "diameter",
    :func:`torsional_coefficient`), rolling coefficient ``roll`` (condim 6).  The ball first
    settles on the plane at rest for ``settle`` seconds.  Runs until both speeds are below
    :data:`STOP_FRACTION` of their start and the rolling velocity has been measured, or ``t_max``
    (default: 3× the package's stop times + 1 s).  ``substeps``: of the law's friction step
    (:class:`LawContact`).
    """
    mj = require_mujoco()
    R_ = real("R", R, positive=True)
    e = real("eps", eps, positive=True)
    ff = real("f", f, positive=True)
    w0 = real("spin", spin, nonnegative=True)
    s0 = real("slip", slip, nonnegative=True)
    if w0 == 0 and s0 == 0:
        raise ValueError("spin and slip must not both be 0 (nothing to stop)")
    h = real("timestep", timestep, positive=True)
    choice("cone", cone, ("elliptic", "pyramidal"))
    choice("solver", solver, ("default", "tight"))
    native = isinstance(friction, str) and friction == "native"
    if native:
        if condim not in (3, 4, 6):
            raise ValueError(f"condim must be 3, 4 or 6, got {condim!r}")
        mu3 = torsional_coefficient(e, ff, reading=choice("torsion", torsion, ("law", "diameter")))
        fr = (ff, mu3, real("roll", roll, positive=True))
        cd = condim
    else:
        _law_functions(friction)
        fr, cd = (0.0, 0.0, 0.0), 1
    tight = solver == "tight"
    xml = _scene_xml(R_, ff, cd, fr, cone, h, TIGHT_SOLREF if tight else None,
                     TIGHT_IMPRATIO if tight else 1.0)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    for _ in range(int(round(settle / h))):   # into the soft contact's equilibrium, N = mg
        mj.mj_step(m, d)
    d.time = 0.0
    d.qvel[:] = 0.0
    d.qvel[0] = s0           # free joint: linear velocity (world), then angular (body frame)
    d.qvel[5] = w0           # the body frame is still aligned with the world after settling
    driver = None if native else LawContact(m, d, "ball", e, ff, friction, substeps=substeps)
    if t_max is None:
        pkg = package_solution(R_, e, ff, w0, s0)
        t_max = 3.0 * max(pkg.spin_stop_time, pkg.slip_stop_time) + 1.0
    n_max = int(math.ceil(t_max / h))
    t_spin = None if w0 > 0 else 0.0
    t_slip = None if s0 > 0 else 0.0
    bid = m.body("ball").id
    probe = driver or LawContact.__new__(LawContact)
    if native:   # the same kinematics for MuJoCo's own friction
        probe._mj, probe.m, probe.d = mj, m, d
        probe.geom, probe.body = m.geom("ball").id, bid
        probe._jacp, probe._jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    steps, after = 0, None
    prev = (0.0, w0, s0)
    t0 = time.perf_counter()
    while steps < n_max:
        mj.mj_step1(m, d)        # kinematics, contacts and velocities of the current state
        kin = probe.kinematics()
        if kin is None:
            wz, sv = float(d.qvel[3:6] @ d.xmat[bid].reshape(3, 3)[2]), math.inf
        else:
            wz, sv = kin[3], float(np.linalg.norm(kin[2]))
        if t_spin is None and abs(wz) < STOP_FRACTION * w0:
            t_spin = _crossing(prev[0], prev[1], d.time, abs(wz), STOP_FRACTION * w0)
        if t_slip is None and sv < STOP_FRACTION * s0:
            t_slip = _crossing(prev[0], prev[2], d.time, sv, STOP_FRACTION * s0)
        prev = (d.time, abs(wz), sv)
        if t_spin is not None and t_slip is not None:
            after = steps if after is None else after
            if steps - after >= int(round(0.05 / h)):
                break
        if driver is not None:
            driver.apply()       # the law's wrench from this state (qfrc_applied)
        mj.mj_step2(m, d)        # constraint forces (N) and the integration
        steps += 1
        if driver is not None:
            driver.after_step()
    cost = (time.perf_counter() - t0) / max(steps, 1)
    vfin = float(np.linalg.norm(d.qvel[0:2]))
    law_name = friction if isinstance(friction, str) else getattr(friction, "name", type(friction).__name__)
    name = row or (f"native c{condim} {cone} {solver} {torsion}" if native else f"MuJoCo + {law_name} law")
    return SceneResult(name, t_spin, t_slip, vfin, steps, cost)


# ------------------------------------------------------------------ the package's solution ------

def package_solution(R: float, eps: float, f: float, spin: float, slip: float,
                     law: Any = "exact") -> SceneResult:
    """The package's float64 solution of the same scene (:mod:`contensou_sym.numeric.sphere`):
    the first t with R|ω_z| < STOP_FRACTION·Rω_0 and v < STOP_FRACTION·v_0 (bisection on the
    monotone u(τ), v(τ) of :func:`~contensou_sym.numeric.trajectory`), t = 2τ/(3π f g), and the
    rolling speed after τ* from :func:`~contensou_sym.numeric.motion`."""
    from ..numeric import motion, stop_time, trajectory

    R_ = real("R", R, positive=True)
    mu = real("eps", eps, positive=True) / R_
    ff = real("f", f, positive=True)
    u0 = R_ * real("spin", spin, nonnegative=True)
    v0 = real("slip", slip, nonnegative=True)
    c = 3 * math.pi * ff * G / 2             # dτ/dt
    tstar = float(stop_time(mu, u0, v0, law=law))

    def first_below(which: int, start: float) -> float | None:
        if start == 0:
            return 0.0
        lo, hi = 0.0, tstar
        for _ in range(8):                   # 8 rounds of a 33-point grid: 2^-40 of τ*
            taus = np.linspace(lo, hi, 33)
            vals = np.asarray(trajectory(mu, u0, v0, taus, law=law))[which]
            i = int(np.argmax(vals < STOP_FRACTION * start))
            lo, hi = taus[max(i - 1, 0)], taus[i]
        return hi / c

    state0 = np.array([0.0, 0.0, spin, slip, 0.0, 0.0, 0.0]) / c   # d/dτ units
    mo = motion(mu, state0, tstar * 1.01, R=R_, law=law)
    vfin = float(np.hypot(mo.xdot, mo.ydot)) * c
    return SceneResult(f"package {law if isinstance(law, str) else 'law'} solution",
                       first_below(0, u0), first_below(1, v0), vfin, 0, 0.0)


#: The rows of the comparison: (label, keyword arguments of :func:`ball_scene`).
ROWS: tuple[tuple[str, dict], ...] = (
    ("MuJoCo + exact law", {"friction": "exact"}),
    ("MuJoCo + Pade law", {"friction": "pade"}),
    *((f"native condim 3, {cone}, {solver}", {"friction": "native", "condim": 3, "cone": cone,
                                                "solver": solver})
      for cone in ("elliptic", "pyramidal") for solver in ("default", "tight")),
    *((f"native condim {cd}, {cone}, {solver}, mu_spin {tor}",
       {"friction": "native", "condim": cd, "cone": cone, "solver": solver, "torsion": tor})
      for cd in (4, 6) for cone in ("elliptic", "pyramidal") for solver in ("default", "tight")
      for tor in ("law", "diameter")),
)


def comparison(R: float, eps: float, f: float, spin: float, slip: float, *,
               timestep: float = 0.002) -> list[SceneResult]:
    """Every row: the package's exact solution first, then :data:`ROWS` in order."""
    out = [package_solution(R, eps, f, spin, slip)]
    for label, kw in ROWS:
        out.append(ball_scene(R, eps, f, spin, slip, timestep=timestep, row=label, **kw))
    return out
