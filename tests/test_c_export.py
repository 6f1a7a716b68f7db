"""The C export: ``contensou-sym export c DIR`` writes the committed text; compiled by the system C
compiler (``-std=c99 -O2 -ffp-contract=off``) and loaded through ctypes, every function gives the
NumPy twins' numbers bit for bit on every-float samples (subnormal k to the largest float, the
piece edges ± a few ulp, dense about k = 1, inf), and NaN for k < 0 or NaN."""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
import sys

import numpy as np
import pytest

from contensou_sym.generate import c_export, codegen
from contensou_sym.numeric import _friction_generated as g
from contensou_sym.numeric import _split_laws_generated as sg
from contensou_sym.numeric import _uniform_generated as ug

CC = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
DMAX = float(np.finfo(np.float64).max)


def _samples() -> np.ndarray:
    rng = np.random.default_rng(20261222)
    edges = [1.0, 2.0**32, 1e150, 2.0**1000, 2.0**-1022, DMAX, 2.0**511, 2.0**537]
    near = []
    for e in edges:
        x = y = e
        for _ in range(4):
            x, y = math.nextafter(x, 0.0), math.nextafter(y, math.inf)
            near += [x, y]
    ks = np.concatenate([
        np.exp(rng.uniform(math.log(5e-324), math.log(DMAX), 3000)),
        np.exp(rng.uniform(math.log(1e-3), math.log(1e3), 2000)),
        1 + 10 ** rng.uniform(-15.5, -1, 1000), 1 - 10 ** rng.uniform(-16, -1, 1000),
        [0.0, 5e-324, 1.0, np.inf], edges, near])
    return np.unique(ks[np.isfinite(ks) | np.isinf(ks)])


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    if CC is None:
        pytest.skip("no C compiler on this machine (cc, gcc or clang)")
    folder = tmp_path_factory.mktemp("c")
    c_export.write(folder)
    out = folder / ("contensou.dll" if sys.platform == "win32" else "libcontensou.so")
    cmd = [CC, *c_export.C_FLAGS.split(), "-Wall", "-Werror", "-Wno-unknown-pragmas", "-shared", "-fPIC",
           "-o", str(out), str(folder / "contensou.c"), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    lib = ctypes.CDLL(str(out))
    for cname, *_ in c_export.functions():
        f = getattr(lib, cname)
        f.restype, f.argtypes = ctypes.c_double, [ctypes.c_double]
    return lib


def _call(lib, cname: str, ks: np.ndarray) -> np.ndarray:
    f = getattr(lib, cname)
    return np.array([f(float(x)) for x in ks])


def _twin(cname: str, ks: np.ndarray) -> np.ndarray:
    with np.errstate(all="ignore"):
        if cname.startswith("contensou_split_"):
            name, degree = cname[len("contensou_split_"):].rsplit("_", 1)
            return getattr(sg, f"{name}_split_{degree}_array")(ks)
        if cname.endswith("_uniform"):
            return getattr(ug, f"{cname[len('contensou_'):-len('_uniform')]}_array")(ks)[0]
        return getattr(g, f"{cname[len('contensou_'):]}_array")(ks)[0]


def test_written_files_are_the_registered_artifacts(tmp_path):
    c_export.write(tmp_path)
    for name in c_export.FILES:
        assert (tmp_path / name).read_text(encoding="utf-8") == codegen.artifact(f"c/{name}").committed()


@pytest.mark.parametrize("cname", [f[0] for f in c_export.functions()])
def test_c_gives_the_numpy_numbers_bit_for_bit(lib, cname):
    ks = _samples()
    c, py = _call(lib, cname, ks), _twin(cname, ks)
    same = (c.view(np.uint64) == py.view(np.uint64))
    assert same.all(), f"{cname}: differs at k = {ks[~same][:5]} ({c[~same][:5]} vs {py[~same][:5]})"


def test_bad_k_gives_nan(lib):
    for cname, *_ in c_export.functions()[:3]:
        f = getattr(lib, cname)
        assert math.isnan(f(-1.0)) and math.isnan(f(-0.5)) and math.isnan(f(math.nan)) and math.isnan(f(-math.inf))


def test_coefficient_tables_are_written_once():
    """The C file defines each approximation's table once (exact hex literals, the Python tables'
    values) and the functions index it."""
    import re

    text = c_export.c_source()
    tables = {m.group(1): tuple(float.fromhex(x) for x in re.findall(r"-?0x[0-9a-f.]+p[-+]\d+", m.group(3)))
              for m in re.finditer(r"static const double (\w+)\[(\d+)\] = \{(.*?)\};", text, re.S)}
    assert tables["HERTZ_P_FORCE"] == g.HERTZ_P_FORCE and tables["SPLIT_MOMENT_12"] == sg.SPLIT_MOMENT_12
    assert tables["UNIFORM_R_MOMENT_OUTER_FAR"] == ug.UNIFORM_R_MOMENT_OUTER_FAR and tables["LN_P"] == ug.LN_P
    literals = re.findall(r"-?0x[0-9a-f.]+p[-+]\d+", text)
    for name, values in tables.items():
        for v in values:
            if v != int(v):     # integers print as 3.0, not hex
                assert literals.count(v.hex()) == sum(t.count(v) for t in tables.values()), (name, v)
