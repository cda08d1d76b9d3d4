"""ltlc.compile and ltlc.Task against `ltlc compile` (the five files byte for byte, the
summary and its JSON), and Task.step against the entries of delta.json."""

import json
from pathlib import Path

import pytest

import ltlc
from conftest import SOURCE_DIR, SPECS, run_cli

ALL_SPECS = sorted(SPECS.glob("*.ltlc")) + sorted((SOURCE_DIR / "tests/codegen/specs").glob("*.ltlc"))


@pytest.mark.parametrize("path", ALL_SPECS, ids=lambda p: p.stem)
@pytest.mark.parametrize("mode,policy", [("paper", "fewest-first"), ("game", "sticky")])
def test_artifacts_match_cli(path, mode, policy, tmp_path):
    task = ltlc.compile(ltlc.load_spec(path), mode=mode, policy=policy)
    cli = run_cli("compile", path, "-o", tmp_path, "--mode", mode, "--policy", policy)
    assert cli.returncode == (0 if task.realizable else 1), cli.stderr
    files = task.files()
    assert sorted(files) == sorted(p.name for p in tmp_path.iterdir())
    for name, text in files.items():
        assert text == (tmp_path / name).read_text(), name
    assert task.to_json() == (tmp_path / "delta.json").read_text()
    assert task.delta == json.loads(files["delta.json"])
    assert cli.stdout.startswith(task.summary)
    js = run_cli("compile", path, "-o", tmp_path / "j", "--mode", mode, "--policy", policy,
                 "--json")
    assert task.report == json.loads(js.stdout)
    assert task.status == task.delta["status"]


def test_paper_task(paper_spec):
    task = ltlc.compile(paper_spec)
    assert task.realizable and task.status == "realizable" and task.explanation == ""
    assert task.states == ["A", "B", "C"]
    assert task.observations == ["pd14"] and task.controllers == ["pf1", "pst4", "pf2"]
    assert task.initial_state == "A" and task.initial_state_id == 0
    assert task.initial_observations == 0
    assert task.automaton.num_states == 3 and task.automaton.is_deterministic
    assert task.nonblocking.num_states == 3
    assert task.automaton.to_hoa() == task.files()["automaton.hoa"]
    # Paper Sec. V: in A with pd14 false, Δ drives pf1 and pst4.
    r = task.step("A", {"pd14": False})
    assert r.ok and r.next == "A" and r.active == ["pf1", "pst4"] and r.controllers == 0b011
    # The same through bits and through a list of the true observations.
    assert task.step(0, 0, 0).controllers == r.controllers
    r2 = task.step("A", ["pd14"], ["pf1", "pst4"])
    assert r2.next == task.step("A", 1, 0b011).next
    assert task.choose_initial({"pd14": False}) == "A"


def test_step_against_delta_json():
    checked = 0
    for path in ALL_SPECS:
        task = ltlc.compile(ltlc.load_spec(path))
        if not task.realizable:
            continue
        d = task.delta
        for state in d["states"]:
            for entry in state["entries"]:
                choice = entry["choice"]
                r = task.step(state["name"], entry["observations"], 0)
                if choice is None:
                    assert r.status == "no-activatable-label"
                    continue
                assert r.ok
                bits = sum(1 << i for i, v in enumerate(choice["controllers"]) if v)
                assert r.controllers == bits, (path.stem, state["name"], entry)
                assert r.next_id == choice["successor"]
                assert r.edge == choice["edge"]
                assert sorted(task.controllers[i] for i in range(len(task.controllers))
                              if (r.free >> i) & 1) == sorted(choice["free"])
                checked += 1
    assert checked > 10


def test_step_errors(paper_spec):
    task = ltlc.compile(paper_spec)
    with pytest.raises(ValueError, match="unknown observation 'nope'.*pd14"):
        task.step("A", {"nope": True})
    with pytest.raises(ValueError, match="unknown state 'Z'.*A, B, C"):
        task.step("Z", 0)
    with pytest.raises(ValueError, match="out of range"):
        task.step("A", 2)
    assert task.step(7, 0).status == "invalid-state"  # as Δ answers in C++


def test_must_refine_is_a_result():
    task = ltlc.compile(ltlc.load_spec(SPECS / "refine_needed.ltlc"))
    assert not task.realizable and task.status == "must-refine"
    assert task.explanation
    assert task.initial_state is None
    with pytest.raises(ValueError, match="must be refined"):
        task.step("A", 0)
    with pytest.raises(ValueError, match="must be refined"):
        task.controller()
    run = ltlc.simulate(task)
    assert run.status == "must-refine" and not run.ok
    assert run.explanation == task.explanation
    assert run.summary is None and len(run.t) == 0


def test_compile_options_are_checked(paper_spec):
    with pytest.raises(ValueError, match="mode must be"):
        ltlc.compile(paper_spec, mode="fast")
    with pytest.raises(ValueError, match="policy must be"):
        ltlc.compile(paper_spec, policy="random")


def test_save(paper_spec, tmp_path):
    task = ltlc.compile(paper_spec)
    paths = task.save(tmp_path / "out")
    assert sorted(Path(p).name for p in paths) == sorted(task.files())
    assert (tmp_path / "out" / "delta.json").read_text() == task.to_json()


def test_vectors_wider_than_64_bits():
    """A 128-phase chain has 128 controllers: Task.step's vectors are Python ints past bit
    63, equal to delta.json's entries read as bits, and accepted back as ints."""
    task = ltlc.compile(ltlc.load_spec(SOURCE_DIR / "tests/codegen/wide/chain128.ltlc"))
    assert task.realizable and len(task.controllers) > 64
    high = 0
    for state in task.delta["states"]:
        for entry in state["entries"]:
            choice = entry["choice"]
            if choice is None:
                continue
            r = task.step(state["name"], entry["observations"], 0)
            bits = sum(1 << i for i, v in enumerate(choice["controllers"]) if v)
            assert r.ok and r.controllers == bits, (state["name"], entry)
            obs = sum(1 << task.observations.index(n) for n, v in entry["observations"].items() if v)
            again = task.step(state["name"], obs, 0)
            assert again.controllers == bits and again.next == r.next
            high += bits >= 1 << 64
    assert high > 0
    with pytest.raises(ValueError):
        task.step(task.states[0], 0, 1 << len(task.controllers))
    with pytest.raises(ValueError):
        task.step(task.states[0], 0, -1)
