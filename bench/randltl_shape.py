#!/usr/bin/env python3
"""Random LTL formulas of the shape of Spot's `randltl` (docs/automata.md, "Formula rewriting").

    bench/randltl_shape.py SEED COUNT APS > set.ltl

COUNT distinct formulas over p0 .. p{APS-1}, each a random tree of a size drawn
uniformly from 15..25, built as Spot's random_ltl builds them (spot/tl/randomltl.cc):
a tree of size 1 is a proposition (weight APS), `0` or `1` (weight 1 each); of size 2
one of ! F G X applied to a leaf; larger, one of ! F G X <-> -> xor R U W M & | with
equal weights, a binary operator splitting the remaining size uniformly.  Unlike
randltl, the formulas are not simplified afterwards (randltl's default simplifies
them and drops those that become equal), so they keep constants and double
negations, which ltlc's rewriting removes; the random numbers are Python's, so a
seed does not give randltl's set.  It exists so that sets no rule was tuned on can be
drawn without Spot.
"""
import random
import sys


def main() -> None:
    seed, count, num_aps = (int(a) for a in sys.argv[1:4])
    rng = random.Random(seed)
    aps = [f"p{i}" for i in range(num_aps)]
    unary = ["!", "F", "G", "X"]
    binary = ["<->", "->", "xor", "R", "U", "W", "M", "&", "|"]

    def gen(size: int) -> str:
        if size == 1:
            r = rng.random() * (num_aps + 2)
            if r < num_aps:
                return aps[int(r)]
            return "0" if r < num_aps + 1 else "1"
        if size == 2:
            return rng.choice(unary) + "(" + gen(1) + ")"
        k = rng.randrange(len(unary) + len(binary))
        if k < len(unary):
            return unary[k] + "(" + gen(size - 1) + ")"
        left = rng.randint(1, size - 2)
        right = gen(size - 1 - left)
        return "(" + gen(left) + ") " + binary[k - len(unary)] + " (" + right + ")"

    seen = set()
    while len(seen) < count:
        f = gen(rng.randint(15, 25))
        if f not in seen:
            seen.add(f)
            print(f)


if __name__ == "__main__":
    main()
