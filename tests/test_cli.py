"""The command line: every subcommand has --help, bad arguments exit 2 with one error line, and
the JSON that ``verify --json`` writes matches the documented schema (``verify.JSON_SCHEMA``).

What each bad argument does (also in ``cli.py``'s docstring):

* argparse's own checks (unknown subcommand or option, ``--mu abc``, ``--law nope``): usage and
  one ``error:`` line on stderr, exit 2;
* output paths, checked before any work: ``--json``/``simulate --out`` in a folder that does not
  exist or naming a folder, ``--out DIR`` naming an existing file: the same, exit 2;
* ``simulate`` with μ, u0, v0 or ``--tol`` outside the domain of the numeric functions
  (``--mu -1``, ``--mu nan``, ``--mu 2``, ``--tol 0``): one ``error:`` line with the function's
  message on stderr, exit 2, no plot written;
* ``verify --only PATTERN`` matching no check: "no check matches" on stdout, exit 2 (as before).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
from pathlib import Path

import pytest

from contensou_sym import cli, verify

SRC = Path(cli.__file__).resolve().parent
SUBCOMMANDS = ("verify", "report", "regenerate", "export", "bench", "simulate", "plot", "mujoco")


def run(argv: list[str]) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``contensou-sym argv`` in this process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(argv)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    return code, out.getvalue(), err.getvalue()


# ------------------------------------------------------------------ --help ----------------------

def test_the_parser_has_exactly_the_documented_subcommands():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    assert tuple(sub.choices) == SUBCOMMANDS


@pytest.mark.parametrize("argv", [["--help"], ["-h"]] + [[c, "--help"] for c in SUBCOMMANDS],
                         ids=lambda a: " ".join(a))
def test_help(argv):
    code, out, err = run(argv)
    assert code == 0 and err == ""
    prog = "contensou-sym" + ("" if argv[0].startswith("-") else f" {argv[0]}")
    assert out.startswith(f"usage: {prog}"), out
    assert "-h, --help" in out


# ------------------------------------------------------------------ bad arguments ---------------

@pytest.fixture
def paths(tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    return {"<missing>": str(tmp_path / "missing" / "x"), "<dir>": str(tmp_path), "<file>": str(a_file),
            "<png>": str(tmp_path / "plot.png")}


BAD = [
    ([], "the following arguments are required"),
    (["nope"], "invalid choice"),
    (["verify", "--bogus"], "unrecognized arguments"),
    (["regenerate", "extra"], "unrecognized arguments"),
    (["simulate", "--mu", "abc"], "argument --mu: invalid float value"),
    (["simulate", "--law", "nope"], "argument --law: invalid choice"),
    (["simulate", "--tol"], "expected one argument"),
    (["simulate", "--mu", "-1", "--out", "<png>"], "mu must be positive"),
    (["simulate", "--mu", "0", "--out", "<png>"], "mu must be positive"),
    (["simulate", "--mu", "nan", "--out", "<png>"], "mu must not be NaN"),
    (["simulate", "--mu", "inf", "--out", "<png>"], "mu must be finite"),
    (["simulate", "--mu", "2", "--out", "<png>"], "mu must be at most"),
    (["simulate", "--u0", "-1", "--out", "<png>"], "u0 must be non-negative"),
    (["simulate", "--v0", "nan", "--out", "<png>"], "v0 must not be NaN"),
    (["simulate", "--tol", "0", "--out", "<png>"], "tol must be >="),
    (["simulate", "--tol", "-1", "--out", "<png>"], "tol must be >="),
    (["simulate", "--tol", "nan", "--out", "<png>"], "tol must not be NaN"),
    (["simulate", "--out", "<missing>"], "argument --out: the folder"),
    (["simulate", "--out", "<dir>"], "is a directory"),
    (["verify", "--json", "<missing>"], "argument --json: the folder"),
    (["verify", "--json", "<dir>"], "is a directory"),
    (["report", "--out", "<file>"], "is not a directory"),
    (["bench", "--out", "<file>"], "is not a directory"),
    (["plot", "--out", "<file>"], "is not a directory"),
    (["plot", "--only", "fig3"], "argument --only: invalid choice"),
]


@pytest.mark.parametrize("argv, message", BAD, ids=[" ".join(a) or "(nothing)" for a, _ in BAD])
def test_bad_arguments_exit_2_with_one_error_line(argv, message, paths):
    argv = [paths.get(a, a) for a in argv]
    code, out, err = run(argv)
    assert code == 2
    errors = [line for line in err.splitlines() if ": error: " in line]
    assert len(errors) == 1, err
    assert errors[0].startswith("contensou-sym"), err
    assert message in errors[0], err
    assert [line for line in err.splitlines() if line.strip()] == \
        [line for line in err.splitlines() if line.strip() and (line.startswith(("usage:", " ")) or line in errors)]
    assert "Traceback" not in err + out
    assert not Path(paths["<png>"]).exists(), "a refused simulate must not write its plot"


def test_verify_only_matching_nothing_exits_2():
    code, out, err = run(["verify", "--only", "NOPE-no-such-check"])
    assert code == 2
    assert out.strip().splitlines() == ["no check matches 'NOPE-no-such-check'"]


def test_simulate_still_works(paths):
    code, out, err = run(["simulate", "--mu", "0.05", "--u0", "1", "--v0", "1", "--tol", "1e-3", "--out", paths["<png>"]])
    assert code == 0, err
    assert re.search(r"slip time tau\* = \d", out) and "slip model for tol = 0.001" in out
    assert Path(paths["<png>"]).stat().st_size > 0


def test_plot_draws_fig2_and_says_what_it_wrote(tmp_path):
    code, out, err = run(["plot", "--only", "fig2_friction_law", "--out", str(tmp_path)])
    assert code == 0, err
    target = tmp_path / "fig2_friction_law.png"
    assert out.strip() == f"wrote {target}"
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------ JSON and its schema ---------

_KEYWORDS = {"$schema", "$id", "title", "description", "type", "enum", "const", "items", "minItems",
             "maxItems", "required", "properties", "additionalProperties", "minLength", "minimum", "maximum"}
_TYPES = {
    "array": lambda x: isinstance(x, list),
    "object": lambda x: isinstance(x, dict),
    "string": lambda x: isinstance(x, str),
    "number": lambda x: isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x),
    "integer": lambda x: isinstance(x, int) and not isinstance(x, bool),
    "boolean": lambda x: isinstance(x, bool),
    "null": lambda x: x is None,
}


def schema_errors(instance, schema: dict, where: str = "$") -> list[str]:
    """A small JSON Schema (draft 2020-12) validator for the keywords in ``_KEYWORDS``.

    Any other keyword is an error of the *schema* (so a new keyword is not silently ignored).
    """
    unknown = set(schema) - _KEYWORDS
    assert not unknown, f"schema keywords this validator does not know: {sorted(unknown)}"
    types = schema.get("type", ())
    if types and not any(_TYPES[t](instance) for t in ([types] if isinstance(types, str) else types)):
        return [f"{where}: not of type {schema['type']}: {instance!r}"]
    errors = []
    if "enum" in schema and instance not in schema["enum"]:
        errors.append(f"{where}: {instance!r} not one of {schema['enum']}")
    if "const" in schema and instance != schema["const"]:
        errors.append(f"{where}: {instance!r} != {schema['const']!r}")
    if isinstance(instance, list):
        if len(instance) < schema.get("minItems", 0):
            errors.append(f"{where}: fewer than {schema['minItems']} items")
        if len(instance) > schema.get("maxItems", math.inf):
            errors.append(f"{where}: more than {schema['maxItems']} items")
        for i, item in enumerate(instance):
            errors += schema_errors(item, schema.get("items", {}), f"{where}[{i}]")
    if isinstance(instance, dict):
        errors += [f"{where}: missing {key!r}" for key in schema.get("required", ()) if key not in instance]
        props = schema.get("properties", {})
        for key, value in instance.items():
            if key in props:
                errors += schema_errors(value, props[key], f"{where}.{key}")
            elif schema.get("additionalProperties", True) is False:
                errors.append(f"{where}: unexpected {key!r}")
    if isinstance(instance, str) and len(instance) < schema.get("minLength", 0):
        errors.append(f"{where}: shorter than {schema['minLength']}")
    if _TYPES["number"](instance):
        if instance < schema.get("minimum", -math.inf) or instance > schema.get("maximum", math.inf):
            errors.append(f"{where}: {instance} outside [{schema.get('minimum')}, {schema.get('maximum')}]")
    return errors


def _validate(data) -> list[str]:
    errors = schema_errors(data, verify.JSON_SCHEMA)
    try:  # the real validator too, when it happens to be installed (not a dependency)
        import jsonschema
    except ImportError:
        return errors
    validator = jsonschema.Draft202012Validator(verify.JSON_SCHEMA)
    return errors + [e.message for e in validator.iter_errors(data)]


def test_every_json_writer_documents_its_schema():
    """Only modules with a JSON_SCHEMA write JSON (today: verify, mujoco_table); a new writer needs one."""
    writers = sorted(p.name for p in SRC.rglob("*.py") if re.search(r"\bjson\.dumps?\(", p.read_text(encoding="utf-8")))
    assert writers == ["mujoco_table.py", "verify.py"]
    from contensou_sym import mujoco_table
    assert mujoco_table.JSON_SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert verify.JSON_SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_mujoco_json_matches_its_schema():
    """``mujoco --json``: rows (here two made-up ones) with the machine and both speed baselines."""
    pytest.importorskip("mujoco")
    from contensou_sym import mujoco_table
    from contensou_sym.mujoco import SceneResult

    rows = [SceneResult("package exact solution", 9.24, 0.069, 0.214, 0, 0.0),
            SceneResult("MuJoCo + exact law", 9.24, None, 0.213, 4646, 2.3e-3)]
    data = json.loads(json.dumps(mujoco_table.json_record(rows, baseline_values=256)))
    assert schema_errors(data, mujoco_table.JSON_SCHEMA) == []
    assert data["rows"][0]["step_over_np_arcsin"] is None          # no steps: no ratio
    arcsin = data["baselines_ns_per_value"]["np.arcsin"]
    assert data["rows"][1]["step_over_np_arcsin"] == pytest.approx(2.3e-3 * 1e9 / arcsin)
    assert data["machine"]["numpy"] and data["machine"]["cpu"]
    assert schema_errors([data["rows"]], mujoco_table.JSON_SCHEMA)   # the old bare list is refused


@pytest.mark.parametrize("pattern", ["Hertz pressure", "numeric ladder coefficients"])
def test_verify_json_matches_the_schema(tmp_path, pattern):
    path = tmp_path / "records.json"
    code, out, err = run(["verify", "--only", pattern, "--json", str(path)])
    assert code == 0, out + err
    data = json.loads(path.read_text(encoding="utf-8"))
    assert _validate(data) == []
    assert all(pattern in r["name"] for r in data)


GOOD = {"name": "a check", "equation": "(1.3)", "status": "confirmed", "detail": "", "seconds": 0.5}


@pytest.mark.parametrize("data, why", [
    ({}, "not of type array"),
    ([], "fewer than 1"),
    ([{k: v for k, v in GOOD.items() if k != "status"}], "missing 'status'"),
    ([{**GOOD, "extra": 1}], "unexpected 'extra'"),
    ([{**GOOD, "status": "fine"}], "not one of"),
    ([{**GOOD, "seconds": -1.0}], "outside"),
    ([{**GOOD, "seconds": "1"}], "not of type number"),
    ([{**GOOD, "name": ""}], "shorter than 1"),
])
def test_the_validator_rejects_broken_records(data, why):
    errors = schema_errors(data, verify.JSON_SCHEMA)
    assert errors and any(why in e for e in errors), errors
    assert schema_errors([GOOD], verify.JSON_SCHEMA) == []
