"""Unicycle robots from Python: Run.headings against trace.csv of `ltlc simulate`, start
headings by override and per run, and the sampled headings of ltlc.sweep against
`ltlc sweep`'s runs.jsonl (docs/python.md; docs/control.md, "Unicycle robots")."""

import csv
import json
import math

import numpy as np
import pytest

import ltlc
from conftest import SPECS, run_cli

UNICYCLE = SPECS / "loizou2004_unicycle.ltlc"


def trace_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k.startswith("theta_")}


def test_headings_equal_the_trace_of_the_command_line(tmp_path):
    out = tmp_path / "cli"
    run_cli("simulate", UNICYCLE, "-o", out, "--set", "horizon=1", "--set", "heading.R2=0.5",
            "-q")
    spec = ltlc.load_spec(UNICYCLE)
    run = ltlc.simulate(spec, horizon=1, overrides={"heading.R2": 0.5})
    h = run.headings
    assert h.shape == (len(run.t), 4)
    theta = trace_columns(out / "trace.csv")
    assert sorted(theta) == ["theta_R1", "theta_R2", "theta_R3", "theta_R4"]
    for i, name in enumerate(run.robots):
        # trace.csv prints 9 significant digits.
        np.testing.assert_allclose(h[:, i], theta["theta_" + name], rtol=1e-8, atol=1e-12)
    assert h[0, 1] == 0.5 and h[0, 0] == 0.0
    # The headings moved: the robots turned while they drove.
    assert np.abs(h[-1] - h[0]).max() > 1e-3
    cols = run.columns()
    assert list(cols["theta_R3"]) == list(h[:, 2])
    assert list(cols).index("theta_R1") == list(cols).index("y_R4") + 1


def test_start_headings_per_run_on_a_compiled_task():
    spec = ltlc.load_spec(UNICYCLE)
    task = ltlc.compile(spec)
    run = ltlc.simulate(task, horizon=0.5, headings={"R1": -1.0, "R4": 2.0})
    assert list(run.headings[0]) == [-1.0, 0.0, 0.0, 2.0]
    # The same as the override of the spec.
    ref = ltlc.simulate(spec, horizon=0.5, overrides={"heading.R1": -1.0, "heading.R4": 2.0})
    assert np.array_equal(run.headings, ref.headings)
    assert np.array_equal(run.positions, ref.positions)
    with pytest.raises(ValueError, match="no robot 'R9'"):
        ltlc.simulate(task, horizon=0.5, headings={"R9": 0.0})
    with pytest.raises(ValueError, match="must be finite"):
        ltlc.simulate(task, horizon=0.5, headings={"R1": math.inf})
    with pytest.raises(ltlc.Error, match="has no heading"):
        ltlc.simulate(ltlc.load_spec(SPECS / "swap2.ltlc"), overrides={"heading.R1": 0.0})


def test_holonomic_robots_have_nan_headings():
    run = ltlc.simulate(ltlc.load_spec(SPECS / "swap2.ltlc"), horizon=0.2)
    assert run.headings.shape == (len(run.t), 2)
    assert np.isnan(run.headings).all()
    assert not any(k.startswith("theta_") for k in run.columns())
    with pytest.raises(ValueError, match="holonomic"):
        ltlc.simulate(ltlc.compile(ltlc.load_spec(SPECS / "swap2.ltlc")), headings={"R1": 0.0})


def test_sweep_headings_equal_the_command_line(tmp_path):
    out = tmp_path / "cli"
    run_cli("sweep", UNICYCLE, "-o", out, "--samples", 3, "--seed", 2, "--min-separation", 0.2,
            "--heading-range=-1,1", "--set", "horizon=1", "-j", 2, "-q")
    s = ltlc.sweep(ltlc.load_spec(UNICYCLE), samples=3, seed=2, min_separation=0.2,
                   heading_range=(-1, 1), horizon=1, jobs=2)
    assert s.runs_jsonl() == (out / "runs.jsonl").read_text()
    lines = [json.loads(l) for l in (out / "runs.jsonl").read_text().splitlines()]
    h = s.runs["heading"]
    assert h.shape == (3, 4)
    for i, line in enumerate(lines):
        assert list(h[i]) == line["heading"]
        assert all(-1 <= x < 1 for x in line["heading"])
    # The sample's spec starts the run at the sampled heading.
    run = ltlc.simulate(ltlc.load_spec(s.sample_spec(1)))
    assert list(run.headings[0]) == lines[1]["heading"]
    with pytest.raises(ltlc.Error, match="min > max"):
        ltlc.sweep(ltlc.load_spec(UNICYCLE), samples=2, heading_range=(1, 0), horizon=1)
    with pytest.raises(ValueError, match="headings must be"):
        ltlc.sweep(ltlc.load_spec(UNICYCLE), samples=2, headings="north", horizon=1)
