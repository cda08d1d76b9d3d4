"""The GIL is released in long calls, the symbolic lock keeps BuDDy and the formula table
consistent across Python threads, and Ctrl-C interrupts a simulation."""

import _thread
import os
import signal
import threading
import time

import pytest

import ltlc


@pytest.fixture(scope="module")
def paper_task(paper_spec):
    return ltlc.compile(paper_spec)


@pytest.fixture(scope="module")
def endless(paper_spec):
    """A run that does not converge, so that it lasts until interrupted: the flow's final
    errors stall at about 1e-14 (rounding at the goal), far above this goal tolerance."""
    return ltlc.compile(paper_spec.with_overrides(goal_tolerance=1e-300, horizon=1e4))


def test_simulate_releases_the_gil(endless):
    done = threading.Event()

    def work():
        ltlc.simulate(endless, horizon=20)  # about 2000 samples
        done.set()

    worker = threading.Thread(target=work)
    buckets = set()
    t0 = time.monotonic()
    worker.start()
    while not done.is_set():
        buckets.add(int((time.monotonic() - t0) / 0.01))
    elapsed = time.monotonic() - t0
    worker.join()
    # The main thread ran in most 10 ms slices of the simulation (with room for a loaded
    # machine); had the simulation held the GIL, it would have run in one or two.
    assert elapsed > 0.1
    assert len(buckets) >= 0.3 * elapsed / 0.01


def test_translations_in_threads_agree_with_serial():
    formulas = ["GF a & GF b -> G(c -> F d)", "G(a -> X(b U c))", "F G a | G F b",
                "(a U b) W (c R d)", "G g & ((pf1 & pst4) W (pd14 & X G pf2))"]
    serial = {f: ltlc.translate(f, determinism="nondeterministic").to_hoa() for f in formulas}
    errors, results = [], []

    def work(k):
        try:
            for i in range(20):
                f = formulas[(i + k) % len(formulas)]
                a = ltlc.translate(f, determinism="nondeterministic")
                results.append(a.to_hoa() == serial[f])
                ltlc.parse(f)  # formula objects made and dropped concurrently
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 80 and all(results)


def test_simulations_in_threads_agree(paper_task):
    want = ltlc.simulate(paper_task, horizon=3).trace_csv()
    got = []
    threads = [threading.Thread(target=lambda: got.append(
        ltlc.simulate(paper_task, horizon=3).trace_csv())) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert got == [want] * 3


@pytest.mark.parametrize("how", ["interrupt_main", "SIGINT"])
def test_ctrl_c_interrupts_simulate(endless, how):
    def fire():
        if how == "SIGINT":
            os.kill(os.getpid(), signal.SIGINT)
        else:
            _thread.interrupt_main()

    timer = threading.Timer(0.3, fire)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ltlc.simulate(endless)
    elapsed = time.monotonic() - t0
    timer.join()
    # A whole run would take far longer (10^4 s of simulated time, 10^6 samples).
    assert elapsed < 5


def test_progress_callback_errors_propagate(paper_task):
    class Stop(Exception):
        pass

    def progress(t, h):
        if t > 0:
            raise Stop()

    with pytest.raises(Stop):
        ltlc.simulate(paper_task, progress=progress)
