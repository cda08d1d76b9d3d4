"""ltlc.Controller against the generated C++ controller (`ltlc codegen`, driven by
controller_oracle.cpp) on random sequences: the observation bits, every Δ step, the
velocities with fading, φ and ∇φ must be the same numbers."""

import os
import subprocess

import numpy as np
import pytest

import ltlc
from conftest import SPECS


def oracle(stem, x0, rows):
    exe = os.environ.get("LTLC_CONTROLLER_ORACLE")
    if not exe:
        pytest.fail("LTLC_CONTROLLER_ORACLE is not set (run the tests through ctest)")
    lines = [" ".join(repr(float(v)) for v in x0)]
    for t, x, timers, tp, xp in rows:
        lines.append(" ".join(repr(float(v)) for v in [t, *x, *timers, tp, *xp]))
    done = subprocess.run([exe, stem], input="\n".join(lines) + "\n", capture_output=True,
                          text=True, timeout=60, check=True)
    return [[float(v) for v in line.split()] for line in done.stdout.splitlines()]


# Configurations visited in the middle of a sequence, where the observations change:
# timer3's `held` needs the line formation (x = -0.8, 0.2 apart); the paper's pd14 needs
# x(R1) - x(R4) >= 0.3 (R1 ahead of R4, as after pf1 & pst4).
FORMATIONS = {"timer3": np.array([-0.8, 0.2, -0.8, 0.0, -0.8, -0.2]),
              "loizou2004": np.array([-0.5, 0.1, -0.7, 0.1, -0.9, -0.1, -0.85, -0.1])}


def random_rows(spec, rng, n, timers):
    """n sampling instants: positions moving from the start towards the goals with noise
    (so that observations change), timers increasing, and a probe point between samples."""
    start, goal = spec.start.reshape(-1), spec.goal.reshape(-1)
    ts = spec.simulation["sampling_period"]
    via = FORMATIONS.get(spec.name)
    rows, clock = [], np.zeros(timers)
    for k in range(n):
        a = min(1.0, k / (0.6 * n))
        x = (1 - a) * start + a * goal + rng.normal(0, 0.03, start.shape)
        if via is not None and n // 3 <= k < 2 * n // 3:
            x = via + rng.normal(0, 0.005, start.shape)
        clock = clock + rng.uniform(0, 0.2, timers)
        tp = k * ts + rng.uniform(0, ts)
        xp = x + rng.normal(0, 0.005, start.shape)
        rows.append((k * ts, x, clock.copy(), tp, xp))
    return rows


@pytest.mark.parametrize("stem,seed", [("loizou2004", 1), ("loizou2004", 2), ("timer3", 3),
                                       ("timer3", 4)])
def test_controller_matches_generated_cpp(stem, seed):
    spec = ltlc.load_spec(SPECS / f"{stem}.ltlc")
    task = ltlc.compile(spec)
    rng = np.random.default_rng(seed)
    timers = len(ltlc.simulate(task, horizon=0.01).timer_names)
    rows = random_rows(spec, rng, 300, timers)
    x0 = spec.start.reshape(-1) + rng.normal(0, 0.01, spec.dimension)
    want = oracle(stem, x0, rows)
    assert len(want) == len(rows)
    c = task.controller(start=x0)
    dim = spec.dimension
    states, statuses = set(), set()
    for (t, x, clock, tp, xp), w in zip(rows, want):
        obs = c.observe(x, clock if timers else None)
        r = c.step(obs, t=t)
        got_ints = [obs, r.next_id, r.controllers, r.free, r.edge,
                    ["ok", "no-activatable-label", "invalid-state"].index(r.status)]
        assert got_ints == [int(v) for v in w[:6]], (t, got_ints, w[:6])
        u = c.velocity(x, t)
        up = c.velocity(xp, tp)
        phi, grad, _ = c.navigation(x)
        got = np.concatenate([u, up, [phi], grad])
        np.testing.assert_allclose(got, w[6:], rtol=1e-12, atol=1e-14)
        assert len(w) == 6 + 3 * dim + 1
        states.add(r.next)
        statuses.add(r.status)
    # The sequences exercise more than one state (a transition and a fade after it).
    assert len(states) >= 2, states


def test_controller_interface(paper_spec):
    task = ltlc.compile(paper_spec)
    c = task.controller()
    assert not c.started and c.samples == 0
    x = paper_spec.start
    obs = c.observe(x)
    assert obs == task.initial_observations
    r = c.step(obs)
    assert c.started and c.state_name == task.initial_state and c.active == r.active
    assert r.active == ["pf1", "pst4"]
    u = c.velocity(x)
    assert u.shape == (4, 2)  # the shape of x
    assert c.velocity(x.reshape(-1)).shape == (8,)
    phi, grad, feasible = c.navigation(x)
    assert feasible and 0 < phi < 1 and grad.shape == (4, 2)
    assert c.timer_rates().shape == (0,)
    c.reset()
    assert not c.started and c.samples == 0


def test_controller_bad_inputs(paper_spec):
    task = ltlc.compile(paper_spec)
    c = task.controller()
    with pytest.raises(ValueError, match=r"x: expected shape \(4, 2\) or \(8,\), got \(3,\)"):
        c.observe(np.zeros(3))
    with pytest.raises(ValueError, match="x: expected numbers, got dtype bool"):
        c.observe(np.zeros((4, 2), bool))
    with pytest.raises(ValueError, match="timers: expected shape"):
        c.observe(paper_spec.start, np.zeros(2))
    with pytest.raises(ValueError, match="start: expected shape"):
        task.controller(start=np.zeros(5))
    c.step(0, x=paper_spec.start)
    timed = ltlc.compile(ltlc.load_spec(SPECS / "timer3.ltlc")).controller()
    with pytest.raises(ValueError, match="read virtual timers"):
        timed.observe(np.zeros(6))
    fresh = task.controller()
    fresh.step(0, x=paper_spec.start)
    fresh2 = task.controller()
    fresh2.step(0)  # the first step needs no x: nothing is faded yet
    with pytest.raises(ValueError, match="pass x"):
        fresh2.step(0)
