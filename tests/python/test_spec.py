"""ltlc.load_spec and ltlc.Spec: the data model of a spec, and SpecError's diagnostics
against those `ltlc spec --json` reports (the same located diagnostics, rendered by the
command line's own JSON writer)."""

import json
import os
from pathlib import Path

import pytest

import ltlc
from conftest import PAPER, SOURCE_DIR, SPECS, run_cli

GOLDEN_SPECS = SOURCE_DIR / "tests" / "golden" / "spec"


def test_paper_spec(paper_spec):
    s = paper_spec
    assert s.name == "loizou2004"
    assert [r.name for r in s.robots] == ["R1", "R2", "R3", "R4"]
    assert s.robots[0].radius == 0.05
    assert s.robots[0].start == (-1.1, 0.1) and s.robots[0].goal == (0.9, 0.1)
    assert [(p.name, p.role) for p in s.predicates] == [
        ("g", "global"), ("pf1", "controller"), ("pst4", "controller"), ("pf2", "controller"),
        ("pd14", "observation")]
    assert s.controllers == ["pf1", "pst4", "pf2"] and s.observations == ["pd14"]
    assert s.global_predicate == "g"
    assert str(s.formula) == "G g & ((pf1 & pst4) W (pd14 & X G pf2))"
    assert s.task_formula == ltlc.parse("G g & ((pf1 & pst4) W (pd14 & X G pf2))")
    assert s.start.shape == (4, 2) and s.start[1].tolist() == [-0.9, 0.1]
    assert s.goal.shape == (4, 2)
    assert s.workspace == ((0.0, 0.0), 1.5)
    assert s.simulation["sampling_period"] == 0.01
    assert s.dimension == 8
    assert s.source == str(PAPER)


def test_text_path_and_json_forms(paper_spec):
    text = PAPER.read_text()
    from_text = ltlc.load_spec(text, name="paper.ltlc")
    assert from_text.source == "paper.ltlc"
    assert from_text.to_json() == paper_spec.to_json()
    assert from_text.to_json() + "\n" == run_cli("spec", PAPER, "--json", check_rc=0).stdout
    # The JSON form reads back, from text and as os.PathLike.
    assert ltlc.load_spec(paper_spec.to_json()).to_json() == paper_spec.to_json()
    assert ltlc.load_spec(Path(PAPER)).name == "loizou2004"


def test_overrides(paper_spec):
    s = paper_spec.with_overrides(k1=3, horizon=12.5, **{"gain.pf1": 4})
    assert s.simulation["horizon"] == 12.5
    assert paper_spec.simulation["horizon"] == 30  # the original is unchanged
    same = ltlc.load_spec(PAPER, overrides={"k1": 3, "horizon": 12.5, "gain.pf1": 4})
    assert same.to_json() == s.to_json()
    with pytest.raises(ltlc.SpecError) as info:
        paper_spec.with_overrides(no_such_parameter=1)
    assert info.value.diagnostics[0].code == "bad-override"
    with pytest.raises(ltlc.SpecError):
        paper_spec.with_overrides(horizon=-1)


def test_spec_error_location_by_hand():
    text = ("task t\n"
            "workspace center (0, 0) radius 1.5\n"
            "robot R1 radius 0.05 start (-1, 0) goal (1, 0)\n"
            "global g\n"
            "formula G g & F undeclared\n")
    with pytest.raises(ltlc.SpecError) as info:
        ltlc.load_spec(text, name="mine.ltlc")
    errors = [d for d in info.value.diagnostics if d.severity == "error"]
    assert errors[0].code == "undeclared-predicate"
    # "formula G g & F undeclared": the name starts at column 17 of line 5.
    assert (errors[0].file, errors[0].line, errors[0].column) == ("mine.ltlc", 5, 17)
    assert (errors[0].end_line, errors[0].end_column) == (5, 27)
    assert "undeclared" in errors[0].message
    assert info.value.text.startswith("mine.ltlc:5:17: error:")
    assert str(info.value).startswith("mine.ltlc:5:17: error:")


def test_missing_file():
    with pytest.raises(ltlc.SpecError) as info:
        ltlc.load_spec("no/such/spec.ltlc")
    assert info.value.diagnostics[0].code == "io-error"
    assert info.value.diagnostics[0].line == 0


BAD = sorted(p.name for p in GOLDEN_SPECS.glob("*.ltlc")
             if run_cli("spec", p, cwd=GOLDEN_SPECS).returncode == 2)


def test_there_are_bad_specs():
    assert len(BAD) >= 10


@pytest.mark.parametrize("name", BAD)
def test_spec_errors_match_cli(name, monkeypatch):
    monkeypatch.chdir(GOLDEN_SPECS)
    cli = json.loads(run_cli("spec", name, "--json", cwd=GOLDEN_SPECS, check_rc=2).stderr)
    with pytest.raises(ltlc.SpecError) as info:
        ltlc.load_spec(name)
    got = [{"code": d.code, "severity": d.severity, "file": d.file, "line": d.line,
            "column": d.column, "end_line": d.end_line, "end_column": d.end_column,
            "message": d.message, "notes": d.notes} for d in info.value.diagnostics]
    want = [{k: d[k] for k in ("code", "severity", "file", "line", "column", "end_line",
                                "end_column", "message")} | {"notes": [n["message"] for n in d["notes"]]}
            for d in cli]
    # Errors first in the exception; the command line keeps the order they were found in.
    key = lambda d: (d["severity"] != "error",)
    assert got == sorted(want, key=key)


def test_every_shipped_spec_loads():
    for p in sorted(SPECS.glob("*.ltlc")):
        s = ltlc.load_spec(p)
        assert s.to_json() + "\n" == run_cli("spec", p, "--json", check_rc=0).stdout
