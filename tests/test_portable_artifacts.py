"""Every generated file is a function of the source alone, not of this machine's libm or SIMD width.

The builders of every registered artifact run in a fresh interpreter whose NumPy and ``math``
transcendental functions return results one ulp away from this machine's
(``tests/perturbed_libm.py``): every artifact's text must come out as committed, and every
property check of measured data (the slip-model bounds) must still pass.  One test, so that the
interpreter runs once (on one worker).
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from contensou_sym import codegen

HARNESS = Path(__file__).with_name("perturbed_libm.py")


@pytest.mark.slow
def test_every_artifact_is_the_same_under_a_libm_one_ulp_off():
    done = subprocess.run([sys.executable, str(HARNESS)], capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, done.stderr[-3000:]
    report = json.loads(done.stdout)
    assert report["perturbed"]
    # the builders do call the perturbed functions (the slip-model sweep runs float64 kernels)
    assert report["perturbed_calls"] > 1000
    assert set(report["artifacts"]) == {a.path for a in codegen.ARTIFACTS}
    differ = [path for path, got in report["artifacts"].items() if not got["same"]]
    assert not differ, f"the text depends on the libm's last bit: {differ}"
    failing = {path: got["problems"] for path, got in report["artifacts"].items() if got["problems"]}
    assert not failing, failing
