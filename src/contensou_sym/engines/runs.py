"""Runs of the shipped scenes: balls sliding and spinning on a plane against the package's exact
solution, MuJoCo's own friction beside the law, and the break at pool.

:func:`balls_scene` launches balls on a plane (:func:`.scenes.balls_xml`), each with its own
(R, ε, f, spin, slip), and measures each ball's spin-stop and slip-stop time: the first t with the
speed below :data:`STOP_FRACTION` of its start, measured on the states of the steps (velocity of
the ball's material point at its contact, relative to the plane) and placed between the two
states that bracket it, linearly in ln(speed) (in the speed if it reached 0).  :func:`package_solution` is the package's float64
exact solution of one ball (:mod:`contensou_sym.numeric.sphere`: τ = (3πNf/(2m)) t, so
t = 2τ/(3π f g), u = R|ω_z|, μ = ε/R); :func:`comparison` runs every row of the one-ball table;
:func:`billiard_break` the break of ``data/billiard.xml`` with the law or with MuJoCo's cones.
Units SI.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import asdict, dataclass
from typing import Any, Sequence

import numpy as np

from ..base.args import choice, integer, real
from .coefficients import torsional_coefficient
from .driver import LawContacts, require_mujoco
from .implicit import law_code
from .scenes import G, ball_names, balls_xml, billiard_parameters, native_variant, scene

__all__ = ["STOP_FRACTION", "TIGHT_SOLREF", "TIGHT_IMPRATIO", "Ball", "SceneResult", "balls_scene",
           "ball_scene", "row_of_balls", "package_solution", "ROWS", "comparison", "BreakRun", "billiard_break",
           "billiard_contacts"]

#: A speed counts as stopped below this fraction of its start (spin: |ω_z|; slip: |v|).
STOP_FRACTION = 1e-3
TIGHT_SOLREF = (0.004, 1.0)     # timeconst ≥ 2 h at the default h = 2 ms (MuJoCo's floor)
TIGHT_IMPRATIO = 10.0


@dataclass(frozen=True)
class Ball:
    """A ball of radius R (m) with contact radius ε (m) and friction coefficient f on the plane,
    launched with spin ω_z (rad/s) and slip along x (m/s) without rolling."""

    R: float
    eps: float
    f: float
    spin: float
    slip: float

    def __post_init__(self):
        for name, kw in (("R", {"positive": True}), ("eps", {"positive": True}), ("f", {"positive": True}),
                         ("spin", {"nonnegative": True}), ("slip", {"nonnegative": True})):
            object.__setattr__(self, name, real(name, getattr(self, name), **kw))
        if self.spin == 0 and self.slip == 0:
            raise ValueError("spin and slip must not both be 0 (nothing to stop)")


@dataclass(frozen=True)
class SceneResult:
    """One run of a ball (seconds, rad/s, m/s); a stop time is None if not reached."""

    row: str
    spin_stop_time: float | None
    slip_stop_time: float | None
    final_velocity: float
    steps: int
    seconds_per_step: float

    def as_dict(self) -> dict:
        return asdict(self)


def _crossing(t1, y1, t2, y2, level):
    """The times where speeds falling from y1 (at t1) to y2 < level (at t2) cross ``level``:
    linear in ln y between the two states (the decay is exponential at the end of slip), or
    linear in y if the speed reached 0 (stopped within the step: a constant moment, as in pure
    pivoting, decelerates uniformly)."""
    ok = (y1 > level) & np.isfinite(y1)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(y2 > 0, t1 + (t2 - t1) * np.log(y1 / level) / np.log(y1 / y2),
                     t1 + (t2 - t1) * (y1 - level) / y1)
    return np.where(ok, t, t2)


class _Probe:
    """Slip speed and signed spin of each ball's material point at its contact with the plane,
    relative to the plane (the state after ``mj_step1``); no contact: slip ∞, spin ω_z."""

    def __init__(self, model: Any, data: Any, balls: Sequence[int], plane: int):
        self.d, self.plane = data, plane
        self.ball_of = np.full(model.ngeom, -1)
        self.ball_of[list(balls)] = np.arange(len(balls))
        self.bodies = model.geom_bodyid[list(balls)]
        adr = model.body_dofadr[self.bodies]
        self.lin = adr[:, None] + np.arange(3)
        self.ang = adr[:, None] + np.arange(3, 6)

    def __call__(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.d
        omega = np.einsum("nij,nj->ni", d.xmat[self.bodies].reshape(-1, 3, 3), d.qvel[self.ang])
        slip, spin = np.full(len(self.bodies), np.inf), omega[:, 2].copy()
        if d.ncon:
            c = d.contact
            g = np.asarray(c.geom)
            first = g[:, 0] == self.plane
            other = np.where(first, g[:, 1], np.where(g[:, 1] == self.plane, g[:, 0], -1))
            sel = (other >= 0) & (self.ball_of[np.maximum(other, 0)] >= 0)
            b = self.ball_of[other[sel]]
            n = np.asarray(c.frame)[sel, :3] * np.where(first[sel], 1.0, -1.0)[:, None]   # plane → ball
            v = d.qvel[self.lin[b]] + np.cross(omega[b], np.asarray(c.pos)[sel] - d.xpos[self.bodies[b]])
            vt = v - n * np.einsum("ni,ni->n", v, n)[:, None]
            slip[b] = np.linalg.norm(vt, axis=1)
            spin[b] = np.einsum("ni,ni->n", omega[b], n)
        return slip, spin


def row_of_balls(n: int) -> list[Ball]:
    """n balls (the 16-ball pattern repeated), ball i: R = 15, 20, 25, 30 mm by i mod 4,
    f = 0.2, 0.3, 0.4, 0.5 by ⌊i/4⌋ mod 4, ε = (3 + i mod 5) % of R, spin 60 + 6 (i mod 16)
    rad/s and slip 0.1 + 0.02 (i mod 16) m/s: each sliding and spinning, all different."""
    out = []
    for i in range(integer("n", n, minimum=1)):
        j = i % 16
        R = (0.015, 0.02, 0.025, 0.03)[j % 4]
        out.append(Ball(R, R * (3 + i % 5) / 100, (0.2, 0.3, 0.4, 0.5)[j // 4], 60.0 + 6 * j, 0.1 + 0.02 * j))
    return out


def balls_scene(balls: Sequence[Ball], friction: Any = "exact", *, condim: int = 4, cone: str = "elliptic",
                solver: str = "default", torsion: str = "law", roll: float = 1e-4,
                timestep: float = 0.002, substeps: int = 1, t_max: float | None = None,
                settle: float = 0.3, names: Sequence[str] | None = None,
                row: str | None = None) -> list[SceneResult]:
    """Run homogeneous steel balls on a level plane, each in its own lane (:func:`.scenes.balls_xml`),
    and return one :class:`SceneResult` per ball (module docstring for the stop times).

    ``friction``: "exact" or "pade" (or a law object): MuJoCo at condim 1 driven by the law
    (:class:`~.driver.LawContacts`, each ball with its own ε and f); "native": MuJoCo's own
    friction with ``condim`` 3, 4 or 6, ``cone`` "elliptic" or "pyramidal", ``solver`` "default"
    (solref 0.02 1, impratio 1) or "tight" (solref 0.004 1, impratio 10), torsional coefficient
    by ``torsion`` ("law" or "diameter", :func:`~.coefficients.torsional_coefficient`), rolling
    coefficient ``roll`` (condim 6).  The balls first settle on the plane at rest for ``settle``
    seconds.  Runs until every speed is below :data:`STOP_FRACTION` of its start and the rolling
    velocities have been measured, or ``t_max`` (default: 3× the package's longest stop time + 1 s).
    ``substeps``: of the law's friction step.  ``row``: the rows' label (default from the setup).
    """
    mj = require_mujoco()
    balls = list(balls)
    if not balls or not all(isinstance(b, Ball) for b in balls):
        raise ValueError("balls must be a non-empty sequence of Ball")
    h = real("timestep", timestep, positive=True)
    choice("cone", cone, ("elliptic", "pyramidal"))
    choice("solver", solver, ("default", "tight"))
    native = isinstance(friction, str) and friction == "native"
    if native:
        if condim not in (3, 4, 6):
            raise ValueError(f"condim must be 3, 4 or 6, got {condim!r}")
        reading = choice("torsion", torsion, ("law", "diameter"))
        rr = real("roll", roll, positive=True)
        fr = [(b.f, torsional_coefficient(b.eps, b.f, reading=reading), rr) for b in balls]
        cd = condim
    else:
        law_code(friction)
        fr, cd = None, 1
    tight = solver == "tight"
    names = [f"ball{i}" for i in range(len(balls))] if names is None else list(names)
    xml = balls_xml([b.R for b in balls], names=names, condim=cd, frictions=fr, cone=cone, timestep=h,
                    solref=TIGHT_SOLREF if tight else None, impratio=TIGHT_IMPRATIO if tight else 1.0)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    for _ in range(int(round(settle / h))):   # into the soft contact's equilibrium, N = mg
        mj.mj_step(m, d)
    d.time = 0.0
    d.qvel[:] = 0.0
    geoms = [m.geom(nm).id for nm in names]
    adr = m.body_dofadr[m.geom_bodyid[geoms]]
    w0 = np.array([b.spin for b in balls])
    s0 = np.array([b.slip for b in balls])
    d.qvel[adr] = s0         # free joint: linear velocity (world), then angular (body frame),
    d.qvel[adr + 5] = w0     # the body frame still aligned with the world after settling
    driver = None if native else LawContacts(
        m, d, names, eps=[b.eps for b in balls], f=[b.f for b in balls], law=friction, substeps=substeps)
    if t_max is None:
        t_max = 1.0 + 3.0 * max(max(p.spin_stop_time, p.slip_stop_time) for p in
                                (package_solution(b.R, b.eps, b.f, b.spin, b.slip) for b in balls))
    n_max = int(math.ceil(t_max / h))
    t_spin = np.where(w0 > 0, np.nan, 0.0)
    t_slip = np.where(s0 > 0, np.nan, 0.0)
    probe = _Probe(m, d, geoms, m.geom("plane").id)
    prev = (0.0, w0.copy(), s0.copy())
    steps, after = 0, None
    t0 = time.perf_counter()
    while steps < n_max:
        mj.mj_step1(m, d)        # kinematics, contacts and velocities of the current state
        sv, wz = probe()
        w = np.abs(wz)
        now = np.isnan(t_spin) & (w < STOP_FRACTION * w0)
        t_spin[now] = _crossing(prev[0], prev[1], d.time, w, STOP_FRACTION * w0)[now]
        now = np.isnan(t_slip) & (sv < STOP_FRACTION * s0)
        t_slip[now] = _crossing(prev[0], prev[2], d.time, sv, STOP_FRACTION * s0)[now]
        prev = (d.time, w, sv)
        if not (np.isnan(t_spin).any() or np.isnan(t_slip).any()):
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
    vfin = np.linalg.norm(d.qvel[adr[:, None] + np.arange(2)], axis=1)
    law_name = friction if isinstance(friction, str) else getattr(friction, "name", type(friction).__name__)
    label = row or (f"native c{condim} {cone} {solver} {torsion}" if native else f"MuJoCo + {law_name} law")
    return [SceneResult(label if len(balls) == 1 else f"{nm}: {label}",
                        None if math.isnan(ts) else float(ts), None if math.isnan(tv) else float(tv),
                        float(v), steps, cost)
            for nm, ts, tv, v in zip(names, t_spin, t_slip, vfin)]


def ball_scene(R: float, eps: float, f: float, spin: float, slip: float, friction: Any = "exact", *,
               condim: int = 4, cone: str = "elliptic", solver: str = "default",
               torsion: str = "law", roll: float = 1e-4, timestep: float = 0.002,
               substeps: int = 1, t_max: float | None = None, settle: float = 0.3,
               row: str | None = None) -> SceneResult:
    """One ball of :func:`balls_scene`, named ``ball`` (the scene of ``data/ball_scene.xml``):
    radius R, contact radius ε, friction coefficient f, launched with ω_z = ``spin`` (rad/s) and
    slip ``slip`` (m/s, along x, no rolling)."""
    return balls_scene([Ball(R, eps, f, spin, slip)], friction, condim=condim, cone=cone, solver=solver,
                       torsion=torsion, roll=roll, timestep=timestep, substeps=substeps, t_max=t_max,
                       settle=settle, names=["ball"], row=row)[0]


def package_solution(R: float, eps: float, f: float, spin: float, slip: float,
                     law: Any = "exact") -> SceneResult:
    """The package's float64 solution of one ball (:mod:`contensou_sym.numeric.sphere`):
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


# ------------------------------------------------------------------ the break at pool -----------

@dataclass(frozen=True)
class BreakRun:
    """A run of the break: ``times`` (s), each ball's position ``xy`` (times × balls × 2, m) and
    spin ``spin`` (ω_z, rad/s) at those times, ``names`` (cue ball first); ``cue`` the cue ball's
    (v_x, v_y, ω_z) at every step (steps + 1 × 3), ``timestep`` the step."""

    row: str
    names: tuple[str, ...]
    times: np.ndarray
    xy: np.ndarray
    spin: np.ndarray
    cue: np.ndarray
    timestep: float
    steps: int
    seconds_per_step: float

    def spin_stop_time(self, ball: int = 0) -> float | None:
        """The first recorded time after which |ω_z| of ``ball`` stays below STOP_FRACTION of
        its largest value (None if it does not)."""
        w = np.abs(self.spin[:, ball])
        above = np.nonzero(w >= STOP_FRACTION * w.max())[0]
        return None if above[-1] == len(w) - 1 else float(self.times[above[-1] + 1])

    def path_length(self) -> np.ndarray:
        """Each ball's distance travelled on the table (m)."""
        return np.linalg.norm(np.diff(self.xy, axis=0), axis=2).sum(axis=0)

    def first_impact(self) -> dict[str, float] | None:
        """The cue ball's first impact: from the first step whose velocity change exceeds
        0.05 m/s (the cloth's friction changes it by f g h ≈ 0.001 m/s a step) to the first after
        it below 0.005 m/s: its time ``t``, the side spin before and after (``spin_before``,
        ``spin_after``, rad/s) and the tangential over the normal impulse ``throw`` = |Δp_y|/|Δp_x|
        (the contact's effective friction coefficient; the break is head-on along x); None if the
        run ends first."""
        dv = np.linalg.norm(np.diff(self.cue[:, :2], axis=0), axis=1)
        start = int(np.argmax(dv > 0.05))
        end = start + int(np.argmax(dv[start:] < 0.005))
        if not dv[start] > 0.05 or end == start:
            return None
        before, after = self.cue[start], self.cue[end]
        dp = after[:2] - before[:2]
        return {"t": start * self.timestep, "spin_before": float(before[2]), "spin_after": float(after[2]),
                "throw": float(abs(dp[1]) / abs(dp[0]))}


def billiard_contacts(names: Sequence[str], p: dict[str, float]) -> tuple[dict, dict]:
    """(eps, f) of :class:`~.driver.LawContacts` for the billiard balls: each ball's cloth values,
    each pair of balls its ball-on-ball values."""
    eps: dict[Any, float] = {n: p["eps_cloth"] for n in names}
    f: dict[Any, float] = {n: p["f_cloth"] for n in names}
    for a, b in itertools.combinations(names, 2):
        eps[(a, b)], f[(a, b)] = p["eps_ball"], p["f_ball"]
    return eps, f


def billiard_break(friction: Any = "exact", *, cone: str = "elliptic", t_end: float = 4.0,
                   every: float = 0.01, settle: float = 0.1, offset: float = 0.0) -> BreakRun:
    """The break of ``data/billiard.xml``: the balls settle at rest for ``settle`` s, then get the
    velocities of keyframe "break" (the cue ball moved ``offset`` m sideways, along y, first: a
    break is chaotic, and a small offset shows how much of a difference between two runs is
    chaos); recorded every ``every`` s up to ``t_end`` s.  ``friction``:
    "exact", "pade" or a law object (:class:`~.driver.LawContacts` with the scene's
    :func:`~.scenes.billiard_parameters`), or "native": MuJoCo's condim-4 ``cone`` with the same f
    and the torsional coefficient of the law (:func:`~.scenes.native_variant`)."""
    mj = require_mujoco()
    te = real("t_end", t_end, positive=True)
    dt = real("every", every, positive=True)
    dy = real("offset", offset)
    native = isinstance(friction, str) and friction == "native"
    xml = scene("billiard")
    if native:
        xml = native_variant(xml, 4, cone)
    else:
        law_code(friction)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    names = ball_names(xml)
    key = m.key("break").id
    mj.mj_resetDataKeyframe(m, d, key)
    d.qpos[m.jnt_qposadr[m.body_jntadr[m.body(names[0]).id]] + 1] += dy
    d.qvel[:] = 0.0
    h = m.opt.timestep
    for _ in range(int(round(settle / h))):
        mj.mj_step(m, d)
    d.time = 0.0
    d.qvel[:] = m.key_qvel[key]
    driver = None
    if not native:
        eps, f = billiard_contacts(names, billiard_parameters(xml))
        driver = LawContacts(m, d, names, eps=eps, f=f, law=friction)
    bodies = m.geom_bodyid[[m.geom(nm).id for nm in names]]
    ang = m.body_dofadr[bodies][:, None] + np.arange(3, 6)
    n_steps = int(math.ceil(te / h))
    stride = max(1, int(round(dt / h)))
    times, xy, spin = [], [], []
    cue = np.zeros((n_steps + 1, 3))
    lin0 = m.body_dofadr[bodies[0]]
    t0 = time.perf_counter()
    for i in range(n_steps + 1):
        cue[i, :2] = d.qvel[lin0:lin0 + 2]
        cue[i, 2] = d.xmat[bodies[0]][6:9] @ d.qvel[lin0 + 3:lin0 + 6]
        if i % stride == 0:
            times.append(d.time)
            xy.append(d.xpos[bodies, :2].copy())
            spin.append(np.einsum("nj,nj->n", d.xmat[bodies].reshape(-1, 3, 3)[:, 2, :], d.qvel[ang]))
        if i == n_steps:
            break
        if driver is None:
            mj.mj_step(m, d)
        else:
            driver.step()
    cost = (time.perf_counter() - t0) / n_steps
    law_name = friction if isinstance(friction, str) else getattr(friction, "name", type(friction).__name__)
    row = f"native condim 4, {cone}" if native else f"MuJoCo + {law_name} law"
    if dy:
        row += f", cue ball {dy:g} m aside"
    return BreakRun(row, tuple(names), np.array(times), np.array(xy), np.array(spin), cue, h, n_steps, cost)
