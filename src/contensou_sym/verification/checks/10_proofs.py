"""Proved by ball arithmetic: the maximum errors of the fits (1.4), (1.6), of every committed law, and of
the uniform-pressure two-point Padé fits.

Each record is ``proved`` when its enclosure lo ≤ max |e| ≤ hi was computed here (Arb balls,
:mod:`contensou_sym.proofs`; read from the derivation store after the first run), is tight
(hi − lo ≤ 1e−9·hi) and encloses the claim: the maximum the package states (the sampled maximum of
:func:`contensou_sym.derive.pade.paper_fit_errors`, the committed ``PROVED`` and measured
``CERTIFIED`` tables of the ladders); ``failed`` otherwise.  The detail gives the enclosure, its
relative width and the proof's cost (ball evaluations); ``verify`` sums them in its closing note.
"""

from __future__ import annotations

from fractions import Fraction

import mpmath as mp
import sympy as sp

from ...derive import pade
from ...generate import _ladder_data, _split_ladder_data, ladder_laws, split_laws
from ...proofs import fits, ladders
from ..verdicts import Number, note
from ..verify import check

#: the relative width a proved enclosure may have at most
WIDTH = Fraction(1, 10**9)

_KIND = {"rel": "relative", "abs": "absolute"}


def _num(x: Fraction | None, digits: int = 12):
    """An end of an enclosure as a number of ``digits`` digits (∞ for None)."""
    if x is None:
        return sp.oo
    with mp.workdps(digits + 10):
        return Number(mp.mpf(x.numerator) / x.denominator, digits)


def _interval(lo, hi, digits: int) -> tuple:
    return ("[", _num(lo, digits), ", ", _num(hi, digits), "]")


def proof_note(enc) -> tuple:
    """"relative width w; n ball evaluations in s s": the tail of every proved record (verify sums
    it; the seconds are those of the proof where it was made, before the store kept it)."""
    return note("relative width ", Number(float(enc.width), 2),
                f"; {enc.evaluations} ball evaluations in {enc.seconds:.2f} s")


def _inside(value, enc, slack: Fraction = Fraction(1, 10**18)) -> bool:
    v = abs(Fraction(str(value)))
    return enc.lo - slack * v <= v <= enc.hi + slack * v


def _k_inside(k_value, enc) -> bool:
    kv = None if mp.isinf(k_value) else Fraction(mp.nstr(k_value, 25))
    for lo, hi in enc.k_intervals:
        if kv is None and hi is None:
            return True
        if kv is not None and lo * (1 - Fraction(1, 10**15)) <= kv and (hi is None or kv <= hi * (1 + Fraction(1, 10**15))):
            return True
    return False


def _where(enc) -> tuple:
    """"k in [a, b], … and n more": where the maximum lies (at most three intervals named)."""
    parts = ["$k$ in "]
    for j, (lo, hi) in enumerate(enc.k_intervals[:3]):
        parts += [", "] * bool(j) + list(_interval(lo, hi, 8))
    if len(enc.k_intervals) > 3:
        parts.append(f" and {len(enc.k_intervals) - 3} more")
    return note(*parts)


@check("(1.4), (1.6) max errors proved by ball arithmetic", "(1.4), (1.6)", alone=True)
def fit_maxima_proved():
    out = []
    sampled = pade.paper_fit_errors()
    for q, eq in fits.FITS.items():
        for kind in ("rel", "abs"):
            enc = fits.fit_max_error(q, kind)
            rep = sampled[q, kind]
            ok = enc.width <= WIDTH and _inside(rep.value, enc) and _k_inside(rep.k, enc) \
                and enc.sign == (1 if rep.value > 0 else -1)
            sign = "$e < 0$" if enc.sign < 0 else "$e > 0$"
            detail = note(f"the maximum of $abs(e)$ ({_KIND[kind]} error) lies in ", *_interval(enc.lo, enc.hi, 14),
                          f" ({sign}), ", *_where(enc), "; the sampled maximum ", Number(rep.value, 12),
                          " at $k$ = ", Number(rep.k, 10), f" {'lies inside' if ok else 'is NOT inside'}; ",
                          *proof_note(enc))
            out.append((f"{eq} max {kind}. error proved", eq, "proved" if ok else "failed", detail))
    return out


def _ladder_records(laws, table, enclosure, measured, label):
    out = []
    for key, law in laws:
        enc = enclosure(law)
        row = ladders.proved_row(enc)
        committed = table.get(key)
        val, kmax = measured(key)
        ok = enc.width <= WIDTH and committed is not None and tuple(committed) == row and _inside(val, enc) \
            and _k_inside(kmax, enc)
        same = committed is not None and tuple(committed) == row
        detail = note("the maximum of $abs(e)$ (relative error) lies in ", *_interval(enc.lo, enc.hi, 14), ", ",
                      *_where(enc), f"; the committed PROVED row {'is equal' if same else 'is DIFFERENT'}, the "
                      "measured maximum ", Number(mp.mpf(val), 12),
                      f" {'inside' if _inside(val, enc) else 'OUTSIDE'}; ", *proof_note(enc))
        out.append((f"{label} {law.quantity} {law.name} max error proved", "ladder", "proved" if ok else "failed", detail))
    return out


@check("ladder laws' max errors proved by ball arithmetic", "ladder", alone=True)
def ladder_maxima_proved():
    laws = [(f"{q}:{law.family}:{law.n}", law) for q in pade.QUANTITY_NAMES for law in ladder_laws.ladder(q)]

    def measured(key):
        val, kk = _ladder_data.CERTIFIED[key]
        return val, mp.mpf(kk)

    return _ladder_records(laws, getattr(_ladder_data, "PROVED", {}), ladders.ladder_enclosure, measured, "ladder")


@check("split laws' max errors proved by ball arithmetic", "ladder", alone=True)
def split_maxima_proved():
    laws = [(f"{q}:{law.degree}", law) for q in pade.QUANTITY_NAMES for law in split_laws.split_ladder(q)]

    def measured(key):
        val, ys = _split_ladder_data.SPLIT[key][1]
        with mp.workdps(30):
            y = mp.mpf(ys)
            return val, 1 / mp.sqrt((1 - y) * (1 + y))

    return _ladder_records(laws, getattr(_split_ladder_data, "PROVED", {}), ladders.split_enclosure, measured, "split")


@check("uniform-pressure fits' max errors proved by ball arithmetic", "uniform", alone=True)
def uniform_fit_maxima_proved():
    from ...derive import uniform
    from ...proofs import uniform as proofs_uniform

    out = []
    for (name, n), rows in uniform.pade_fits(3).items():
        for a, law, err, at in rows:
            enc = proofs_uniform.fit_max_error(name, n, a)
            with mp.workdps(30):
                ok = enc.width <= WIDTH and _inside(mp.mpf(err), enc, Fraction(1, 10**12))
            detail = note("the maximum of $abs(e)$ (relative error) lies in ", *_interval(enc.lo, enc.hi, 14), ", ",
                          *_where(enc), "; the sampled maximum ", Number(err, 12), " at $k$ = ", Number(at, 8),
                          f" {'lies inside' if ok else 'is NOT inside'}; ", *proof_note(enc))
            out.append((f"uniform {name} two-point Pade n={n}, a={a} max error proved", "uniform",
                        "proved" if ok else "failed", detail))
    return out
