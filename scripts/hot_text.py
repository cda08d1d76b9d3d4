#!/usr/bin/env python3
"""Writes cli/hot_text.ld: the code that small translations run, in one place.

Usage: scripts/hot_text.py [--map build/release/cli/ltlc.map]
                           [--binary build/release/cli/ltlc] [--out cli/hot_text.ld]
       scripts/hot_text.py --check [--min-inside 0.9]   (the test's mode, see below)

Start-up time (docs/benchmarks.md, "Start-up: code layout"): on the machines measured,
the first touch of a page, not the instruction count, is most of what a small process
costs, and the code that `ltlc translate -f p` runs was spread over 265 pages of a 4.9 MB
text.  The link of the static `ltlc` takes cli/hot_text.ld, a linker script that puts the
input sections this script lists into one output section before .text (an INSERT script
augments the default one).  The list comes from real runs: each command of COMMANDS runs
under valgrind's lackey, which prints the address of every instruction executed; the link
map (ltlc.map, written next to the executable) says which input section each address is
in, and the sections are listed in the order they were first executed.  Regenerate it
when the code changes (it needs valgrind and a build whose map is current):

    cmake --build --preset release && scripts/hot_text.py && cmake --build --preset release

A stale list still links and runs the same: an entry that matches no section is ignored,
and a function that is not listed stays in .text, only its page is touched elsewhere.
ctest `startup/hot_text_check` runs this script with --check, which
fails when less than --min-inside of the code pages that the commands touch lie in the
hot section, which is what a stale list (or a link that ignored it) looks like.

Functions of the project are its own sections (-ffunction-sections, CMakeLists.txt);
an entry names the section and, for functions local to a file (an anonymous namespace,
`static`), the object; the system's archives (glibc, libstdc++, BuDDy) are named by
archive and member.  Valgrind's CPU lacks some of the host's features, so glibc's string
functions run their AVX2 or SSE2 variants under it, not the AVX-512 or EVEX ones chosen
natively: every variant of a string function that runs is listed (a few KB each).
"""
import argparse
import bisect
import os
import re
import subprocess
import sys
import tempfile

COMMANDS = [
    ["translate", "-f", "p"],
    ["translate", "-f", "GFa"],
    ["translate", "-f", "G g & ((pf1 & pst4) W (pd14 & X G pf2))"],
]
HOT_SECTION = ".text.ltlc_hot"
# The output section of the default script whose input sections the list may move (not
# .init and .fini, whose pieces from crti.o and crtn.o make one function).
CODE_OUTPUT_SECTIONS = {".text"}


def parse_map(path):
    """The input sections of the code output sections: (start, size, section, file)."""
    sections = []
    output = None
    pending = None  # a section name printed alone on its line, its address on the next
    in_memory_map = False
    line_re = re.compile(r"^ (\S+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
    with open(path, encoding="utf-8", errors="replace") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if not in_memory_map:
                in_memory_map = line.startswith("Linker script and memory map")
                continue
            if line and not line.startswith(" "):
                output = line.split()[0]
                pending = None
                continue
            if output not in CODE_OUTPUT_SECTIONS and output != HOT_SECTION:
                continue
            m = line_re.match(line)
            if m:
                name = m.group(1) or pending
                pending = None
                if name is None or not name.startswith(".text"):
                    continue
                start, size = int(m.group(2), 16), int(m.group(3), 16)
                if size > 0:
                    sections.append((start, size, name, m.group(4).strip()))
            elif re.match(r"^ \S+$", line) and not line.startswith(" *"):
                pending = line.strip()
            else:
                pending = None
    sections.sort()
    return sections


def executed_addresses(binary, args):
    """Instruction addresses in order of first execution, under valgrind's lackey."""
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "lackey.log")
        subprocess.run(["valgrind", "--tool=lackey", "--trace-mem=yes", "--log-file=" + log,
                        binary] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       check=False)
        seen = set()
        order = []
        with open(log, encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("I  "):
                    addr = int(line[3:line.index(",")], 16)
                    if addr not in seen:
                        seen.add(addr)
                        order.append(addr)
        return order


def section_of(sections, starts, addr):
    i = bisect.bisect_right(starts, addr) - 1
    if i >= 0 and sections[i][0] <= addr < sections[i][0] + sections[i][1]:
        return sections[i]
    return None


ARCHIVE_RE = re.compile(r"^(?:.*/)?([^/()]+\.a)\(([^()]+)\)$")
# glibc's string functions: one object per CPU variant (memmove-avx512-unaligned-erms.o),
# of which the host and valgrind choose different ones.
VARIANT_RE = re.compile(r"^([a-z0-9_]+?)-(sse2|sse4|ssse3|avx|avx2|avx512|evex)[a-z0-9-]*\.o$")


def entry(section):
    """The linker script's input section description of one input section."""
    _, _, name, file = section
    if name == ".text.startup" or name.startswith(".text.startup."):
        # The static initialisers: every one runs at every start.
        return "*(.text.startup .text.startup.*)"
    m = ARCHIVE_RE.match(file)
    if m and not m.group(1).startswith("libltlc_"):
        archive, member = m.groups()
        archive = re.sub(r"-[0-9][0-9.]*\.a$", "-*.a", archive)  # libm-2.36.a
        v = VARIANT_RE.match(member) if archive == "libc.a" else None
        if v:
            return "*%s:%s-*.o(.text*)" % (archive, v.group(1))
        return "*%s:%s(%s)" % (archive, member, name)
    local = name in (".text", ".text.startup") or "_GLOBAL__N_" in name or \
        re.match(r"^\.text\.(?:hot\.|startup\.)?_ZL", name) is not None or \
        not name.startswith(".text._Z")
    if local:
        obj = m.group(2) if m else os.path.basename(file)
        return "*%s(%s)" % (obj, name)
    return "*(%s)" % name


def hot_sections(binary, sections):
    starts = [s[0] for s in sections]
    order = []
    seen = set()
    for args in COMMANDS:
        for addr in executed_addresses(binary, args):
            s = section_of(sections, starts, addr)
            if s is not None and s not in seen:
                seen.add(s)
                order.append(s)
    return order


def write_script(out, order):
    entries = []
    for s in order:
        e = entry(s)
        if e not in entries:
            entries.append(e)
    body = "\n".join("    " + e for e in entries)
    text = f"""/* Generated by scripts/hot_text.py from the link map and runs of
   {"; ".join("ltlc " + " ".join(c) for c in COMMANDS)}
   under valgrind's lackey: the input sections they execute, in the order first
   executed.  Regenerate with that script when the code changes; its --check mode
   (ctest startup/hot_text_check) says when it is stale. */
SECTIONS
{{
  {HOT_SECTION} : ALIGN(0x10000)
  {{
{body}
  }}
}}
INSERT BEFORE .text;
"""
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)
    return len(entries)


def elf_section_range(binary, name):
    out = subprocess.run(["readelf", "-SW", binary], capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        fields = line.replace("[ ", "[").split()
        if len(fields) > 5 and fields[1] == name:
            return int(fields[3], 16), int(fields[5], 16)
    return None


def check(binary, min_inside):
    """Of the code pages the commands touch, the fraction inside the hot section."""
    hot = elf_section_range(binary, HOT_SECTION)
    if hot is None:
        print(f"{binary} has no section {HOT_SECTION}")
        return 1
    text = elf_section_range(binary, ".text")
    lo, hi = hot[0], hot[0] + hot[1]
    status = 0
    for args in COMMANDS:
        pages = {a >> 12 for a in executed_addresses(binary, args)}
        code = {p for p in pages if lo >> 12 <= p <= (hi - 1) >> 12 or
                (text and text[0] >> 12 <= p <= (text[0] + text[1] - 1) >> 12)}
        inside = {p for p in code if lo >> 12 <= p <= (hi - 1) >> 12}
        frac = len(inside) / max(1, len(code))
        print(f"ltlc {' '.join(args)}: {len(code)} code pages, {len(inside)} in {HOT_SECTION} "
              f"({hot[1] // 1024} KB), {frac:.3f}")
        if frac < min_inside:
            status = 1
    if status:
        print(f"fewer than {min_inside} of the code pages are in {HOT_SECTION}: "
              "regenerate cli/hot_text.ld with scripts/hot_text.py")
    return status


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--map", default="build/release/cli/ltlc.map")
    ap.add_argument("--binary", default="build/release/cli/ltlc")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "cli",
                                                  "hot_text.ld"))
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--min-inside", type=float, default=0.9)
    a = ap.parse_args()
    if a.check:
        return check(a.binary, a.min_inside)
    sections = parse_map(a.map)
    order = hot_sections(a.binary, sections)
    n = write_script(a.out, order)
    size = sum(s[1] for s in order)
    print(f"{a.out}: {n} entries, {len(order)} input sections, {size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
