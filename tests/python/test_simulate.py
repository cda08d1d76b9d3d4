"""ltlc.simulate and ltlc.Run: the paper's example end to end against `ltlc run` (trace.csv,
summary.json, figure.svg, animation.html byte for byte), the NumPy arrays value for value
against trace.csv, overrides against `--set`, and bad inputs."""

import csv
import io
import json

import numpy as np
import pytest

import ltlc
from conftest import PAPER, SPECS, run_cli


@pytest.fixture(scope="module")
def paper_run(paper_spec):
    return ltlc.simulate(paper_spec)


def test_paper_end_to_end(paper_spec, paper_run, paper_cli):
    run = paper_run
    assert run.status == "converged" and run.ok
    for name, text in run.files().items():
        assert text == (paper_cli / name).read_text(), name
    assert run.trace_csv() == (paper_cli / "trace.csv").read_text()
    assert run.figure_svg() == (paper_cli / "figure.svg").read_text()
    assert run.summary == json.loads((paper_cli / "summary.json").read_text())
    assert run.summary_json == (paper_cli / "summary.json").read_text()
    # The paper's Sec. V: the team converges, after one automaton transition A -> B.
    assert run.summary["converged"] and run.summary["time_to_converge"] == pytest.approx(21.53)
    assert [(x["from"], x["to"]) for x in run.transitions] == [("A", "B")]
    assert run.transitions[0]["t"] == run.summary["transitions"][0]["t"]
    assert run._repr_svg_() == run.figure_svg()  # a notebook shows the snapshots


def test_summary_text_matches_cli(paper_run, tmp_path):
    out = run_cli("simulate", PAPER, "-o", tmp_path, "-q", check_rc=0)
    assert out.stdout == paper_run.summary_text


def test_arrays_match_trace_csv(paper_run):
    run = paper_run
    rows = list(csv.DictReader(io.StringIO(run.trace_csv())))
    n = len(rows)
    assert run.t.shape == (n,) and run.positions.shape == (n, 4, 2)
    assert run.phi.shape == run.beta.shape == run.u_norm.shape == (n,)
    assert run.timers.shape == (n, 0)

    def same(values, name):
        # trace.csv prints %.9g: the arrays hold the doubles it was printed from.
        assert ["%.9g" % v for v in values] == [r[name] for r in rows], name

    same(run.t, "t")
    for i, robot in enumerate(run.robots):
        same(run.positions[:, i, 0], "x_" + robot)
        same(run.positions[:, i, 1], "y_" + robot)
    same(run.phi, "phi")
    same(run.beta, "beta")
    same(run.u_norm, "u_norm")
    assert [run.state_names[s] for s in run.state] == [r["state"] for r in rows]
    assert sorted(run.predicates) == ["g", "pd14", "pf1", "pf2", "pst4"]
    for name, col in run.predicates.items():
        assert col.dtype == np.bool_
        assert ["1" if v else "0" for v in col] == [r[name] for r in rows], name
    cols = run.columns()
    assert list(cols) == list(rows[0].keys())
    # φ is non-increasing along the run (docs/navigation.md) and β in [0, 1].
    assert np.all(np.diff(run.phi) <= 1e-12) and np.all((run.beta >= 0) & (run.beta <= 1))


def test_positions_start_and_end_where_the_spec_says(paper_spec, paper_run):
    p = paper_run.positions
    assert np.array_equal(p[0], paper_spec.start)
    assert np.all(np.linalg.norm(p[-1] - paper_spec.goal, axis=1) <= 0.01)


def test_timers_columns(tmp_path):
    spec = ltlc.load_spec(SPECS / "timer3.ltlc")
    run = ltlc.simulate(spec, horizon=4)
    cli = run_cli("simulate", SPECS / "timer3.ltlc", "-o", tmp_path, "-q", "--set", "horizon=4")
    assert run.trace_csv() == (tmp_path / "trace.csv").read_text()
    assert run.timer_names == ["line"]
    rows = list(csv.DictReader(io.StringIO(run.trace_csv())))
    assert ["%.9g" % v for v in run.timers[:, 0]] == [r["timer_line"] for r in rows]
    assert cli.returncode in (0, 1)


def test_overrides_match_set(paper_spec, tmp_path):
    run = ltlc.simulate(paper_spec, k1=3, horizon=6, overrides={"gain.pf1": 4})
    run_cli("simulate", PAPER, "-o", tmp_path, "-q", "--set", "k1=3", "--set", "horizon=6",
            "--set", "gain.pf1=4")
    assert run.trace_csv() == (tmp_path / "trace.csv").read_text()
    assert run.summary_json == (tmp_path / "summary.json").read_text()
    assert run.status == "not-converged" and run.t[-1] == pytest.approx(6, abs=0.011)
    with pytest.raises(ltlc.SpecError, match="bad-override"):
        ltlc.simulate(paper_spec, no_such_parameter=1)


def test_run_options(paper_spec):
    task = ltlc.compile(paper_spec)
    short = ltlc.simulate(task, horizon=1.0)
    assert short.status == "not-converged" and short.t[-1] <= 1.0 + 1e-9
    start = paper_spec.start.copy()
    start[:, 1] *= 1.5
    moved = ltlc.simulate(task, horizon=0.5, start=start)
    assert moved.status == "not-converged"
    assert np.array_equal(moved.positions[0], start)
    flat = ltlc.simulate(task, horizon=0.5, start=start.reshape(-1))
    assert flat.trace_csv() == moved.trace_csv()
    no_look = ltlc.simulate(task, horizon=0.5, lookahead=False)
    assert no_look.status == "not-converged"
    with pytest.raises(ValueError, match="overrides need a spec"):
        ltlc.simulate(task, k1=3)
    seen = []
    ltlc.simulate(task, horizon=0.5, progress=lambda t, h: seen.append((t, h)))
    assert seen and seen[0] == (0.0, 0.5)


@pytest.mark.parametrize("bad,message", [
    (np.zeros((3, 2)), r"expected shape \(4, 2\) or \(8,\), got \(3, 2\)"),
    (np.zeros(7), r"expected shape \(4, 2\) or \(8,\), got \(7,\)"),
    (np.zeros((4, 2, 1)), r"got \(4, 2, 1\)"),
    ("abc", "start: expected numbers, got dtype <U3|expected an array of numbers"),
    (np.zeros((4, 2), bool), "start: expected numbers, got dtype bool"),
])
def test_bad_start(paper_spec, bad, message):
    with pytest.raises(ValueError, match=message):
        ltlc.simulate(paper_spec, start=bad, horizon=0.1)


def test_failed_run_has_artifacts(paper_spec):
    # Two robots on top of each other: the run stops at once, with a diagnostic.
    start = paper_spec.start.copy()
    start[1] = start[0]
    run = ltlc.simulate(paper_spec, start=start, horizon=1)
    assert run.status == "failed" and not run.ok
    assert run.diagnostics and run.diagnostics[0].code == "simulation-failed"
    assert run.summary["stop_reason"] != "converged"


def test_save(paper_run, tmp_path):
    paper_run.save(tmp_path)
    assert (tmp_path / "trace.csv").read_text() == paper_run.trace_csv()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(paper_run.files())
