#!/usr/bin/env python3
"""Automata benchmark: ltlc vs spin -f vs lbt on the formula families.

Run through bench/automata.sh (which installs spin and lbt and builds ltlc).
For every formula of FORMULA_DIR/*.ltl, in one run and side by side:

  * ltlc translate --stats --json        (transition-based generalized Büchi)
  * ltlc translate --ba --stats --json   (state-based Büchi, as spin's)
  * spin -f  (never claim; states = labels, edges = `-> goto` options + `skip`)
  * lbt      (LBT input from `ltlc parse --syntax lbt`, propositions renamed
              p0, p1, ... because lbt only reads such names; states and
              transitions counted from its output)

Every tool is timed the same way: wall-clock time of the whole process
(start-up included), best of --repeat runs; ltlc's own translation time is
reported too.  A tool that fails, times out or does not support the formula
(Debian's spin is built without X) gets "n/a" and is left out of the ratio.
Writes a Markdown section into docs/benchmarks.md (between markers) and the
per-formula numbers into bench/results/automata.csv.
"""

import argparse
import csv
import glob
import json
import os
import re
import subprocess
import sys
import time

BEGIN = "<!-- automata-bench:begin -->"
END = "<!-- automata-bench:end -->"


def run(cmd, stdin=None, timeout=60):
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, "timeout"
    dt = (time.perf_counter() - t0) * 1000.0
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
    args = ap.parse_args()

    rows = []
    for path in sorted(glob.glob(os.path.join(args.formulas, "*.ltl"))):
        family = os.path.splitext(os.path.basename(path))[0]
        with open(path) as fh:
            formulas = [l.strip() for l in fh if l.strip() and not l.lstrip().startswith("#")]
        for k, f in enumerate(formulas, 1):
            r = {"family": family, "index": k, "formula": f}
            r["ltlc"] = best_of(args.repeat, lambda: ltlc_stats(args.ltlc, f, [], args.timeout,
                                                                 args.max_states))
            r["ltlc_ba"] = best_of(args.repeat, lambda: ltlc_stats(args.ltlc, f, ["--ba"],
                                                                    args.timeout, args.max_states))
            fs = ltlc_print(args.ltlc, f, "spin")
            r["spin"] = best_of(args.repeat, lambda: spin_stats(fs, args.timeout)) if fs else None
            fl = ltlc_print(args.ltlc, f, "lbt")
            r["lbt"] = (best_of(args.repeat, lambda: lbt_stats(rename_for_lbt(fl), args.timeout))
                        if fl else None)
            rows.append(r)
            print("%-16s %2d  ltlc=%s ba=%s spin=%s lbt=%s" % (
                family, k,
                *[("%d/%d" % (r[t]["states"], r[t]["edges"])) if r[t] else "n/a"
                  for t in ("ltlc", "ltlc_ba", "spin", "lbt")]), file=sys.stderr)

    tools = ["ltlc", "ltlc_ba", "spin", "lbt"]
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

    out = [BEGIN, "", "## Automata: ltlc vs spin and lbt", "",
           "Measured by `%s` (one run, all tools side by side; wall-clock time of each process "
           "including start-up, best of %d (runs over 1 s are not repeated); timeout %gs per run).  `ltlc` is the default "
           "transition-based generalized Büchi output, `ltlc --ba` the state-based Büchi "
           "automaton (the same kind as spin's never claims); lbt outputs generalized Büchi "
           "automata with state acceptance.  Sums per family over the formulas a tool "
           "handled; `(k/n)` marks families where a tool failed on some formulas (Debian's spin "
           "has no `X`; timeouts).  Per-formula numbers: `bench/results/automata.csv`."
           % (args.command, args.repeat, args.timeout), "",
           "| family | n | ltlc states | edges | ms | ltlc --ba states | edges | ms "
           "| spin states | edges | ms | lbt states | edges | ms |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for fam in families:
        rs = [r for r in rows if r["family"] == fam]
        out.append("| %s | %d | %s |" % (fam, len(rs), " | ".join(cell(agg(rs, t), len(rs))
                                                                 for t in tools)))
    out.append("| **total** | %d | %s |" % (len(rows), " | ".join(cell(agg(rows, t), len(rows))
                                                                  for t in tools)))
    out.append("")

    # Ratios against spin on the formulas both handled.
    def ratio(tool):
        both = [r for r in rows if r[tool] and r["spin"]]
        if not both:
            return None
        s = sum(r[tool]["states"] for r in both) / max(1, sum(r["spin"]["states"] for r in both))
        e = sum(r[tool]["edges"] for r in both) / max(1, sum(r["spin"]["edges"] for r in both))
        t = sum(r[tool]["wall_ms"] for r in both) / max(1e-9, sum(r["spin"]["wall_ms"] for r in both))
        worse = [r for r in both if r[tool]["states"] > r["spin"]["states"]]
        return len(both), s, e, t, worse

    out.append("Ratios against spin, on the formulas both tools translated:")
    out.append("")
    out.append("| tool | formulas | states / spin | edges / spin | time / spin "
               "| formulas with more states than spin |")
    out.append("|---|---|---|---|---|---|")
    worse_lists = {}
    for t in ("ltlc", "ltlc_ba", "lbt"):
        q = ratio(t)
        if q is None:
            continue
        n, s, e, tm, worse = q
        worse_lists[t] = worse
        out.append("| %s | %d | %.2f | %.2f | %.2f | %d |" % (
            t.replace("_ba", " --ba"), n, s, e, tm, len(worse)))
    out.append("")
    lb = [r for r in rows if r["ltlc_ba"] and r["lbt"]]
    lbt_worse = [r for r in lb if r["ltlc_ba"]["states"] > r["lbt"]["states"]]
    out.append("ltlc --ba has more states than lbt on %d of %d formulas both translated."
               % (len(lbt_worse), len(lb)))
    internal = [r["ltlc"]["internal_ms"] for r in rows if r["ltlc"] and r["ltlc"]["internal_ms"]]
    out.append("ltlc's own translation time (without process start-up) over all formulas: "
               "%.1f ms." % sum(internal))
    out.append("")
    worst = sorted(worse_lists.get("ltlc_ba", []),
                   key=lambda r: r["ltlc_ba"]["states"] - r["spin"]["states"], reverse=True)[:10]
    if worst:
        out.append("Formulas where `ltlc --ba` has more states than spin (largest gaps first):")
        out.append("")
        out.append("| family | formula | ltlc --ba | spin |")
        out.append("|---|---|---|---|")
        for r in worst:
            out.append("| %s | `%s` | %d | %d |" % (r["family"], r["formula"].replace("|", "\\|"),
                                                  r["ltlc_ba"]["states"], r["spin"]["states"]))
        out.append("")
    failed = [r for r in rows if not r["ltlc"]]
    if failed:
        out.append("ltlc failed or timed out on: " + ", ".join(
            "%s #%d" % (r["family"], r["index"]) for r in failed) + ".")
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
