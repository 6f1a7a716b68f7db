"""The error sweeps that bound the slip-phase models of :func:`contensou_sym.numeric.slip_model`.

Each candidate's error against the float64 exact-law quadrature depends on (μ, k_0 = v_0/(μu_0))
only (the similarity (u, v, τ) → λ(u, v, τ) of (2.6)), so one sweep over a grid of (μ, k_0), with
both axes, gives for each grid value μ_j the largest error over μ ≤ μ_j.  Two errors are swept:

* the slip time, |τ*_model/τ*_exact − 1|, on 161 values of k_0 in [1e−6, 1e14];
* the trajectory, max_τ max(|u_model − u|, |v_model − v|)/max(u_0, v_0), at the times
  τ = s·τ*_exact, s in :data:`TAU_FRACTIONS`, on 21 values of k_0 (one a decade).

Two kinds of numbers come out, and they are kept apart:

* the grids (:data:`MU_GRID`, :data:`K0_GRID`) are decimal powers 10^(n/8) computed in mpmath and
  rounded once, and the swept laws are read from the committed ladder: the generated module
  ``numeric/_slip_model_generated.py`` (:func:`build_module`) is the same text on every machine;
* the bounds are *measured*: float64 kernels run on this machine's libm and SIMD units, so their
  last bits differ between machines.  They live in ``numeric/_slip_model_measured.py``, written
  by ``python -m contensou_sym.generate.model_choice`` as :data:`MARGIN` × the largest error + :data:`FLOOR`,
  rounded up to two significant digits, and checked as a property (:func:`data_problems`): on a
  fresh sweep every committed bound b and the error e it covers satisfy
  e ≤ b ≤ :data:`LOOSENESS` · (MARGIN · e + FLOOR).

The rational laws in the sweep are the minimax rungs of the ladder, degree by degree
(force minimax[n/n] with moment minimax[n−1/n]).
"""

from __future__ import annotations

import platform
from decimal import ROUND_CEILING, Decimal
from pathlib import Path

import mpmath
import numpy as np

from ..base.store import stored

__all__ = ["MU_GRID", "K0_GRID", "TRAJECTORY_K0_GRID", "TAU_FRACTIONS", "MARGIN", "FLOOR", "LOOSENESS",
           "decimal_powers", "ladder_pairs", "sweep", "trajectory_sweep", "measured_bounds", "bound_of",
           "build_module", "data_source", "committed_data_source", "data_problems", "write_data"]

#: a bound is MARGIN × the largest error seen + FLOOR (the exact-law quadrature's own bound) ...
MARGIN, FLOOR = Decimal("1.25"), Decimal("1e-13")
#: ... rounded up to two digits; a committed bound more than LOOSENESS × that is stale
LOOSENESS = Decimal("1.5")

DATA_PATH = Path(__file__).resolve().parents[1] / "numeric" / "_slip_model_measured.py"


def decimal_powers(lo: int, hi: int, per_decade: int) -> tuple[float, ...]:
    """10^(j/per_decade) for j = lo·per_decade … hi·per_decade, each the float64 nearest to a
    60-digit mpmath value (exact powers of ten are exact decimal literals, rounded once).

    >>> decimal_powers(0, 1, 4)
    (1.0, 1.7782794100389228, 3.1622776601683795, 5.623413251903491, 10.0)
    """
    with mpmath.workdps(60):
        return tuple(float(Decimal(1).scaleb(j // per_decade)) if j % per_decade == 0 else
                     float(mpmath.power(10, mpmath.mpf(j) / per_decade))
                     for j in range(lo * per_decade, hi * per_decade + 1))


MU_GRID = decimal_powers(-4, 0, 8)
K0_GRID = decimal_powers(-6, 14, 8)
TRAJECTORY_K0_GRID = decimal_powers(-6, 14, 1)
#: τ/τ*_exact at which the trajectories are compared (beyond 1 both models have stopped or not)
TAU_FRACTIONS = tuple(j / 32 for j in range(0, 33)) + (1.125, 1.25)


def ladder_pairs() -> list[tuple[str, str]]:
    """(force key, moment key) of the minimax rungs of equal degree n in the committed ladder.

    >>> ladder_pairs()[0]
    ('force:minimax:2', 'moment:minimax:2')
    """
    from ..numeric.laws import ladder

    moment = {r.n: r.key for r in ladder("moment") if r.key.split(":")[1] == "minimax"}
    return [(r.key, moment[r.n]) for r in ladder("force") if r.key.split(":")[1] == "minimax" and r.n in moment]


def _points(mus, k0s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(μ, u0, v0) of every (μ, k0) pair, with both axes (k0 = 0 and k0 = ∞) for each μ."""
    m = np.repeat(np.asarray(mus), len(k0s) + 2)
    k0 = np.tile(np.concatenate([[0.0], k0s, [np.inf]]), len(mus))
    u0 = np.where(np.isinf(k0), 0.0, 1.0)
    v0 = np.where(np.isinf(k0), 1.0, m * np.where(np.isinf(k0), 0.0, k0))
    return m, u0, v0


def sweep(stop_time, mus=MU_GRID, k0s=K0_GRID) -> np.ndarray:
    """Largest relative τ* error of ``stop_time(mu, u0, v0)`` against the exact-law quadrature at
    each μ (over k_0 in ``k0s`` and both axes).

    >>> from contensou_sym.numeric import sphere
    >>> errors = sweep(lambda mu, u0, v0: sphere.stop_time(mu, u0, v0, law="pade"), mus=(0.01, 0.1), k0s=(0.1, 1.0, 10.0))
    >>> [f"{e:.4g}" for e in errors]           # the Padé law's τ* against the exact law's, per μ
    ['0.0001289', '0.01242']
    """
    from ..numeric import sphere

    m, u0, v0 = _points(mus, k0s)
    exact = sphere.stop_time(m, u0, v0, law="exact")
    err = np.abs(np.asarray(stop_time(m, u0, v0)) / exact - 1)
    return err.reshape(len(mus), -1).max(axis=1)


def trajectory_sweep(trajectory, mus=MU_GRID, k0s=TRAJECTORY_K0_GRID, fractions=TAU_FRACTIONS,
                     scalar: bool = False) -> np.ndarray:
    """Largest trajectory error of ``trajectory(mu, u0, v0, tau)`` against the exact-law
    quadrature at each μ: max over k_0, both axes and τ = s·τ*_exact of
    max(|Δu|, |Δv|)/max(u_0, v_0).  ``scalar``: the model takes scalar μ, u0, v0 (τ an array).

    >>> from contensou_sym.numeric import sphere
    >>> errors = trajectory_sweep(lambda mu, u0, v0, tau: sphere.trajectory(mu, u0, v0, tau, law="pade"),
    ...                           mus=(0.01, 0.1), k0s=(1.0,), fractions=(0.0, 0.5, 1.0))
    >>> [f"{e:.4g}" for e in errors]
    ['5.497e-05', '0.005493']
    """
    from ..numeric import sphere

    m, u0, v0 = _points(mus, k0s)
    tau = sphere.stop_time(m, u0, v0, law="exact")[:, None] * np.asarray(fractions)[None, :]
    M, U, V = (np.broadcast_to(a[:, None], tau.shape) for a in (m, u0, v0))
    ue, ve = sphere.trajectory(M, U, V, tau, law="exact")
    if scalar:
        pairs = [trajectory(float(a), float(b), float(c), t) for a, b, c, t in zip(m, u0, v0, tau)]
        um, vm = np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])
    else:
        um, vm = (np.asarray(x) for x in trajectory(M, U, V, tau))
    err = np.maximum(np.abs(um - ue), np.abs(vm - ve)).max(axis=1) / np.maximum(u0, v0)
    return err.reshape(len(mus), -1).max(axis=1)


def bound_of(error: float) -> Decimal:
    """MARGIN × error + FLOOR rounded up to two significant digits, in exact decimal arithmetic.

    >>> bound_of(1e-6), bound_of(0.0)
    (Decimal('0.0000013'), Decimal('1E-13'))
    """
    x = MARGIN * Decimal(float(error)) + FLOOR
    quantum = Decimal(1).scaleb(x.adjusted() - 1)
    return x.quantize(quantum, rounding=ROUND_CEILING).normalize()


def measured_bounds() -> dict[str, dict[str, tuple[Decimal, ...]]]:
    """{"stop_time": {key: bounds}, "trajectory": {key: bounds}} from fresh sweeps, bounds[j]
    covering 0 < μ ≤ MU_GRID[j] (the candidates of :func:`numeric.slip_models.candidates` on the
    ladder of :func:`ladder_pairs`, all but the exact-law quadrature).

    >>> from unittest import mock
    >>> errors = {"pade": {"stop_time": np.array([1e-3, 4e-4, 2e-3]), "trajectory": np.array([1e-4, 1e-4, 1e-4])}}
    >>> with mock.patch("contensou_sym.generate.model_choice._fresh_errors", return_value=errors):
    ...     measured_bounds()                    # (a sweep's errors stand in for a fresh sweep's)
    {'stop_time': {'pade': (Decimal('0.0013'), Decimal('0.0013'), Decimal('0.0026'))}, 'trajectory': {'pade': (Decimal('0.00013'), Decimal('0.00013'), Decimal('0.00013'))}}
    """
    out: dict[str, dict[str, tuple[Decimal, ...]]] = {"stop_time": {}, "trajectory": {}}
    for key, errors in _fresh_errors().items():
        for what, e in errors.items():
            out[what][key] = tuple(bound_of(x) for x in np.maximum.accumulate(e))
    return out


def _fresh_errors() -> dict[str, dict[str, np.ndarray]]:
    """{key: {"stop_time": errors, "trajectory": errors}} of one sweep on this machine."""
    return _sweep_on(f"{platform.node()} {platform.machine()}")


@stored
def _sweep_on(machine: str) -> dict[str, dict[str, np.ndarray]]:
    """The sweep of :func:`_fresh_errors`, kept in the derivation store under the machine that ran
    it (float64 kernels: another machine sweeps for itself)."""
    from ..numeric import slip_models as sm

    out = {}
    for key, _name, stop, traj, _cost in sm.candidates(tuple(ladder_pairs())):
        if key == "exact":
            continue
        out[key] = {"stop_time": sweep(stop),
                    "trajectory": trajectory_sweep(traj, scalar=key in sm.SCALAR_TRAJECTORIES)}
    return out


def build_module() -> str:
    """The text of ``numeric/_slip_model_generated.py``: the μ grid and the swept laws.

    >>> build_module().splitlines()[7][:40]
    'MU_GRID = (0.0001, 0.0001333521432163324'
    """
    return "\n".join([
        '"""Generated by ``contensou-sym regenerate`` from contensou_sym.model_choice; DO NOT EDIT.',
        "",
        "MU_GRID[j] = 10^(j/8 − 4): the μ at which the bounds of ``_slip_model_measured`` hold",
        "(for 0 < μ ≤ MU_GRID[j]).  LADDER: the (force, moment) rational laws swept.",
        '"""',
        "# fmt: off",
        "",
        f"MU_GRID = {MU_GRID!r}",
        "",
        f"LADDER = {tuple(ladder_pairs())!r}",
        "",
    ])


def data_source(bounds: dict[str, dict[str, tuple]]) -> str:
    """The text of ``numeric/_slip_model_measured.py`` for ``bounds`` (see :func:`measured_bounds`).

    >>> bounds = {"stop_time": {"pade": (Decimal("0.0013"), Decimal("0.0026"))},
    ...           "trajectory": {"pade": (Decimal("0.00013"), Decimal("0.00013"))}}
    >>> data_source(bounds).splitlines()[11:14]
    ['STOP_TIME = {', "    'pade': (1.3e-3, 2.6e-3),", '}']
    """
    lines = [
        '"""Measured by ``python -m contensou_sym.generate.model_choice`` (float64 sweeps on one machine); DO NOT EDIT.',
        "",
        "STOP_TIME[key][j], TRAJECTORY[key][j]: bounds of the relative τ* error and of the trajectory",
        "error max_τ max(|Δu|, |Δv|)/max(u0, v0) of slip model ``key`` against the exact-law sphere, for",
        "0 < μ ≤ MU_GRID[j] and all u0, v0 ≥ 0: 1.25 × the sweep's largest error + 1e-13, rounded up.",
        "The sweep runs float64 kernels, whose last bits differ between machines, so these numbers are",
        "not compared as text: ``contensou-sym regenerate --check`` sweeps again and requires",
        "error <= bound <= 1.5 × (1.25 × error + 1e-13) (contensou_sym.generate.model_choice.data_problems).",
        '"""',
        "# fmt: off",
        "",
    ]
    for what, table in (("STOP_TIME", bounds["stop_time"]), ("TRAJECTORY", bounds["trajectory"])):
        lines.append(f"{what} = {{")
        for key, row in table.items():
            lines.append(f"    {key!r}: ({', '.join(format(b, 'e') for b in row)}),")
        lines += ["}", ""]
    return "\n".join(lines)


def committed_data_source() -> str:
    """Text of ``numeric/_slip_model_measured.py`` for the data it holds (its canonical form).

    >>> committed_data_source() == DATA_PATH.read_text(encoding="utf-8")
    True
    """
    from ..numeric import _slip_model_measured as data

    def exact(row):
        return tuple(Decimal(repr(b)) for b in row)

    return data_source({"stop_time": {k: exact(r) for k, r in data.STOP_TIME.items()},
                        "trajectory": {k: exact(r) for k, r in data.TRAJECTORY.items()}})


def data_problems() -> list[str]:
    """What the committed bounds fail on a fresh sweep: a bound below the error it must cover, a
    bound looser than LOOSENESS × (MARGIN × error + FLOOR), a key missing or left over.

    >>> from unittest import mock
    >>> from contensou_sym.numeric import _slip_model_measured as data
    >>> fresh = {key: {"stop_time": 0.8 * np.array(data.STOP_TIME[key]),
    ...                "trajectory": 0.8 * np.array(data.TRAJECTORY[key])} for key in data.STOP_TIME}
    >>> with mock.patch("contensou_sym.generate.model_choice._fresh_errors", return_value=fresh):
    ...     data_problems()                      # errors 0.8 × the bounds: every bound holds
    []
    >>> fresh["pade"]["stop_time"] *= 2          # errors 1.6 × the bounds: every pade τ* bound fails
    >>> with mock.patch("contensou_sym.generate.model_choice._fresh_errors", return_value=fresh):
    ...     problems = data_problems()
    >>> len(problems), problems[0]
    (33, "STOP_TIME['pade'][0] = 7.5e-08 (mu <= 0.0001): the fresh sweep's error is 1.2e-07, bound must lie in [error, 2.25e-07]")
    """
    from ..numeric import _slip_model_measured as data

    problems = []
    fresh = _fresh_errors()
    for what, table in (("stop_time", data.STOP_TIME), ("trajectory", data.TRAJECTORY)):
        name = what.upper()
        for key in sorted(set(fresh) ^ set(table)):
            problems.append(f"{name}[{key!r}]: {'missing' if key in fresh else 'not a swept candidate'}")
        for key in sorted(set(fresh) & set(table)):
            errors = np.maximum.accumulate(fresh[key][what])
            if len(table[key]) != len(errors):
                problems.append(f"{name}[{key!r}]: {len(table[key])} bounds for {len(errors)} grid values of μ")
                continue
            for j, (e, b) in enumerate(zip(errors, table[key])):
                e_, b_ = Decimal(float(e)), Decimal(repr(b))
                if not e_ <= b_ <= LOOSENESS * (MARGIN * e_ + FLOOR):
                    problems.append(f"{name}[{key!r}][{j}] = {b} (mu <= {MU_GRID[j]:.3g}): the fresh sweep's "
                                    f"error is {float(e):.3g}, bound must lie in [error, "
                                    f"{float(LOOSENESS * (MARGIN * e_ + FLOOR)):.3g}]")
    return problems


def write_data() -> None:
    """Sweep and write ``numeric/_slip_model_measured.py``.

    >>> import tempfile
    >>> from unittest import mock
    >>> errors = {"pade": {"stop_time": np.array([1e-3, 2e-3]), "trajectory": np.array([1e-4, 1e-4])}}
    >>> with tempfile.TemporaryDirectory() as folder:             # (not the package's file)
    ...     target = Path(folder) / "_slip_model_measured.py"
    ...     with mock.patch("contensou_sym.generate.model_choice.DATA_PATH", target):
    ...         with mock.patch("contensou_sym.generate.model_choice._fresh_errors", return_value=errors):
    ...             write_data()
    ...     print(target.read_text(encoding="utf-8").splitlines()[12])
        'pade': (1.3e-3, 2.6e-3),
    """
    DATA_PATH.write_text(data_source(measured_bounds()), encoding="utf-8")


if __name__ == "__main__":
    write_data()
    print(f"wrote {DATA_PATH}")
