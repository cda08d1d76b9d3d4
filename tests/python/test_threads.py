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
        ltlc.simulate(endless, horizon=200)  # about 20000 samples, a fraction of a second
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


def test_progress_callback_errors_propagate(endless):
    class Stop(Exception):
        pass

    def progress(t, h):
        if t > 0:
            raise Stop()

    # The callback runs at most every 50 ms, so the run must last longer than that: the
    # paper's whole run now takes about as long.
    with pytest.raises(Stop):
        ltlc.simulate(endless, progress=progress)


# A translation that runs for minutes (30 independent eventualities: the
# automaton must remember which have been met), so that only an interrupt ends it.
LONG_FORMULA = " & ".join(f"F p{i}" for i in range(30))

LONG_SPEC = "\n".join(
    ["task long", "workspace center (0, 0) radius 1.5",
     "robot R1 radius 0.05 start (-1, 0) goal (1, 0)", "global g",
     "controller c", "  moves R1", "  x(R1) = 0", "  y(R1) = 0"]
    + [f"observation o{i}: x(R1) >= {i / 40}" for i in range(30)]
    + ["formula G g & " + " & ".join(f"F o{i}" for i in range(30))]) + "\n"


def interrupt_soon():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("call", ["translate", "compile", "check"])
def test_ctrl_c_interrupts_symbolic_calls(call):
    """translate, compile and check hold the symbolic lock and so cannot ask Python for
    signals: a SIGINT is polled by the library (python/src/interrupt.h)."""
    spec = ltlc.load_spec(LONG_SPEC) if call == "compile" else None
    columns = {"t": [0.0, 0.01], **{f"p{i}": [0, 1] for i in range(30)}}
    t0 = time.monotonic()
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        if call == "translate":
            ltlc.translate(LONG_FORMULA)
        elif call == "compile":
            ltlc.compile(spec)
        else:
            ltlc.check(columns, formula=LONG_FORMULA)
    elapsed = time.monotonic() - t0
    timer.join()
    # Uninterrupted, each call runs for minutes; the bound leaves room for a loaded machine.
    assert elapsed < 30
    # Nothing was left half-built: the lock is free and the next call is exact.
    a = ltlc.translate("G F a")
    assert a.to_hoa() == ltlc.translate("G F a").to_hoa()
    assert "States: 1" in a.to_hoa()


def test_symbolic_calls_in_other_threads_ignore_ctrl_c():
    """Only the main thread is interrupted (as Python does): a translation in a worker
    thread finishes while the main thread gets the KeyboardInterrupt."""
    result = []
    worker = threading.Thread(target=lambda: result.append(ltlc.translate("G(a -> F b)")))
    with pytest.raises(KeyboardInterrupt):
        timer = interrupt_soon()
        worker.start()
        ltlc.translate(LONG_FORMULA)
    timer.join()
    worker.join()
    assert len(result) == 1 and "States: 2" in result[0].to_hoa()
