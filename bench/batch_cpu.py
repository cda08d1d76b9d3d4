#!/usr/bin/env python3
"""CPU time per formula of `ltlc translate -F FILE` for several ltlc builds in one run
(not part of CI; for changes meant to make the translation cheaper), and with --single
of one `translate -f FORMULA` process per formula too (the batch ratio of
docs/benchmarks.md, "Start-up").  The builds take turns in each of --rounds rounds and
the best round counts: the machine is shared, so only ratios within one run mean much.

  bench/batch_cpu.py [--rounds N] [--single] LTLC[,LTLC...] FILE.ltl [FILE.ltl ...]
"""
import argparse
import os
import resource
import subprocess


def child_cpu_s():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd):
    c0 = child_cpu_s()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return child_cpu_s() - c0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("builds", help="comma-separated ltlc executables")
    ap.add_argument("files", nargs="+")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--single", action="store_true", help="also one process per formula")
    args = ap.parse_args()
    builds = args.builds.split(",")
    for path in args.files:
        with open(path) as fh:
            formulas = [l.strip() for l in fh if l.strip() and not l.lstrip().startswith("#")]
        n = len(formulas)
        batch = {b: [] for b in builds}
        single = {b: [] for b in builds}
        for _ in range(args.rounds):
            for b in builds:
                batch[b].append(run([b, "translate", "-F", path]) * 1000.0 / n)
                if args.single:
                    single[b].append(sum(run([b, "translate", "-f", f]) for f in formulas)
                                     * 1000.0 / n)
        for b in builds:
            line = "%s (%d formulas), %s: -F %.3f ms per formula" % (
                os.path.basename(path), n, b, min(batch[b]))
            if args.single:
                line += ", one process per formula %.3f ms, CPU ratio %.2f" % (
                    min(single[b]), min(single[b]) / min(batch[b]))
            print(line, flush=True)


if __name__ == "__main__":
    main()
