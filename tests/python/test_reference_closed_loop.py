"""ltlc's closed loop against the independent NumPy reference of
tests/reference/closed_loop.py (complex-step gradient, RK4 with step doubling): the same
positions, φ, automaton states and controller vectors at every sample.

ltlc runs at tight tolerances here (rtol 1e-10, atol 1e-12), so that both are close to
the exact flow; at the default rtol 1e-6 the two differ by up to about 1e-4 just after
the blend's ramps start acting (docs/control.md, "The closed loop")."""

import csv
import json
import sys

import numpy as np

from conftest import PAPER, SOURCE_DIR, run_cli

sys.path.insert(0, str(SOURCE_DIR / "tests" / "reference"))
import closed_loop  # noqa: E402

COORDS = ["x_R1", "y_R1", "x_R2", "y_R2", "x_R3", "y_R3", "x_R4", "y_R4"]


def paper_inputs(tmp_path, starts=None):
    spec = json.loads(run_cli("spec", PAPER, "--json", check_rc=0).stdout)
    if starts:
        for robot, start in zip(spec["robots"], starts):
            robot["start"] = list(start)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(spec))
    run_cli("compile", path, "-o", tmp_path / "c", check_rc=0)
    delta = json.loads((tmp_path / "c" / "delta.json").read_text())
    return spec, path, delta


def ltlc_trace(tmp_path, path, horizon):
    run_cli("simulate", path, "-o", tmp_path / "s", "-q", "--set", f"horizon={horizon}",
            "--set", "rtol=1e-10", "--set", "atol=1e-12", check_rc=None)
    with open(tmp_path / "s" / "trace.csv") as f:
        return list(csv.DictReader(f))


def compare(spec, delta, rows, horizon):
    reason, ref, transitions = closed_loop.simulate(spec, delta, horizon=horizon, tol_abs=1e-9)
    assert len(ref) == len(rows)
    worst_x = worst_phi = 0.0
    for row, (t, x, state, vec, phi) in zip(rows, ref):
        assert abs(float(row["t"]) - t) < 1e-12
        assert row["state"] == state, f"t = {t}"
        assert [int(row[c]) for c in delta["controllers"]] == vec, f"t = {t}"
        xa = np.array([float(row[c]) for c in COORDS])
        worst_x = max(worst_x, float(np.abs(xa - x).max()))
        worst_phi = max(worst_phi, abs(float(row["phi"]) - phi))
    # trace.csv prints 9 significant digits: the comparison is at that resolution.
    assert worst_x < 1e-7, worst_x
    assert worst_phi < 1e-7, worst_phi
    return transitions


def test_paper_start_through_the_first_second(tmp_path):
    spec, path, delta = paper_inputs(tmp_path)
    rows = ltlc_trace(tmp_path, path, 1.0)
    assert compare(spec, delta, rows, 1.0) == []


def test_a_start_where_pd14_fires_early_and_the_fade_runs(tmp_path):
    # R1 starts 0.25 ahead of R4 (in x): pd14 fires at 0.91 s, and the fade from the
    # triangle to the diamond (ε3 = 0.5 s) ends inside the horizon.
    starts = [(0.0, 0.3), (-0.1, 0.4), (-0.1, 0.2), (-0.25, -0.3)]
    spec, path, delta = paper_inputs(tmp_path, starts)
    rows = ltlc_trace(tmp_path, path, 1.6)
    transitions = compare(spec, delta, rows, 1.6)
    assert [(round(t, 2), a, b) for t, a, b in transitions] == [(0.91, "A", "B")]
