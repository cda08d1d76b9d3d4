"""ltlc.check: verdicts and witnesses against `ltlc check --json`, from a Run, a file and
NumPy columns (which must agree), and ValueError for columns of the wrong shape or dtype."""

import json

import numpy as np
import pytest

import ltlc
from conftest import PAPER, run_cli


@pytest.fixture(scope="module")
def paper_run(paper_spec):
    return ltlc.simulate(paper_spec)


def verdicts(result):
    return [(v.property, v.verdict, v.summary) for v in result.verdicts]


def test_run_matches_cli(paper_spec, paper_run, paper_cli):
    c = ltlc.check(paper_run)
    assert c.ok and c.exit_status == 0
    cli = run_cli("check", "trace.csv", "--spec", PAPER, "--json", cwd=paper_cli, check_rc=0)
    assert c.json == json.loads(cli.stdout)
    text = run_cli("check", "trace.csv", "--spec", PAPER, cwd=paper_cli, check_rc=0)
    assert c.text == text.stdout
    assert [v.property for v in c.verdicts] == [
        "ltl", "no_collision", "workspace", "phi_nonincreasing", "convergence",
        "delta_conformance", "observer_conformance"]
    assert c["delta_conformance"].verdict == "satisfied"
    assert c["no_collision"].margin == pytest.approx(paper_run.summary["min_clearance"], abs=1e-3)
    assert c.steps == len(paper_run.t)
    # The file ltlc run wrote, with the spec: the same verdicts.
    f = ltlc.check(paper_cli / "trace.csv", spec=paper_spec)
    assert verdicts(f) == verdicts(c)
    assert "<testsuite" in c.junit


def test_columns_agree_with_the_file(paper_spec, paper_run, paper_cli):
    want = verdicts(ltlc.check(paper_cli / "trace.csv", spec=paper_spec))
    assert verdicts(ltlc.check(paper_run.columns(), spec=paper_spec)) == want
    # positions (n, m, 2) and a predicates mapping are expanded with the spec's robots.
    cols = {"t": paper_run.t, "positions": paper_run.positions,
            "state": np.array(paper_run.state_names)[paper_run.state],
            "predicates": paper_run.predicates, "phi": paper_run.phi}
    got = ltlc.check(cols, spec=paper_spec, delta=False)
    assert got.ok
    assert got["convergence"].verdict == "satisfied"


def test_violation_has_a_witness(paper_run):
    c = ltlc.check({"t": paper_run.t, "pf2": paper_run.predicates["pf2"]}, formula="G !pf2")
    assert not c.ok and c.exit_status == 1
    (v,) = c.verdicts
    assert v.verdict == "violated"
    first = int(np.argmax(paper_run.predicates["pf2"]))  # the switch A -> B (Sec. V)
    w = v.witness
    assert w["step"] == first and w["time"] == pytest.approx(paper_run.t[first])
    assert w["valuation"] == {"pf2": True}
    assert w["differences"] == [{"predicate": "pf2", "expected": False, "got": True}]
    assert c.json["traces"][0]["properties"][0]["verdict"] == "violated"


def test_formula_objects_and_ltlf(paper_run):
    cols = {"t": paper_run.t, "pf2": paper_run.predicates["pf2"]}
    assert ltlc.check(cols, formula=ltlc.parse("F G pf2"), semantics="ltlf").ok
    three = ltlc.check(cols, formula=["F pf2", "G pf2"])
    assert [v.verdict for v in three.verdicts] == ["satisfied", "violated"]


def test_bad_formula_is_located(paper_run):
    with pytest.raises(ltlc.FormulaError) as info:
        ltlc.check({"t": paper_run.t}, formula="G (pf2 &")
    assert info.value.diagnostics[0].line == 1


@pytest.mark.parametrize("columns,message", [
    ({"t": np.zeros((3, 2))}, r"column 't': expected a 1-D array .* got shape \(3, 2\)"),
    ({"t": np.arange(3.0), "a": np.ones(4, bool)}, r"column 'a' has 4 rows; 't' has 3"),
    ({"t": np.arange(3.0), "a": np.array(["x", "y", "z"])},
     r"column 'a': expected numbers or booleans, got dtype <U1 \(only 'state' may hold names\)"),
    ({"t": np.array([0.0, np.nan, 2.0])}, r"column 't': value nan at row 1 is not finite"),
    ({"a": np.ones(3, bool)}, r"a 't' column .* is required"),
    ({"t": np.arange(3.0), "positions": np.zeros((3, 4))},
     r"positions: expected shape \(n, m, 2\), got \(3, 4\)"),
    ({"t": np.arange(3.0), "positions": np.zeros((3, 3, 2))},
     r"positions: 3 robots, the spec has 4"),
    ({"t": np.arange(3.0), "a": np.array([1 + 2j, 0, 0])}, r"got dtype complex128"),
    ({"t": np.arange(0.0)}, r"no samples"),
])
def test_bad_columns(paper_spec, columns, message):
    with pytest.raises(ValueError, match=message):
        ltlc.check(columns, spec=paper_spec, formula="G a" if "a" in columns else None)


def test_bad_inputs():
    with pytest.raises(ValueError, match="a bare array has no column names"):
        ltlc.check(np.zeros((3, 3)), formula="G a")
    with pytest.raises(TypeError):
        ltlc.check(42, formula="G a")
    with pytest.raises(ValueError, match="positions: need a spec"):
        ltlc.check({"t": np.arange(2.0), "positions": np.zeros((2, 1, 2))}, formula="G a")
    with pytest.raises(ValueError, match="semantics must be"):
        ltlc.check({"t": np.arange(2.0), "a": [True, True]}, formula="G a", semantics="ctl")


def test_missing_trace_file_is_a_verdict_error(tmp_path):
    c = ltlc.check(tmp_path / "none.csv", formula="G a")
    assert c.exit_status == 2
    assert c.verdicts[0].verdict == "error"
    assert c.diagnostics
