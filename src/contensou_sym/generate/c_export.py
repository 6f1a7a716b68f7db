"""The verified float64 kernels printed as C99: one header and one source, no dependency but libm.

Every exported function is the straight-line program the numba loops and the NumPy twins run
(:mod:`.straight_line`), specialised to each range of k as the NumPy twin is
(:func:`.straight_line.specialize`: a selection the range decides becomes the value it selects)
and printed by the C printer: the same IEEE-754 operations in the same order, so compiled with
``-O2 -ffp-contract=off`` (no fused multiply-add contraction; GCC's default in ISO mode
``-std=c99``) on a machine where ``FLT_EVAL_METHOD == 0`` (SSE2, AArch64, ...: the header refuses
x87 extended precision) the C functions give the NumPy twins' numbers bit for bit
(``tests/test_c_export.py`` compiles them and compares on every-float samples).

Functions (double → double, k ≥ 0 and inf; NaN for k < 0 or NaN):

* ``contensou_force``, ``contensou_moment``, ``contensou_moment_about_ic``: the exact Hertz law
  (:mod:`.friction_kernels`: measured ≤ 3 ulp, model error plus a-priori rounding bound ≤ 5.4 ulp);
* the same with ``_uniform``: the uniform-pressure law (:mod:`.uniform_kernels`);
* ``contensou_split_force_<d>``, ``contensou_split_moment_<d>``: the split ladder
  (:mod:`.split_laws`), each with its proved error bound in the header.

``contensou-sym export c DIR`` writes the two files (:func:`write`); both are committed in the
package as ``c/contensou.h``, ``c/contensou.c`` and registered in :mod:`.codegen`
(``regenerate --check`` compares them).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

from .logarithm import log_statements
from .straight_line import Compare, Const, Program, Var, Where, c_lines, c_table_lines, expand, specialize, tables

__all__ = ["FILES", "header_source", "c_source", "write", "functions"]

FILES = ("contensou.h", "contensou.c")
C_FLAGS = "-std=c99 -O2 -ffp-contract=off"
MACROS = {"log": log_statements}  # ln as straight-line statements (no libm log)


def _full(inner: Program, outer: Program, output: int) -> Program:
    """inner and outer programs joined by the select on k ≤ 1 (as the numba loop does)."""
    a, b = inner.outputs[output], outer.outputs[output]
    body = inner.body + outer.body + (("value", Where(Compare("<=", Var("k"), Const(1.0)), Var(a), Var(b))),)
    return Program(("k",), body, ("value",))


def _function(cname: str, doc: Sequence[str], program: Program, cuts: Sequence[float]) -> list[str]:
    """``double cname(double k)``: NaN unless k ≥ 0, then one branch per range between ``cuts``
    (the program specialised to it)."""
    lines = ["", "/* " + "\n   ".join(doc) + " */", f"double {cname}(double k)", "{",
             "    if (!(k >= 0.0)) {", "        return NAN;", "    }"]
    edges = [0.0, *cuts, math.inf]
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        lo_in = lo if i == 0 else math.nextafter(lo, math.inf)
        part = expand(specialize(program, {"k": (lo_in, hi)}), MACROS)
        head = f"if (k <= {hi.hex()}) {{" if i == 0 else (f"}} else if (k <= {hi.hex()}) {{" if hi != math.inf else "} else {")
        lines.append("    " + head)
        lines += c_lines(part.body, "        ")
        lines.append(f"        return {part.outputs[0]};")
    lines += ["    }", "}"]
    return lines


def functions() -> list[tuple[str, list[str], Program, list[float]]]:
    """(C name, docstring lines, program, cuts of k) of every exported function.

    Three Hertz kernels, three uniform-pressure ones, and the split ladder's force and moment of
    degrees 6 to 23; each program is cut into ranges of k at the ends of its pieces (k = 1, K_BIG =
    2^32 for the Hertz law, also k = 2 for the uniform one, K_CLIP = 1e150 for the split laws):

    >>> fns = functions()
    >>> len(fns), [name for name, *_ in fns[:6]]
    (42, ['contensou_force', 'contensou_moment', 'contensou_moment_about_ic', 'contensou_force_uniform',
          'contensou_moment_uniform', 'contensou_moment_about_ic_uniform'])
    >>> sorted({int(name.rpartition("_")[2]) for name, *_ in fns[6:]}) == list(range(6, 24))
    True
    >>> [cuts for _, _, _, cuts in (fns[0], fns[3], fns[6])]
    [[1.0, 4294967296.0], [1.0, 2.0, 4294967296.0], [1.0, 1e+150]]
    >>> name, doc, program, cuts = fns[0]
    >>> program.inputs, program.outputs
    (('k',), ('value',))
    >>> for line in doc:
    ...     print(line)
    force of the Hertz contact (exact law): F/(N f), eq. (1.3)
    k in [0, 1]: exact, Horner in 1 - k^2; model error 0.35 ulp, a-priori bound 4.54 ulp
    k in (1, inf]: min(P, 1), P of degree 17 in t - 1/2; model error 0.08 ulp, a-priori bound 1.54 ulp
    """
    from ..derive.pade import QUANTITY_NAMES
    from . import friction_kernels as fk
    from . import split_laws
    from . import uniform_kernels as uk

    out = []
    for name in fk.QUANTITIES:
        inner, outer = fk.inner_program((name,)), fk.outer_program((name,))
        pieces = fk.pieces(name)
        doc = [f"{name} of the Hertz contact (exact law): " + {"force": "F/(N f), eq. (1.3)",
               "moment": "M/(N f eps) about the contact centre, eq. (1.5)",
               "moment_about_ic": "M_h/(N f eps) about the instantaneous centre"}[name]]
        doc += [f"k in {p.domain}: {p.form}; model error {p.model:.2f} ulp, a-priori bound {p.bound:.2f} ulp"
                for p in pieces]
        out.append((f"contensou_{name}", doc, _full(inner, outer, 0), [1.0, fk.K_BIG]))
    for name in uk.QUANTITIES:
        bound = uk.evaluation_bound(name)
        doc = [f"{name} under uniform pressure: " + {"force": "F/(N f)", "moment": "M/(N f eps) about the contact centre",
               "moment_about_ic": "M_h/(N f eps) about the instantaneous centre"}[name],
               "w(k) [R(m1 - 1/2) - ln(m1) m1 T1(m1 - 1/2)], m1 = 1 - k^2 or 1 - 1/k^2, ln a straight-line program;",
               "a-priori evaluation bound (ulp; model error apart): "
               + ", ".join(f"{bound[label]:.2f} on k in {label}" for label, _, _ in uk.domains(name))]
        out.append((f"contensou_{name}_uniform", doc, uk.program((name,)), [1.0, 2.0, uk.K_BIG]))
    for name in QUANTITY_NAMES:
        for law in split_laws.split_ladder(name):
            coeffs = tuple(float(c) for c in split_laws.centred_coeffs(law))
            prog = split_laws.split_program([(name, coeffs)])
            bound = split_laws.proved_max_error(name, law.degree)
            doc = [f"split law {law.name} for the {name}: the exact polynomial on k <= 1, on k > 1 a polynomial of",
                   f"degree {law.degree} in y = sqrt(1 - 1/k^2); relative error of the law <= {bound!r} (proved), "
                   "plus a few ulp of float64 evaluation"]
            out.append((f"contensou_split_{name}_{law.degree}", doc, prog, [1.0, split_laws.K_CLIP]))
    return out


_HEADER_DOC = """/* contensou.h: the Contensou–Zhuravlev friction law in float64 (generated by contensou-sym; do not edit).

   Dimensionless, k = v/(eps |omega|) >= 0 (inf: pure sliding).  Each function returns NaN for
   k < 0 or NaN.  Compile contensou.c with a C99 compiler and no contraction of a*b + c into a
   fused multiply-add, e.g.

       cc %(flags)s -c contensou.c          (link with -lm)

   on a machine with FLT_EVAL_METHOD == 0; then every function gives, bit for bit, the numbers
   of contensou_sym.numeric (its numba loops and its NumPy twins).  Accuracy, in ulps of the exact
   value: the tables of contensou_sym/numeric/_friction_generated.py (Hertz) and
   _uniform_generated.py (uniform pressure); the split laws' proved error bounds are given below. */
"""


def header_source() -> str:
    """Text of ``contensou.h``: one ``double name(double k)`` declaration per function of
    :func:`functions`, with the first line of its docstring.

    >>> text = header_source()
    >>> print(text[text.index("#ifndef"):text.index("double contensou_moment(")])
    #ifndef CONTENSOU_H
    #define CONTENSOU_H
    <BLANKLINE>
    #ifdef __cplusplus
    extern "C" {
    #endif
    <BLANKLINE>
    double contensou_force(double k);  /* force of the Hertz contact (exact law): F/(N f), eq. (1.3) */
    >>> text.count("(double k);")
    42

    It is the committed ``c/contensou.h``:

    >>> text == (Path(__file__).parents[1] / "c" / "contensou.h").read_text(encoding="utf-8")
    True
    """
    lines = [_HEADER_DOC % {"flags": C_FLAGS}, "#ifndef CONTENSOU_H", "#define CONTENSOU_H", "",
             "#ifdef __cplusplus", 'extern "C" {', "#endif", ""]
    for cname, doc, _, _ in functions():
        lines.append(f"double {cname}(double k);  /* {doc[0]} */")
    lines += ["", "#ifdef __cplusplus", "}", "#endif", "", "#endif", ""]
    return "\n".join(lines)


def c_source() -> str:
    """Text of ``contensou.c``: the coefficient tables, then the functions; each returns NaN unless
    k ≥ 0, then takes one branch per range of k, the program specialised to it.  On k ≤ 1 the force is the exact polynomial (1.3),
    F = (3π/32)·k·(4 − k²), evaluated as c·k·(3 + v) with v = (1 − k)(1 + k) and c = 3π/32
    rounded once:

    >>> text = c_source()
    >>> start = text.index("double contensou_force(double k)")
    >>> print(text[start:text.index("} else if", start)])
    double contensou_force(double k)
    {
        if (!(k >= 0.0)) {
            return NAN;
        }
        if (k <= 0x1.0000000000000p+0) {
            const double f_v = (1.0 - k) * (1.0 + k);
            const double af = HERTZ_C_FORCE[0] * (k * (3.0 + f_v));
            return af;
    <BLANKLINE>

    The constant is read from its table, written once at the top (every approximation's
    coefficients likewise, as exact hexadecimal literals):

    >>> start = text.index("static const double HERTZ_C_FORCE")
    >>> print(text[start:text.index("};", start) + 2])
    static const double HERTZ_C_FORCE[1] = {
        0x1.2d97c7f3321d2p-2,
    };
    >>> import sympy
    >>> float.fromhex("0x1.2d97c7f3321d2p-2") == float(sympy.N(3 * sympy.pi / 32, 40))
    True
    >>> text == (Path(__file__).parents[1] / "c" / "contensou.c").read_text(encoding="utf-8")
    True
    """
    lines = ["/* contensou.c (generated by contensou-sym; do not edit): see contensou.h. */",
             "#include <float.h>", "#include <math.h>", "", '#include "contensou.h"', "",
             "#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0",
             "#error \"contensou.c needs FLT_EVAL_METHOD == 0 (no extended-precision intermediates)\"",
             "#endif", "", "#if defined(__clang__)", "#pragma STDC FP_CONTRACT OFF", "#endif", ""]
    fns = functions()
    lines += ["/* The coefficient tables: one per approximation, each entry written once. */"]
    lines += c_table_lines(tables(expand(prog, MACROS).body for _, _, prog, _ in fns), _table_notes())
    for cname, doc, prog, cuts in fns:
        lines += _function(cname, doc, prog, cuts)
    return "\n".join(lines) + "\n"


def _table_notes() -> dict[str, str]:
    from . import friction_kernels as fk
    from . import split_laws
    from . import uniform_kernels as uk

    return {**fk.table_notes(), **uk.table_notes(), **split_laws.table_notes()}


def write(folder: str | Path) -> list[Path]:
    """Write ``contensou.h`` and ``contensou.c`` into ``folder`` (created if missing); the paths.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     paths = write(Path(tmp) / "out")
    ...     [p.name for p in paths], paths[0].read_text(encoding="utf-8") == header_source()
    (['contensou.h', 'contensou.c'], True)
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in zip(FILES, (header_source(), c_source())):
        p = folder / name
        p.write_text(text, encoding="utf-8")
        paths.append(p)
    return paths
