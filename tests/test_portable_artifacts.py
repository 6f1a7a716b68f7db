"""Every generated file is a function of the source alone, not of this machine's libm or SIMD width.

The builders of every registered artifact run in a fresh interpreter whose NumPy and ``math``
transcendental functions return results one ulp away from this machine's
(``tests/perturbed_libm.py``): every artifact's text must come out as committed, and every
property check of measured data (the slip-model bounds) must still pass.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from contensou_sym import codegen

HARNESS = Path(__file__).with_name("perturbed_libm.py")


@pytest.fixture(scope="module")
def report():
    done = subprocess.run([sys.executable, str(HARNESS)], capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout)


@pytest.mark.slow
def test_the_perturbation_is_live(report):
    assert report["perturbed"]
    # the builders do call the perturbed functions (the slip-model sweep runs float64 kernels)
    assert report["perturbed_calls"] > 1000
    assert set(report["artifacts"]) == {a.path for a in codegen.ARTIFACTS}


@pytest.mark.slow
@pytest.mark.parametrize("path", [a.path for a in codegen.ARTIFACTS])
def test_artifact_is_the_same_under_a_libm_one_ulp_off(report, path):
    got = report["artifacts"][path]
    assert got["same"], f"{path}: the text depends on the libm's last bit"
    assert got["problems"] == [], got["problems"]
