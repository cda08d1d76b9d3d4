#!/usr/bin/env python3
"""Start-up of several commands, one process of each in turn, on a shared machine.

Usage: bench/startup_rounds.py [--rounds N] [--ref NAME] NAME=COMMAND ...
e.g.   bench/startup_rounds.py --rounds 400 --ref ltl2ba true=/bin/true \\
           ltl2ba='ltl2ba -f p' base='BASE_LTLC translate -f p' \\
           new='build/release/cli/ltlc translate -f p'

hyperfine runs all processes of one command before the next, so a change of the load
during the run falls on one command only.  Here each round starts one process of every
command (posix_spawn, output to /dev/null, the order rotated from round to round), and
the table gives, per command, the median wall time (from spawn to reaped), the median
CPU time (user + system, from wait4) and the median over the rounds of its wall time
divided by that of --ref in the same round: a ratio that the load moves much less than
the times themselves.
"""
import argparse
import os
import shlex
import shutil
import statistics
import time


def run_once(argv, devnull):
    t0 = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, os.environ,
                         file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                       (os.POSIX_SPAWN_DUP2, devnull, 2)])
    _, status, ru = os.wait4(pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit("startup_rounds: %s failed" % shlex.join(argv))
    return wall * 1e3, (ru.ru_utime + ru.ru_stime) * 1e3


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=300)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--ref", help="the command the ratios divide by (default: the first)")
    ap.add_argument("commands", nargs="+", metavar="NAME=COMMAND")
    a = ap.parse_args()
    cmds = {}
    for c in a.commands:
        name, _, command = c.partition("=")
        argv = shlex.split(command)
        if "/" not in argv[0]:
            found = shutil.which(argv[0])
            if found is None:
                raise SystemExit("startup_rounds: %s is not on PATH" % argv[0])
            argv[0] = found
        cmds[name] = argv
    names = list(cmds)
    ref = a.ref or names[0]
    wall = {n: [] for n in names}
    cpu = {n: [] for n in names}
    ratio = {n: [] for n in names}
    devnull = os.open(os.devnull, os.O_WRONLY)
    for r in range(a.warmup + a.rounds):
        order = names[r % len(names):] + names[:r % len(names)]
        this = {n: run_once(cmds[n], devnull) for n in order}
        if r < a.warmup:
            continue
        for n in names:
            wall[n].append(this[n][0])
            cpu[n].append(this[n][1])
            ratio[n].append(this[n][0] / this[ref][0])
    load = os.getloadavg()[0]
    print("%d rounds, load average %.1f at the end; ratio = median of the per-round "
          "wall time / %s's" % (a.rounds, load, ref))
    print("| command | median wall ms | median CPU ms | ratio to %s |" % ref)
    print("|---|---|---|---|")
    for n in names:
        print("| %s | %.2f | %.2f | %.3f |" % (n, statistics.median(wall[n]),
                                              statistics.median(cpu[n]),
                                              statistics.median(ratio[n])))


if __name__ == "__main__":
    main()
