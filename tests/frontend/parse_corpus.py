#!/usr/bin/env python3
"""Writes tests/frontend/parse_corpus.txt: formulas in Spot's syntax with their
expected parse, for Parser.CorpusParsesAsExpected (formula_test.cpp).

Each line is `input<TAB>expected`; the expected parse is a fully
parenthesised prefix term read by the test with its own small reader:
`(U "a" "b")`, `(& "a" "b" "c")`, `(! "a")`, `t`, `f`; propositions are
always quoted.  It is the raw syntax tree (the test builds it with the
Formula factories, which apply the same trivial identities as parsing).

Two parts:
  * hand-written cases, each derived from the rules in docs/automata.md
    ("Formula syntax") and the examples of Spot's manual ("Spot's Temporal
    Logic Formulas") and of its parser tests;
  * random syntax trees rendered with random spellings of every operator,
    random spacing and comments, and only the parentheses that the
    precedence and associativity rules require (written here, independently
    of the C++ parser), including the bounded operators X[n], F[n..m],
    G[n..m] (expanded in the expected term).

Run from the repository root: python3 tests/frontend/parse_corpus.py
(deterministic: a fixed seed).
"""

import random

# ---------------------------------------------------------------------------
# Expected terms.


def ap(name):
    return ("ap", name)


def q(name):
    """A proposition in the expected notation."""
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def term(t):
    kind = t[0]
    if kind == "ap":
        return q(t[1])
    if kind == "t":
        return "t"
    if kind == "f":
        return "f"
    return "(" + " ".join([kind] + [term(c) for c in t[1:]]) + ")"


T = ("t",)
FF = ("f",)


def NOT(a): return ("!", a)
def X(a): return ("X", a)
def F(a): return ("F", a)
def G(a): return ("G", a)
def AND(*a): return ("&",) + a
def OR(*a): return ("|",) + a
def XOR(a, b): return ("^", a, b)
def IMP(a, b): return ("->", a, b)
def EQV(a, b): return ("<->", a, b)
def U(a, b): return ("U", a, b)
def W(a, b): return ("W", a, b)
def R(a, b): return ("R", a, b)
def M(a, b): return ("M", a, b)


def Xn(n, f):
    for _ in range(n):
        f = X(f)
    return f


def Frange(lo, hi, f):
    r = f
    if hi is None:
        r = F(f)
    else:
        for _ in range(hi - lo):
            r = OR(f, X(r))
    return Xn(lo, r)


def Grange(lo, hi, f):
    r = f
    if hi is None:
        r = G(f)
    else:
        for _ in range(hi - lo):
            r = AND(f, X(r))
    return Xn(lo, r)


a, b, c, d = ap("a"), ap("b"), ap("c"), ap("d")
CHAIN_U = ap("m")
for _n in reversed("abcdefghijkl"):
    CHAIN_U = U(ap(_n), CHAIN_U)
p, qq = ap("p"), ap("q")

HAND = [
    # Constants (any case), and constants after operator letters.
    ("1", T), ("0", FF), ("true", T), ("false", FF), ("TRUE", T), ("False", FF),
    ("tRuE", T), ("fALSE", FF), ("Ftrue", F(T)), ("Xfalse", X(FF)), ("Gfalse", G(FF)),
    ("GFtrue", G(F(T))), ("FGfalse", F(G(FF))), ("XTrue", X(T)), ("F1", ap("F1")),
    ("X0", ap("X0")), ("G1", ap("G1")), ("F 1", F(T)), ("X 0", X(FF)), ("XFALSE", X(FF)),
    ("FALSE", FF), ("XXtrue", X(X(T))), ("!true", NOT(T)), ("true U a", U(T, a)),
    ("a U false", U(a, FF)), ("trueish", ap("trueish")), ("falsey", ap("falsey")),
    ("True & a", AND(T, a)),
    # Atomic propositions.
    ("a", a), ("p11011", ap("p11011")), ("(p11011)", ap("p11011")), ("_b12", ap("_b12")),
    (".b.", ap(".b.")), ("b.c", ap("b.c")), ("F b.c", F(ap("b.c"))), ("Fb.c", F(ap("b.c"))),
    ("a.b.c & d", AND(ap("a.b.c"), d)), ("light_on", ap("light_on")),
    ("_a_ U b", U(ap("_a_"), b)), ("aUb", ap("aUb")), ("aXb", ap("aXb")), ("ab12_c", ap("ab12_c")),
    ('"a<=b+c"', ap("a<=b+c")), ('"X"', ap("X")), ('X"X"', X(ap("X"))), ('X"F"', X(ap("F"))),
    ('X"G"', X(ap("G"))), ('X"U"', X(ap("U"))), ('X"W"', X(ap("W"))), ('X"R"', X(ap("R"))),
    ('X"M"', X(ap("M"))), ('"true"', ap("true")), ('"GFa"', ap("GFa")), ('"a b"', ap("a b")),
    ('"q\\"x"', ap('q"x')), ('"back\\\\slash"', ap("back\\slash")), ('"a\\b"', ap("ab")),
    ('"x y" U "z"', U(ap("x y"), ap("z"))), ("F100ZX", ap("F100ZX")), ("FX100", F(ap("X100"))),
    ("G2x", ap("G2x")), ("XG2x", X(ap("G2x"))), ("Fab", F(ap("ab"))), ("FINISHED", F(ap("INISHED"))),
    ("GFINISHED", G(F(ap("INISHED")))), ("Foo", F(ap("oo"))), ("FOO", F(ap("OO"))),
    ("GFp0", G(F(ap("p0")))), ("XXXGc", X(X(X(G(c))))), ("XF(a)", X(F(a))),
    ("GF!p1", G(F(NOT(ap("p1"))))), ("F_a", F(ap("_a"))), ("X.a", X(ap(".a"))),
    ("Xa", X(a)), ("Ga", G(a)), ("Fa", F(a)), ("XGFa", X(G(F(a)))), ("Ua", ap("Ua")),
    ("Wx & Ry", AND(ap("Wx"), ap("Ry"))), ("Mz", ap("Mz")), ("Vv", ap("Vv")),
    ("xor_gate", ap("xor_gate")), ("xorx", ap("xorx")), ("a.5", ap("a.5")),
    ("long_atomic_proposition_1 U long_atomic_proposition_2",
     U(ap("long_atomic_proposition_1"), ap("long_atomic_proposition_2"))),
    # After an operand, a word starting with F G X U W R V M begins with an operator.
    ("a Ub", U(a, b)), ("a Wb", W(a, b)), ("a Rb", R(a, b)), ("a Vb", R(a, b)), ("a Mb", M(a, b)),
    ("(a)Ub", U(a, b)), ('"a"Ub', U(a, b)), ("a UFb", U(a, F(b))), ("a UXFb", U(a, X(F(b)))),
    ("a U0", U(a, FF)), ("p=0Uq=1", U(NOT(p), qq)), ("p=1Rq=0", R(p, NOT(qq))),
    ("((p=1Rq=1)+p=0)UXq=0", U(OR(R(p, qq), NOT(p)), X(NOT(qq)))),
    ("((p=1Rq=1)*p=0)UXq=0", U(AND(R(p, qq), NOT(p)), X(NOT(qq)))),
    ("(Gq=1*Fp=0)UXq=0", U(AND(G(qq), F(NOT(p))), X(NOT(qq)))),
    ("((p=1Mq=1)Wx+p=0)RXq=0", R(OR(W(M(p, qq), ap("x")), NOT(p)), X(NOT(qq)))),
    ("((p=1Vq=1)Rx+p=0)WXq=0", W(OR(R(R(p, qq), ap("x")), NOT(p)), X(NOT(qq)))),
    ("((X(p2=0))U(X(p2=0)))+((Xp1=0)UFALSE)",
     OR(U(X(NOT(ap("p2"))), X(NOT(ap("p2")))), U(X(NOT(ap("p1"))), FF))),
    ("a R ome V anille", R(a, R(ap("ome"), ap("anille")))), ("a=1", a), ("a=0", NOT(a)),
    ("!a=0", NOT(NOT(a))), ("Xa=0", X(NOT(a))), ("a\u0305", NOT(a)), ("a\u0304 & b", AND(NOT(a), b)),
    ("a=0 & b=1", AND(NOT(a), b)),
    # Boolean operators, every spelling.
    ("a & b", AND(a, b)), ("a * _b12", AND(a, ap("_b12"))), ("a && .b.", AND(a, ap(".b."))),
    ("a + b", OR(a, b)), ("a3214 | b", OR(ap("a3214"), b)), ("a /\\ b", AND(a, b)),
    ("a || b", OR(a, b)), ("a \\/ b", OR(a, b)), ("a | b", OR(a, b)), ("a <=> b", EQV(a, b)),
    ("a <-> b", EQV(a, b)), ("a <--> b", EQV(a, b)), ("a ^ b", XOR(a, b)), ("a xor b", XOR(a, b)),
    ("a => b", IMP(a, b)), ("a -> b", IMP(a, b)), ("a --> b", IMP(a, b)), ("!a", NOT(a)),
    ("~a", NOT(a)), ("\u00aca", NOT(a)), ("a \u2227 b", AND(a, b)), ("a \u2229 b", AND(a, b)),
    ("a \u2228 b", OR(a, b)), ("a \u222a b", OR(a, b)), ("a \u2295 b", XOR(a, b)),
    ("a \u2192 b", IMP(a, b)), ("a \u27f6 b", IMP(a, b)), ("a \u21d2 b", IMP(a, b)),
    ("a \u27f9 b", IMP(a, b)), ("a \u2194 b", EQV(a, b)), ("a \u21d4 b", EQV(a, b)),
    # Temporal operators, every spelling.
    ("F b", F(b)), ("Gb", G(b)), ("G(b)", G(b)), ("!G(!b)", NOT(G(NOT(b)))), ("!b", NOT(b)),
    ("[]b", G(b)), ("<>b", F(b)), ("X b", X(b)), ("()b", X(b)), ("\u25cbb", X(b)), ("\u25efb", X(b)),
    ("\u24cdb", X(b)), ("\u25c7b", F(b)), ("\u22c4b", F(b)), ("\u2662b", F(b)), ("\u25a1b", G(b)),
    ("\u2b1cb", G(b)), ("\u25fbb", G(b)), ("a U b", U(a, b)), ("a W b", W(a, b)), ("a R b", R(a, b)),
    ("a V b", R(a, b)), ("a M b", M(a, b)), ("((([]<>()p12))   )", G(F(X(ap("p12"))))),
    ("X[]a", X(G(a))), ("F[]a", F(G(a))), ("G[]a", G(G(a))), ("X []a", X(G(a))), ("[]<>a", G(F(a))),
    ("<>[]a", F(G(a))), ("()()a", X(X(a))),
    # Precedence and associativity (loosest first: -> <->, |, xor, &, *, U W R M, prefix).
    ("a U b U c U d U e U f U g U h U i U j U k U l U m", CHAIN_U),
    ("ab & ac | ad ^ af", OR(AND(ap("ab"), ap("ac")), XOR(ap("ad"), ap("af")))),
    ("((b & a) + a) & d", AND(OR(AND(b, a), a), d)),
    ("(ab & ac | ad ) <=> af", EQV(OR(AND(ap("ab"), ap("ac")), ap("ad")), ap("af"))),
    ("(ab & !Xad + ad U ab) & FG p12 /\\ GF p13",
     AND(OR(AND(ap("ab"), NOT(X(ap("ad")))), U(ap("ad"), ap("ab"))), F(G(ap("p12"))), G(F(ap("p13"))))),
    ("F a U b", U(F(a), b)), ("!a U b", U(NOT(a), b)), ("a & b U c", AND(a, U(b, c))),
    ("a -> b -> c", IMP(a, IMP(b, c))), ("a <-> b <-> c", EQV(a, EQV(b, c))),
    ("a -> b <-> c", IMP(a, EQV(b, c))), ("a <-> b -> c", EQV(a, IMP(b, c))),
    ("(a -> b) -> c", IMP(IMP(a, b), c)), ("a | b & c", OR(a, AND(b, c))),
    ("a xor b | c", OR(XOR(a, b), c)), ("a | b xor c", OR(a, XOR(b, c))),
    ("a & b xor c", XOR(AND(a, b), c)), ("a xor b & c", XOR(a, AND(b, c))),
    ("a xor b xor c", XOR(XOR(a, b), c)), ("a xor (b xor c)", XOR(a, XOR(b, c))),
    ("a | b -> c", IMP(OR(a, b), c)), ("a -> b | c", IMP(a, OR(b, c))), ("X X a", X(X(a))),
    ("a & b * c", AND(a, AND(b, c))), ("a * b & c", AND(AND(a, b), c)), ("a * b U c", AND(a, U(b, c))),
    ("a * b | c", OR(AND(a, b), c)), ("a U b W c", U(a, W(b, c))), ("a W b U c", W(a, U(b, c))),
    ("a R b M c", R(a, M(b, c))), ("(a U b) U c", U(U(a, b), c)), ("X a U b", U(X(a), b)),
    ("G a R b", R(G(a), b)), ("a U X b", U(a, X(b))), ("!X a", NOT(X(a))), ("X !a", X(NOT(a))),
    ("!!a", NOT(NOT(a))), ("!(a U b)", NOT(U(a, b))), ("a U b & c", AND(U(a, b), c)),
    ("a & b & c & d", AND(a, b, c, d)), ("a | b | c | d", OR(a, b, c, d)),
    ("a & (b & c)", AND(a, AND(b, c))), ("a | b | c & d | e", OR(a, b, AND(c, d), ap("e"))),
    ("a -> b & c -> d", IMP(a, IMP(AND(b, c), d))), ("F a -> G b", IMP(F(a), G(b))),
    ("G(a -> F b)", G(IMP(a, F(b)))), ("G g & ((pf1 & pst4) W (pd14 & X G pf2))",
     AND(G(ap("g")), W(AND(ap("pf1"), ap("pst4")), AND(ap("pd14"), X(G(ap("pf2"))))))),
    ("\u25a1 g \u2227 ((pf1 \u2227 pst4) \U0001d4b0 (pd14 \u2227 \u25cb \u25a1 pf2))",
     AND(G(ap("g")), W(AND(ap("pf1"), ap("pst4")), AND(ap("pd14"), X(G(ap("pf2"))))))),
    ("\u22a4 & \u22a5", AND(T, FF)),
    # Bounded operators: X[n], F[n..m], G[n..m], open bounds, strong forms.
    ("X[3]a", Xn(3, a)), ("X[0]a", a), ("X[1]a", X(a)), ("X [2] a", Xn(2, a)), ("X[ 2 ]a", Xn(2, a)),
    ("X[!]a", X(a)), ("X[2!]a", Xn(2, a)), ("X[3]XXa", Xn(5, a)), ("X[2]X[3]a", Xn(5, a)),
    ("F[2..4]a", Frange(2, 4, a)), ("F[2:4]a", Frange(2, 4, a)), ("F[2,4]a", Frange(2, 4, a)),
    ("F[2 to 4]a", Frange(2, 4, a)), ("F[0..0]a", a), ("F[0..1]a", OR(a, X(a))),
    ("F[3..3]a", Xn(3, a)), ("F[2..]a", Xn(2, F(a))), ("F[2..$]a", Xn(2, F(a))),
    ("F[2:inf]a", Xn(2, F(a))), ("F[0..]a", F(a)), ("F[1..3!]a", Frange(1, 3, a)),
    ("F[1..!]a", X(F(a))), ("G[2..4]a", Grange(2, 4, a)), ("G[0..2]a", AND(a, X(AND(a, X(a))))),
    ("G[1..]a", X(G(a))), ("G[1:$]a", X(G(a))), ("G[3..5!]a", Grange(3, 5, a)),
    ("G[2..3](a U b)", Grange(2, 3, U(a, b))), ("F[1..2]a U b", U(Frange(1, 2, a), b)),
    ("!F[1..2]a", NOT(Frange(1, 2, a))), ("F[1..2]G[0..1]a", Frange(1, 2, Grange(0, 1, a))),
    ("X[2]a & b", AND(Xn(2, a), b)), ("X[254]a", Xn(254, a)),
    ("G(a -> F[1..3] b)", G(IMP(a, Frange(1, 3, b)))),
    # Blanks and comments.
    ("  a  ", a), ("\ta\n&\nb\r", AND(a, b)), ("a /* comment */ & b", AND(a, b)),
    ("a /* nested /* comment */ here */ U b", U(a, b)), ("/**/a", a), ("G/* x */F a", G(F(a))),
]

# ---------------------------------------------------------------------------
# Random trees, rendered with minimal parentheses.

NAMES = ["a", "b", "c", "p0", "p1", "q_2", "b.c", "_x", ".d", "light_on", "X0", "F1", "G2x",
         "aUb", "x.y.z", "Z9", "trueish"]
QUOTED = ["a b", "X", "F", "true", "GFa", "q\"x", "1", "U", "x<=y", "and"]

SPELL = {
    "!": ["!", "~", "\u00ac"],
    "&": ["&", "&&", "/\\", "\u2227", "\u2229"],
    "|": ["|", "||", "\\/", "\u2228", "\u222a", "+"],
    "^": ["xor", "^", "\u2295"],
    "->": ["->", "=>", "-->", "\u2192", "\u27f6", "\u21d2", "\u27f9"],
    "<->": ["<->", "<=>", "<-->", "\u2194", "\u21d4"],
    "X": ["X", "()", "\u25cb", "\u25ef", "\u24cd", "X[!]", "X[1]"],
    "F": ["F", "<>", "\u25c7", "\u22c4", "\u2662"],
    "G": ["G", "[]", "\u25a1", "\u2b1c", "\u25fb"],
    "U": ["U"], "W": ["W"], "R": ["R", "V"], "M": ["M"],
}
LEVEL = {"->": 1, "<->": 1, "|": 2, "^": 3, "&": 4, "*": 5, "U": 6, "W": 6, "R": 6, "M": 6}
RIGHT = {1, 6}


def rand_tree(rng, depth):
    if depth == 0 or rng.random() < 0.2:
        r = rng.random()
        if r < 0.07:
            return T
        if r < 0.14:
            return FF
        if r < 0.24:
            return ("qap", rng.choice(QUOTED))
        return ap(rng.choice(NAMES))
    r = rng.random()
    if r < 0.30:
        op = rng.choice(["!", "X", "F", "G", "!", "X", "F", "G", "Xn", "Fr", "Gr"])
        return (op, rand_tree(rng, depth - 1)) if op not in ("Xn", "Fr", "Gr") else \
            (op, rng.randint(0, 3), rng.randint(0, 3), rng.random() < 0.3, rand_tree(rng, depth - 1))
    if r < 0.5:
        op = rng.choice(["&", "|"])
        n = rng.randint(2, 4)
        return (op,) + tuple(rand_tree(rng, depth - 1) for _ in range(n))
    op = rng.choice(["^", "->", "<->", "U", "W", "R", "M", "U", "R"])
    return (op, rand_tree(rng, depth - 1), rand_tree(rng, depth - 1))


def expected(t):
    k = t[0]
    if k == "qap":
        return ap(t[1])
    if k in ("t", "f", "ap"):
        return t
    if k == "Xn":
        return Xn(t[1], expected(t[4]))
    if k in ("Fr", "Gr"):
        lo, hi = sorted((t[1], t[2]))
        hi = None if t[3] else hi
        return (Frange if k == "Fr" else Grange)(lo, hi, expected(t[4]))
    return (k,) + tuple(expected(c) for c in t[1:])


def blank(rng):
    r = rng.random()
    if r < 0.55:
        return " "
    if r < 0.75:
        return ""
    if r < 0.85:
        return rng.choice(["  ", "\t", "\n", " \r\n "])
    return rng.choice([" /* c */ ", "/*x*/", " /* a /* nested */ one */ "])


class Piece:
    """Rendered text, its binding level (9 atom, 7 prefix, 1-6 binary), and
    whether it ends with an operand after which the lexer cuts operator
    letters off a word (a proposition or `)`, Note [lexical rules])."""

    def __init__(self, text, level, ends_operand):
        self.text, self.level, self.ends_operand = text, level, ends_operand


def is_word(ch):
    return ch.isascii() and (ch.isalnum() or ch in "_.")


def paren(rng, piece):
    return Piece("(" + blank(rng) + piece.text + blank(rng) + ")", 9, True)


def render(t, rng):
    k = t[0]
    if k == "t":
        return Piece(rng.choice(["true", "1", "TRUE", "True", "\u22a4"]), 9, False)
    if k == "f":
        return Piece(rng.choice(["false", "0", "FALSE", "False", "\u22a5"]), 9, False)
    if k == "ap":
        return Piece(t[1], 9, True)
    if k == "qap":
        return Piece(q(t[1]), 9, True)
    if k in ("!", "X", "F", "G", "Xn", "Fr", "Gr"):
        c = render(t[1] if k in ("!", "X", "F", "G") else t[4], rng)
        if k == "Xn":
            op = ("X[%d]" if rng.random() < 0.8 else "X[%d!]") % t[1]
        elif k in ("Fr", "Gr"):
            lo, hi = sorted((t[1], t[2]))
            up = rng.choice(["", "$", "inf"]) if t[3] else str(hi)
            op = "%s[%d%s%s%s]" % (k[0], lo, rng.choice(["..", ":", ",", " to "]), up,
                                   "!" if rng.random() < 0.2 else "")
        else:
            op = rng.choice(SPELL[k])
        if c.level <= 6:
            c = paren(rng, c)
        sep = blank(rng)
        # A letter operator glued to a word: the lexer cuts the letter off,
        # unless a digit follows (X0 is a proposition) or F starts `false`.
        if sep == "" and op[-1].isalpha() and (
                c.text[0].isdigit() or (op[-1] == "F" and c.text[:4].lower() == "alse")):
            sep = " "
        return Piece(op + sep + c.text, 7, c.ends_operand)
    level = LEVEL[k]
    spell = None
    if k == "&" and rng.random() < 0.15:
        level, spell = 5, "*"
    parts = []
    for i, ch in enumerate(t[1:]):
        c = render(ch, rng)
        need = c.level < level or (c.level == level and (
            (level in RIGHT and i == 0) or (k == "^" and i > 0)))
        parts.append(paren(rng, c) if need else c)
    out, ends = parts[0].text, parts[0].ends_operand
    for c in parts[1:]:
        op = spell or rng.choice(SPELL[k])
        b1, b2 = blank(rng), blank(rng)
        if op[0].isalpha():
            # Glued to a word on the left, the letters would extend it.
            if b1 == "" and is_word(out[-1]):
                b1 = " "
            # Glued to a word on the right: `xorb` is a proposition; `Ub` is
            # U b only right after an operand.
            if b2 == "" and is_word(c.text[0]) and (op == "xor" or not ends):
                b2 = " "
        out = out + b1 + op + b2 + c.text
        ends = c.ends_operand
    return Piece(out, level, ends)


def main():
    rng = random.Random(20261217)
    lines = []
    seen = set()
    for inp, exp in HAND:
        lines.append((inp, term(exp)))
        seen.add(inp)
    while len(lines) < 700:
        t = rand_tree(rng, rng.randint(1, 4))
        text = render(t, rng).text
        if text in seen:
            continue
        seen.add(text)
        lines.append((text, term(expected(t))))
    with open("tests/frontend/parse_corpus.txt", "w", encoding="utf-8") as out:
        out.write("# Generated by tests/frontend/parse_corpus.py: input<TAB>expected parse.\n")
        out.write("# \\t \\n \\r in the input column stand for tab, newline, carriage return.\n")
        for inp, exp in lines:
            enc = inp.replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n").replace("\r", "\\r")
            out.write(enc + "\t" + exp + "\n")


if __name__ == "__main__":
    main()
