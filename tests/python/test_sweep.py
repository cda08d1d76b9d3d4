"""ltlc.sweep against `ltlc sweep` with the same arguments (runs.jsonl and summary.json
byte for byte, the NumPy columns against the lines), bad options as ltlc.Error, a sample's
spec reproducing its run, and Ctrl-C stopping a campaign."""

import _thread
import json
import math
import threading
import time

import numpy as np
import pytest

import ltlc
from conftest import PAPER, run_cli


def test_sweep_equals_the_command_line(paper_spec, tmp_path):
    out = tmp_path / "cli"
    run_cli("sweep", PAPER, "-o", out, "--samples", 6, "--seed", 5, "--min-separation", 0.2,
            "--vary", "k1=1.5..3", "--disturbance", 0.01, "--set", "horizon=3", "-j", 2, "-q")
    assert (out / "runs.jsonl").exists()
    s = ltlc.sweep(paper_spec, samples=6, seed=5, min_separation=0.2, vary={"k1": (1.5, 3)},
                   disturbance=0.01, horizon=3, jobs=2)
    assert len(s) == 6
    assert s.runs_jsonl() == (out / "runs.jsonl").read_text()
    assert s.summary_json() == (out / "summary.json").read_text()
    assert s.summary == json.loads((out / "summary.json").read_text())
    lines = [json.loads(l) for l in (out / "runs.jsonl").read_text().splitlines()]
    runs = s.runs
    assert runs["start"].shape == (6, 4, 2)
    for i, line in enumerate(lines):
        assert runs["sample"][i] == line["sample"]
        assert runs["outcome"][i] == line["outcome"]
        assert list(runs["start"][i].ravel()) == line["start"]
        assert runs["k1"][i] == line["parameters"]["k1"]
        assert runs["min_clearance"][i] == line["min_clearance"]
        assert runs["rhs_evaluations"][i] == line["rhs_evaluations"]
        ttc = line["time_to_converge"]
        assert (math.isnan(runs["time_to_converge"][i]) if ttc is None
                else runs["time_to_converge"][i] == ttc)
    assert s.failures == [l["sample"] for l in lines if l["outcome"] != "converged"]


def test_a_sample_spec_reproduces_its_run(paper_spec):
    s = ltlc.sweep(paper_spec, samples=2, seed=9, min_separation=0.2, horizon=2, jobs=1)
    run = ltlc.simulate(ltlc.load_spec(s.sample_spec(1)))
    assert run.summary["min_clearance"] == s.runs["min_clearance"][1]
    assert run.t[-1] == s.runs["end_time"][1]


def test_vary_as_a_list_equals_vary_as_a_dict(paper_spec):
    a = ltlc.sweep(paper_spec, samples=2, seed=3, vary=["eps3=N(0.5,0.05)"], horizon=1, jobs=1)
    b = ltlc.sweep(paper_spec, samples=2, seed=3, vary={"eps3": "N(0.5,0.05)"}, horizon=1,
                   jobs=2)
    assert a.runs_jsonl() == b.runs_jsonl()
    assert np.all(np.isfinite(a.runs["eps3"]))


def test_bad_options_raise_with_the_diagnostics(paper_spec):
    with pytest.raises(ltlc.Error) as e:
        ltlc.sweep(paper_spec, samples=0, vary=["k1=3..1"])
    codes = [d.code for d in e.value.diagnostics]
    assert codes.count("sweep-bad-option") == 2, e.value.text
    with pytest.raises(ValueError):
        ltlc.sweep(paper_spec, samples=1, starts="box")


def test_ctrl_c_interrupts_a_sweep(paper_spec):
    timer = threading.Timer(0.5, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ltlc.sweep(paper_spec, samples=100000, seed=1, min_separation=0.2, jobs=2)
    elapsed = time.monotonic() - t0
    timer.join()
    # 10^5 runs would take hours; the samples in flight end within a few seconds.
    assert elapsed < 20
