#!/usr/bin/env python3
"""Automata benchmark: ltlc vs Spot, LTL2BA, spin -f and lbt on the formula sets.

Run through bench/automata.sh (which installs spin and lbt and builds ltlc).
For every formula of FORMULA_DIR/*.ltl, in one run and side by side, with
each of these tools that is on PATH (--tools selects some):

  * ltlc translate --stats --json        (transition-based generalized Büchi)
  * ltlc translate --ba --stats --json   (state-based Büchi, as spin's)
  * Spot's ltl2tgba (its default: a small transition-based generalized
    Büchi automaton, the same kind as ltlc's default; states and edges from
    --stats)
  * LTL2BA -f  (never claim, from `ltlc parse --syntax spin`)
  * spin -f  (never claim; states = labels, edges = `-> goto` options + `skip`)
  * lbt      (LBT input from `ltlc parse --syntax lbt`, propositions renamed
              p0, p1, ... because lbt only reads such names; states and
              transitions counted from its output)

Then the start-up: each tool on `p`, `GFa` and the paper's formula
(FORMULA_DIR/paper.ltl, first line), --startup-runs processes each (the tools
taking turns), median wall time and peak resident memory; `ltlc compile` of
specs/loizou2004.ltlc; and the batch ratio, `translate -F FILE` against one
process per formula.  --startup-only measures and rewrites only these.

Every tool is timed the same way: wall-clock time of the whole process
(start-up included), best of --repeat runs; ltlc's own translation time is
reported too.  A tool that fails, times out or does not support the formula
(Debian's spin is built without X) gets "n/a" and is left out of the ratio.
Writes a Markdown section into docs/benchmarks.md (between markers) and the
per-formula numbers into bench/results/automata.csv.
"""

import argparse
import csv
import shlex
import shutil
import statistics
import glob
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

BEGIN = "<!-- automata-bench:begin -->"
END = "<!-- automata-bench:end -->"
STARTUP_BEGIN = "<!-- automata-startup:begin -->"
STARTUP_END = "<!-- automata-startup:end -->"


# --cpu: per-formula times are the CPU time (user + system) of the process instead of
# its wall time, which on a loaded machine mostly measures the other jobs.
CPU_TIME = False


def child_cpu_s():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def run(cmd, stdin=None, timeout=60):
    t0 = time.perf_counter()
    c0 = child_cpu_s()
    try:
        p = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, "timeout"
    dt = (time.perf_counter() - t0) * 1000.0
    if CPU_TIME:
        dt = (child_cpu_s() - c0) * 1000.0
    return p, dt, None


def best_of(n, fn):
    """Best of n runs; a run slower than one second is not repeated."""
    best = None
    for _ in range(n):
        r = fn()
        if r is None:
            return None
        if best is None or r["wall_ms"] < best["wall_ms"]:
            best = r
        if r["wall_ms"] > 1000.0:
            break
    return best


def ltlc_stats(ltlc, formula, extra, timeout, max_states):
    p, dt, err = run([ltlc, "translate", "--stats", "--json", "--max-states", str(max_states)]
                     + extra + ["-f", formula], timeout=timeout)
    if err or p.returncode != 0:
        return None
    j = json.loads(p.stdout)[0]
    return {"states": j["states"], "edges": j["edges"], "wall_ms": dt,
            "internal_ms": j.get("time_ms"), "det": j["deterministic"], "acc": j["acc_sets"]}


def ltlc_print(ltlc, formula, syntax):
    p, _, err = run([ltlc, "parse", "--syntax", syntax, formula])
    if err or p.returncode != 0:
        return None
    return p.stdout.split("\t")[0].strip()


def count_never_claim(text):
    """States and edges of a Promela never claim printed by spin -f.

    Consecutive labels (`accept_init:` then `T0_init:`) name one state.
    `:: atomic { g -> assert(!g) }` is spin's shortcut for an edge into the
    accepting sink `accept_all`, and `skip` is that sink's true self-loop.
    """
    body = text[text.find("{") + 1:]
    body = re.sub(r"/\*.*?\*/", " ", body, flags=re.S)
    states = 0
    edges = 0
    previous_was_label = False
    for line in body.splitlines():
        line = line.strip()
        if not line:
            continue
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:(?!:)\s*(.*)$", line)
        if m:
            if not previous_was_label:
                states += 1
            previous_was_label = True
            line = m.group(2).strip()
            if not line:
                continue
        previous_was_label = False
        edges += len(re.findall(r"->\s*goto\s+[A-Za-z_]", line))
        edges += len(re.findall(r"\bassert\s*\(", line))
        edges += len(re.findall(r"\bskip\b", line))
    return states, edges


def spot_stats(formula, timeout):
    p, dt, err = run(["ltl2tgba", "--stats=%s %e", "-f", formula], timeout=timeout)
    if err or p.returncode != 0:
        return None
    s, e = p.stdout.split()
    return {"states": int(s), "edges": int(e), "wall_ms": dt}


def ltl2ba_stats(formula_spin, timeout):
    p, dt, err = run(["ltl2ba", "-f", formula_spin], timeout=timeout)
    if err or p.returncode != 0 or "never" not in p.stdout:
        return None
    s, e = count_never_claim(p.stdout)
    return {"states": s, "edges": e, "wall_ms": dt}


def peak_rss_mib(cmd):
    """Peak resident set (MiB) of one process, from GNU time (a child forked from
    Python reports Python's own resident set as its peak)."""
    if not os.path.exists("/usr/bin/time"):
        return None
    p = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    return int(p.stderr.strip().splitlines()[-1]) / 1024.0


def startup_interleaved(cmds, runs):
    """Median wall time (ms) of `runs` processes of each command, its peak
    resident set (MiB) and its mean CPU time (user + system, ms; from hyperfine
    only, else None).  With hyperfine on PATH, hyperfine runs them (no shell,
    10 warm-up runs each, all commands in one hyperfine run); otherwise the
    commands take turns from Python (one process of each, then the next round),
    so that the load of a shared machine falls on all alike, and Python's fork
    adds a few milliseconds to every tool.  A command that fails gets None."""
    if shutil.which("hyperfine"):
        with tempfile.TemporaryDirectory() as tmp:
            out = {}
            keys = list(cmds)
            js = os.path.join(tmp, "h.json")
            p = subprocess.run(["hyperfine", "-N", "-i", "-w", "10", "-r", str(runs),
                                "--export-json", js] + [shlex.join(cmds[k]) for k in keys],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if p.returncode == 0:
                with open(js) as fh:
                    results = json.load(fh)["results"]
                for k, r in zip(keys, results):
                    ok = all(c == 0 for c in r.get("exit_codes", [0]))
                    cpu = (r["user"] + r["system"]) * 1000.0 if "user" in r else None
                    out[k] = (r["median"] * 1000.0, peak_rss_mib(cmds[k]), cpu) if ok else None
                return out
    walls = {k: [] for k in cmds}
    failed = set()
    for _ in range(runs):
        for k, cmd in cmds.items():
            if k in failed:
                continue
            t0 = time.perf_counter()
            p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            walls[k].append((time.perf_counter() - t0) * 1000.0)
            if p.returncode != 0:
                failed.add(k)
    return {k: None if k in failed else (statistics.median(walls[k]), peak_rss_mib(cmd), None)
            for k, cmd in cmds.items()}


def batch_ratio(ltlc, path, rounds):
    """Per-formula wall and CPU time (ms) of `ltlc translate` over the formulas of
    `path`, one process per formula against one `translate -F path` process; the
    best of `rounds` rounds of each, the two modes taking turns."""
    with open(path) as fh:
        formulas = [l.strip() for l in fh if l.strip() and not l.lstrip().startswith("#")]
    single, batch, single_cpu, batch_cpu = [], [], [], []
    for _ in range(rounds):
        t0, c0 = time.perf_counter(), child_cpu_s()
        for f in formulas:
            subprocess.run([ltlc, "translate", "-f", f], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
        single.append((time.perf_counter() - t0) * 1000.0)
        single_cpu.append((child_cpu_s() - c0) * 1000.0)
        t0, c0 = time.perf_counter(), child_cpu_s()
        subprocess.run([ltlc, "translate", "-F", path], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        batch.append((time.perf_counter() - t0) * 1000.0)
        batch_cpu.append((child_cpu_s() - c0) * 1000.0)
    n = len(formulas)
    return n, min(single) / n, min(batch) / n, min(single_cpu) / n, min(batch_cpu) / n


def startup_section(args, tools):
    """The start-up and batch tables (between their own markers, which
    --startup-only replaces alone)."""
    label = {"ltlc": "ltlc", "spot": "Spot ltl2tgba", "ltl2ba": "LTL2BA", "spin": "spin",
             "base": "baseline ltlc"}
    out = [STARTUP_BEGIN, ""]
    paper = ""
    paper_file = os.path.join(args.formulas, "paper.ltl")
    if os.path.exists(paper_file):
        with open(paper_file) as fh:
            paper = next((l.strip() for l in fh if l.strip() and not l.startswith("#")), "")
    small = [("p", "p"), ("GFa", "G F a")] + ([("paper", paper)] if paper else [])
    cmds = {"ltlc": lambda f: [args.ltlc, "translate", "-f", f],
            "spot": lambda f: ["ltl2tgba", "-f", f],
            "ltl2ba": lambda f: ["ltl2ba", "-f", ltlc_print(args.ltlc, f, "spin")],
            "spin": lambda f: ["spin", "-f", ltlc_print(args.ltlc, f, "spin")],
            "base": lambda f: [args.baseline, "translate", "-f", f]}
    # --baseline: another ltlc build in the same hyperfine runs (its ratio to the new one
    # is then free of the load, which falls on both alike).
    st_tools = [t for t in ("ltlc", "base", "spot", "ltl2ba", "spin")
                if t in tools or (t == "base" and args.baseline)]
    # The baseline's path is a local build; the table names it by its role.
    command = args.command.replace(args.baseline, "BASE_LTLC") if args.baseline else args.command
    out.append("Start-up (measured by `%s`%s: %d processes per formula and tool, %s; "
               "median wall time, peak resident set):"
               % (command, ", BASE_LTLC being the build before the change" if args.baseline else "",
                  args.startup_runs,
                  "timed by `hyperfine -N` in one run" if shutil.which("hyperfine")
                  else "the tools taking turns in one run, started from Python"))
    out.append("")
    base = "ltl2ba" if "ltl2ba" in st_tools and "ltlc" in st_tools else None
    out.append("| formula | " + " | ".join("%s ms | MiB" % label[t] for t in st_tools) +
               (" | ltlc / LTL2BA |" if base else " |"))
    out.append("|---|" + "---|---|" * len(st_tools) + ("---|" if base else ""))
    cpu_rows = []
    for name, f in small:
        m = startup_interleaved({t: cmds[t](f) for t in st_tools}, args.startup_runs)
        if all(m[t] is not None and m[t][2] is not None for t in st_tools):
            cpu_rows.append((name, [m[t][2] for t in st_tools],
                             m["ltlc"][2] / m[base][2] if base else None))
        cells = ["n/a | n/a" if m[t] is None else "%.1f | %s" % (
            m[t][0], "n/a" if m[t][1] is None else "%.1f" % m[t][1]) for t in st_tools]
        if base:
            cells.append("n/a" if m["ltlc"] is None or m[base] is None
                         else "%.2f" % (m["ltlc"][0] / m[base][0]))
        out.append("| %s | %s |" % (name if name != "paper" else "the paper's (`%s`)" % f,
                                    " | ".join(cells)))
    out.append("")
    if cpu_rows:
        # On a shared machine the wall medians move with the load; CPU time less so.
        out.append("CPU time (user + system, mean over the same processes), ms:")
        out.append("")
        out.append("| formula | " + " | ".join(label[t] for t in st_tools) +
                   (" | ltlc / LTL2BA |" if base else " |"))
        out.append("|---|" + "---|" * len(st_tools) + ("---|" if base else ""))
        for name, cpus, ratio in cpu_rows:
            out.append("| %s | %s |" % (name, " | ".join("%.2f" % c for c in cpus) +
                                        (" | %.2f" % ratio if ratio is not None else "")))
        out.append("")
    spec = os.path.join(os.path.dirname(os.path.abspath(args.formulas)), "..", "specs",
                        "loizou2004.ltlc")
    if os.path.exists(spec):
        with tempfile.TemporaryDirectory() as tmp:
            m = startup_interleaved({"compile": [args.ltlc, "compile", spec, "-o", tmp]},
                                    args.startup_runs)["compile"]
        if m is not None:
            out.append("`ltlc compile specs/loizou2004.ltlc -o DIR` (the paper's spec: "
                       "translation, pruning, Δ, five files written): median %.1f ms%s, "
                       "peak %.1f MiB over %d processes." % (
                           m[0], "" if m[2] is None else " (%.1f ms of CPU)" % m[2],
                           m[1] or 0.0, args.startup_runs))
            out.append("")
    sets = [("random formulas", "random.ltl"), ("Dwyer et al. patterns", "dac.ltl"),
            ("Somenzi-Bloem", "sb.ltl")]
    rows = []
    for name, file in sets:
        path = os.path.join(args.formulas, file)
        if os.path.exists(path):
            n, single, batch, single_cpu, batch_cpu = batch_ratio(args.ltlc, path, 3)
            rows.append("| %s | %d | %.2f | %.2f | %.1f | %.2f | %.2f | %.1f |" % (
                name, n, single, batch, single / batch, single_cpu, batch_cpu,
                single_cpu / batch_cpu))
    if rows:
        out.append("Batch: `ltlc translate -F FILE` against one `ltlc translate -f FORMULA` "
                   "process per formula (wall and CPU time per formula, the best of 3 rounds, "
                   "the two modes taking turns; the processes are started from Python):")
        out.append("")
        out.append("| formulas | n | one process per formula, ms | `-F FILE`, ms | ratio "
                   "| CPU ms, one per formula | CPU ms, `-F` | CPU ratio |")
        out.append("|---|---|---|---|---|---|---|---|")
        out += rows
        out.append("")
    out.append(STARTUP_END)
    return out


def spin_stats(formula_spin, timeout):
    p, dt, err = run(["spin", "-f", formula_spin], timeout=timeout)
    if err or p.returncode != 0 or "never" not in p.stdout:
        return None
    s, e = count_never_claim(p.stdout)
    return {"states": s, "edges": e, "wall_ms": dt}


LBT_OPERATORS = {"!", "&", "|", "i", "e", "^", "X", "F", "G", "U", "V", "R", "t", "f"}


def rename_for_lbt(lbt_formula):
    names = {}
    out = []
    for tok in lbt_formula.split():
        if tok in LBT_OPERATORS:
            out.append(tok)
        else:
            out.append(names.setdefault(tok, "p%d" % len(names)))
    return " ".join(out)


def count_lbt(text):
    lines = [l.split() for l in text.strip().splitlines() if l.strip()]
    n = int(lines[0][0])
    edges = 0
    i = 1
    for _ in range(n):
        i += 1  # state line: id initial acc... -1
        while lines[i] != ["-1"]:
            edges += 1
            i += 1
        i += 1
    return n, edges


def lbt_stats(formula_lbt, timeout):
    p, dt, err = run(["lbt"], stdin=formula_lbt + "\n", timeout=timeout)
    if err or p.returncode != 0 or not p.stdout.strip():
        return None
    try:
        s, e = count_lbt(p.stdout)
    except (IndexError, ValueError):
        return None
    return {"states": s, "edges": e, "wall_ms": dt}


def fmt_ms(v):
    return "n/a" if v is None else ("%.1f" % v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--ltlc", required=True)
    ap.add_argument("--formulas", required=True, help="directory with *.ltl families")
    ap.add_argument("--doc", required=True, help="docs/benchmarks.md to update")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-states", type=int, default=100000)
    ap.add_argument("--command", default="bench/automata.sh")
    ap.add_argument("--tools", default="ltlc,ltlc_ba,spot,ltl2ba,spin,lbt",
                    help="comma-separated subset of ltlc,ltlc_ba,spot,ltl2ba,spin,lbt")
    ap.add_argument("--startup-runs", type=int, default=20)
    ap.add_argument("--baseline", default=None,
                    help="another ltlc executable timed with the others in the start-up table")
    ap.add_argument("--startup-only", action="store_true",
                    help="measure only the start-up and batch tables and replace them alone")
    ap.add_argument("--ltlcross", action="store_true",
                    help="also run Spot's ltlcross on every formula with ltl2tgba and ltlc")
    ap.add_argument("--cpu", action="store_true",
                    help="per-formula times are CPU time (user + system), not wall time")
    args = ap.parse_args()
    global CPU_TIME
    CPU_TIME = args.cpu
    executable = {"spot": "ltl2tgba", "ltl2ba": "ltl2ba", "spin": "spin", "lbt": "lbt"}
    tools = [t for t in args.tools.split(",")
             if t in ("ltlc", "ltlc_ba") or (t in executable and shutil.which(executable[t]))]
    base = "spot" if "spot" in tools else ("spin" if "spin" in tools else None)
    if args.startup_only:
        with open(args.doc) as fh:
            text = fh.read()
        if STARTUP_BEGIN not in text or STARTUP_END not in text:
            sys.exit("automata_bench: %s has no start-up markers: run without --startup-only"
                     % args.doc)
        section = "\n".join(startup_section(args, tools))
        text = (text[:text.index(STARTUP_BEGIN)] + section
                + text[text.index(STARTUP_END) + len(STARTUP_END):])
        with open(args.doc, "w") as fh:
            fh.write(text)
        print(section)
        return

    rows = []
    for path in sorted(glob.glob(os.path.join(args.formulas, "*.ltl"))):
        family = os.path.splitext(os.path.basename(path))[0]
        with open(path) as fh:
            formulas = [l.strip() for l in fh if l.strip() and not l.lstrip().startswith("#")]
        for k, f in enumerate(formulas, 1):
            r = {"family": family, "index": k, "formula": f}
            fs = ltlc_print(args.ltlc, f, "spin") if {"spin", "ltl2ba"} & set(tools) else None
            fl = ltlc_print(args.ltlc, f, "lbt") if "lbt" in tools else None
            measure = {
                "ltlc": lambda: ltlc_stats(args.ltlc, f, [], args.timeout, args.max_states),
                "ltlc_ba": lambda: ltlc_stats(args.ltlc, f, ["--ba"], args.timeout,
                                              args.max_states),
                "spot": lambda: spot_stats(f, args.timeout),
                "ltl2ba": lambda: ltl2ba_stats(fs, args.timeout) if fs else None,
                "spin": lambda: spin_stats(fs, args.timeout) if fs else None,
                "lbt": lambda: lbt_stats(rename_for_lbt(fl), args.timeout) if fl else None,
            }
            for t in tools:
                r[t] = best_of(args.repeat, measure[t])
            rows.append(r)
            print("%-16s %3d  %s" % (family, k, " ".join(
                "%s=%s" % (t, ("%d/%d" % (r[t]["states"], r[t]["edges"])) if r[t] else "n/a")
                for t in tools)), file=sys.stderr)
    os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    with open(args.csv, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["family", "index", "formula"]
                   + [f"{t}_{m}" for t in tools for m in ("states", "edges", "wall_ms")]
                   + ["ltlc_internal_ms"])
        for r in rows:
            line = [r["family"], r["index"], r["formula"]]
            for t in tools:
                x = r[t]
                line += ([x["states"], x["edges"], "%.2f" % x["wall_ms"]] if x else ["", "", ""])
            line.append("%.3f" % r["ltlc"]["internal_ms"] if r["ltlc"] and r["ltlc"]["internal_ms"]
                        is not None else "")
            w.writerow(line)

    families = sorted({r["family"] for r in rows})

    def agg(rs, tool):
        ok = [r[tool] for r in rs if r[tool]]
        if not ok:
            return None
        return {"n": len(ok), "states": sum(x["states"] for x in ok),
                "edges": sum(x["edges"] for x in ok), "wall_ms": sum(x["wall_ms"] for x in ok)}

    def cell(a, total):
        if a is None:
            return "n/a | n/a | n/a"
        miss = "" if a["n"] == total else " (%d/%d)" % (a["n"], total)
        return "%d%s | %d | %.0f" % (a["states"], miss, a["edges"], a["wall_ms"])

    label = {"ltlc": "ltlc", "ltlc_ba": "ltlc --ba", "spot": "Spot ltl2tgba",
             "ltl2ba": "LTL2BA", "spin": "spin", "lbt": "lbt"}
    out = [BEGIN, "", "## Automata: ltlc and other translators", "",
           "Tools: " + ", ".join(label[t] for t in tools) + ".  "
           + ("Measured by `%s` (one run, all tools side by side; "
              + ("CPU time (user + system)" if CPU_TIME else "wall-clock time") + " of each process "
           "including start-up, best of %d (runs over 1 s are not repeated); timeout %gs per run).  `ltlc` is the default "
           "transition-based generalized Büchi output, `ltlc --ba` the state-based Büchi "
           "automaton (the same kind as spin's and LTL2BA's never claims); Spot's `ltl2tgba` "
           "default is a transition-based generalized Büchi automaton; lbt outputs generalized Büchi "
           "automata with state acceptance.  Sums per family over the formulas a tool "
           "handled; `(k/n)` marks families where a tool failed on some formulas (Debian's spin "
           "has no `X`; timeouts).  Per-formula numbers: `bench/results/automata.csv`.")
           % (args.command, args.repeat, args.timeout), "",
           "| family | n | " + " | ".join("%s states | edges | ms" % label[t] for t in tools) + " |",
           "|---|---|" + "---|---|---|" * len(tools)]
    for fam in families:
        rs = [r for r in rows if r["family"] == fam]
        out.append("| %s | %d | %s |" % (fam, len(rs), " | ".join(cell(agg(rs, t), len(rs))
                                                                 for t in tools)))
    out.append("| **total** | %d | %s |" % (len(rows), " | ".join(cell(agg(rows, t), len(rows))
                                                                  for t in tools)))
    out.append("")

    # Ratios against the base tool (Spot if present, else spin) on the
    # formulas both handled, over the formula lists and random formulas
    # and over the parametrised families separately, then over all.
    def ratio(tool, rs):
        both = [r for r in rs if r.get(tool) and r.get(base)]
        if not both:
            return None
        s = sum(r[tool]["states"] for r in both) / max(1, sum(r[base]["states"] for r in both))
        e = sum(r[tool]["edges"] for r in both) / max(1, sum(r[base]["edges"] for r in both))
        t = sum(r[tool]["wall_ms"] for r in both) / max(1e-9, sum(r[base]["wall_ms"] for r in both))
        med = statistics.median(r[tool]["wall_ms"] for r in both)
        worse = [r for r in both if r[tool]["states"] > r[base]["states"]]
        return len(both), s, e, t, med, worse

    groups = [("random formulas", [r for r in rows if r["family"] == "random"]),
              ("formula lists", [r for r in rows if r["family"] in ("dac", "eh", "sb", "paper")]),
              ("parametrised families", [r for r in rows if r["family"].startswith("fam_")]),
              ("all", rows)]
    worse_lists = {}
    if base:
        out.append("Against %s, on the formulas both tools translated (`≤ %s`: formulas "
                   "with no more states; time: sum of whole-process times, and the median):"
                   % (label[base], label[base]))
        out.append("")
        out.append("| formulas | tool | n | states / %s | edges / %s | ≤ %s | time / %s "
                   "| median ms | median ms of %s |" % ((label[base],) * 5))
        out.append("|---|---|---|---|---|---|---|---|---|")
        for gname, rs in groups:
            for t in tools:
                if t == base:
                    continue
                q = ratio(t, rs)
                if q is None:
                    continue
                n, s_, e, tm, med, worse = q
                if gname == "all":
                    worse_lists[t] = worse
                bmed = statistics.median(r[base]["wall_ms"] for r in rs
                                         if r.get(t) and r.get(base))
                out.append("| %s | %s | %d | %.3f | %.3f | %.1f %% | %.2f | %.1f | %.1f |" % (
                    gname, label[t], n, s_, e, 100.0 * (n - len(worse)) / n, tm, med, bmed))
        out.append("")
    if "ltlc_ba" in tools and "lbt" in tools:
        lb = [r for r in rows if r["ltlc_ba"] and r["lbt"]]
        lbt_worse = [r for r in lb if r["ltlc_ba"]["states"] > r["lbt"]["states"]]
        out.append("ltlc --ba has more states than lbt on %d of %d formulas both translated."
                   % (len(lbt_worse), len(lb)))
    if "ltl2ba" in tools:
        for t in ("ltlc", "ltlc_ba"):
            if t not in tools:
                continue
            lb = [r for r in rows if r[t] and r["ltl2ba"]]
            w = [r for r in lb if r[t]["states"] > r["ltl2ba"]["states"]]
            out.append("%s has more states than LTL2BA on %d of %d formulas both translated "
                       "(%d against %d states in total)." % (
                           label[t], len(w), len(lb), sum(r[t]["states"] for r in lb),
                           sum(r["ltl2ba"]["states"] for r in lb)))
    internal = [r["ltlc"]["internal_ms"] for r in rows if r["ltlc"] and r["ltlc"]["internal_ms"]]
    out.append("ltlc's own translation time (without process start-up) over all formulas: "
               "%.1f ms." % sum(internal))
    out.append("")
    worst_tool = "ltlc" if base == "spot" else "ltlc_ba"
    worst = sorted(worse_lists.get(worst_tool, []),
                   key=lambda r: r[worst_tool]["states"] - r[base]["states"], reverse=True)[:10]
    if worst:
        out.append("Formulas where `%s` has more states than %s (largest gaps first):"
                   % (label[worst_tool], label[base]))
        out.append("")
        out.append("| family | formula | %s | %s |" % (label[worst_tool], label[base]))
        out.append("|---|---|---|---|")
        for r in worst:
            out.append("| %s | `%s` | %d | %d |" % (r["family"], r["formula"].replace("|", "\\|"),
                                                  r[worst_tool]["states"], r[base]["states"]))
        out.append("")
    failed = [r for r in rows if not r["ltlc"]]
    if failed:
        out.append("ltlc failed or timed out on: " + ", ".join(
            "%s #%d" % (r["family"], r["index"]) for r in failed) + ".")
        out.append("")
    # Start-up: small formulas, whole processes; then the batch ratio.
    if args.startup_runs > 0:
        out += startup_section(args, tools)
        out.append("")
    if args.ltlcross and shutil.which("ltlcross") and shutil.which("ltl2tgba"):
        files = sorted(glob.glob(os.path.join(args.formulas, "*.ltl")))
        cmd = ["ltlcross", "-T", "%d" % max(1, int(args.timeout))]
        for f in files:
            cmd += ["-F", f]
        cmd += ["ltl2tgba -f %f >%O", shlex.quote(os.path.abspath(args.ltlc)) + " translate -f %f >%O"]
        p = subprocess.run(cmd, capture_output=True, text=True, cwd="/tmp")
        lines = (p.stdout + p.stderr).splitlines()
        errors = [l for l in lines if l.strip().startswith("error:")]
        timeouts = [l for l in lines if "timeout" in l.lower() and "Running" not in l]
        last = next((l.strip() for l in reversed(lines) if l.strip()), "")
        out.append("Spot's `ltlcross` with `ltl2tgba` and `ltlc translate` as the two "
                   "translators, on every formula above and its negation (cross products, "
                   "emptiness and complement checks; timeout %ds per run): exit status %d, "
                   "%d error lines, %d timeout lines; its last line: \"%s\"."
                   % (max(1, int(args.timeout)), p.returncode, len(errors), len(timeouts), last))
        out.append("")
    out.append(END)
    section = "\n".join(out) + "\n"

    text = ""
    if os.path.exists(args.doc):
        with open(args.doc) as fh:
            text = fh.read()
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + section.rstrip("\n") + text[text.index(END) + len(END):]
    else:
        if not text:
            text = "# Benchmarks\n\n"
        text = text.rstrip("\n") + "\n\n" + section
    with open(args.doc, "w") as fh:
        fh.write(text)
    print(section)


if __name__ == "__main__":
    main()
