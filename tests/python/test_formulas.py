"""ltlc.parse, ltlc.Formula, ltlc.translate and ltlc.Automaton against `ltlc parse` and
`ltlc translate` (the same library calls: the module must give the same text), plus
acceptance of words derived by hand."""

import json
import os

import pytest

import ltlc
from conftest import run_cli

FORMULAS = [
    "G g & ((pf1 & pst4) W (pd14 & X G pf2))",
    "□ g ∧ ((pf1 ∧ pst4) 𝒰 (pd14 ∧ ○ □ pf2))",
    "a U b",
    "GF p -> GF q",
    "F a & G(b -> X c)",
    "G(a -> X b)",
    "(a R b) xor F c",
]


@pytest.mark.parametrize("text", FORMULAS)
def test_parse_matches_cli(text):
    f = ltlc.parse(text)
    out = run_cli("parse", text, check_rc=0).stdout
    printed, klass = out.rstrip("\n").split("\t")
    assert str(f) == printed
    assert f.syntactic_class == klass
    assert ltlc.parse(str(f)) == f  # str() reads back as the same formula
    assert hash(ltlc.parse(str(f))) == hash(f)
    assert repr(f) == "ltlc.parse(" + repr(printed) + ")"


def test_formula_attributes():
    f = ltlc.parse("G g & ((pf1 & pst4) W (pd14 & X G pf2))")
    assert f.aps == ["g", "pf1", "pst4", "pd14", "pf2"]
    assert f.syntactic_class == "safety"
    assert f.to_str("unicode") == "□ g ∧ ((pf1 ∧ pst4) W (pd14 ∧ ○ □ pf2))"
    assert not f.is_boolean and ltlc.parse("a & !b").is_boolean
    assert str(ltlc.parse("!(a U b)").nnf()) == "!a R !b"
    assert ltlc.parse("GF p").syntactic_class == "recurrence"
    with pytest.raises(ValueError, match="syntax must be"):
        f.to_str("latex")


def test_parse_error_is_located():
    with pytest.raises(ltlc.FormulaError) as info:
        ltlc.parse("G (a & ")
    (d,) = info.value.diagnostics
    assert (d.code, d.line, d.column, d.file) == ("missing-operand", 1, 8, "<formula>")
    assert d.severity == "error"
    assert "expected a formula after '&'" in d.message
    # The same rendering as the command line's.
    cli = run_cli("parse", "G (a & ", check_rc=2)
    assert info.value.text == cli.stderr.rstrip("\n") + "\n" or info.value.text == cli.stderr
    assert isinstance(info.value, ltlc.Error)


@pytest.mark.parametrize("text", FORMULAS[::2])
@pytest.mark.parametrize("options,flags", [
    ({}, []),
    ({"buchi": True}, ["--ba"]),
    ({"determinism": "prefer-deterministic"}, ["--prefer-deterministic"]),
    ({"determinism": "nondeterministic"}, ["--nondeterministic"]),
])
def test_translate_matches_cli(text, options, flags):
    a = ltlc.translate(text, **options)
    assert a.to_hoa() == run_cli("translate", *flags, "-f", text, check_rc=0).stdout
    assert a.to_dot() == run_cli("translate", *flags, "--dot", "-f", text, check_rc=0).stdout
    stats = json.loads(run_cli("translate", *flags, "--stats", "--json", "-f", text).stdout)[0]
    assert a.num_states == stats["states"]
    assert a.num_edges == stats["edges"]
    assert a.num_acceptance_sets == stats["acc_sets"]
    assert a.is_deterministic == stats["deterministic"]


def test_translate_roles_and_formula_object():
    f = ltlc.parse("G (near -> brake)")
    a = ltlc.translate(f, ins=["near"], outs=["brake"])
    assert a.ap_roles == {"near": "observation", "brake": "controller"}
    assert "controllable-AP:" in a.to_hoa()
    assert a.to_hoa() == run_cli("translate", "--ins", "near", "--outs", "brake", "-f",
                                 "G (near -> brake)", check_rc=0).stdout


def test_automaton_structure():
    a = ltlc.translate("G g & ((pf1 & pst4) W (pd14 & X G pf2))")
    assert a.states == list(range(a.num_states))
    assert a.initial_states == [0]
    assert a.aps == ["g", "pf1", "pst4", "pd14", "pf2"]
    assert len(a.edges) == a.num_edges
    assert sum(len(a.out(s)) for s in a.states) == a.num_edges
    for e in a.edges:
        assert 0 <= e.src < a.num_states and 0 <= e.dst < a.num_states
    # A safety formula: acceptance 't'. The smallest automaton has 2 states and overlapping
    # guards (g & pd14, g & pf1 & pst4) out of state 0; the minimal deterministic one has 3
    # (the paper's Fig. 3: A, B, C).
    assert a.acceptance == "0 t" and a.acc_name == "all"
    assert not a.is_deterministic and a.num_states == 2
    d = ltlc.translate(str(ltlc.parse(a.name)), determinism="prefer-deterministic")
    assert d.is_deterministic and d.num_states == 3
    b = ltlc.translate("GF a & GF b")
    assert b.num_acceptance_sets == 2
    assert b.acceptance == "2 Inf(0)&Inf(1)"
    assert b.acc_name == "generalized-Buchi 2"
    assert sorted({m for e in b.edges for m in e.acc}) == [0, 1]
    with pytest.raises(IndexError):
        a.out(a.num_states)


# Words derived by hand for G g & ((pf1 & pst4) W (pd14 & X G pf2)).
WORDS = [
    ("cycle{g & pf1 & pst4}", True),  # W: the left side forever
    ("g & pf1 & pst4; g & pd14; cycle{g & pf2}", True),
    ("g & pd14; cycle{g & pf2}", True),
    # Letters leave the other propositions free: only explicit negations reject.
    ("g & pf1 & !pst4 & !pd14; cycle{g & pf2}", False),  # neither side of W holds
    ("g & pd14 & !pf1; g & !pf1 & !pf2; cycle{g & pf2}", False),  # X G pf2 broken
    ("g & pd14; g & !pf2; cycle{g & pf2}", True),  # the first two letters may keep W's left
    ("cycle{!g}", False),
    ("g & pf1 & pst4; cycle{g & pd14 & pf2}", True),
]


@pytest.mark.parametrize("word,accepted", WORDS)
def test_accepts_words(word, accepted):
    f = "G g & ((pf1 & pst4) W (pd14 & X G pf2))"
    for det in ("small", "nondeterministic"):
        assert ltlc.translate(f, determinism=det).accepts(word) is accepted
    rc = run_cli("translate", "-f", f, "--accept-word", word).returncode
    assert rc == (0 if accepted else 1)


def test_bad_word_is_located():
    a = ltlc.translate("a U b")
    with pytest.raises(ltlc.FormulaError) as info:
        a.accepts("a; cycle{")
    assert info.value.diagnostics[0].file == "<word>"
    assert info.value.diagnostics[0].line == 1


def test_too_many_states_is_an_error():
    with pytest.raises(ltlc.Error) as info:
        ltlc.translate("F a & F b & F c & F d & F e", determinism="nondeterministic",
                       max_states=2)
    assert info.value.diagnostics[0].code == "too-many-states"


def test_no_deterministic_automaton():
    with pytest.raises(ltlc.Error) as info:
        ltlc.translate("F G a", determinism="deterministic")
    assert not isinstance(info.value, ltlc.FormulaError)
    assert info.value.diagnostics[0].code == "no-deterministic-automaton"
    assert run_cli("translate", "--deterministic", "-f", "F G a").returncode == 1
    assert ltlc.translate("G F a", determinism="deterministic").is_deterministic


def test_notebook_display(monkeypatch):
    a = ltlc.translate("a U b")
    import shutil
    if shutil.which("dot"):
        svg = a._repr_svg_()
        assert svg.lstrip().startswith("<?xml") and "<svg" in svg
        assert a._repr_html_() is None
    # Without Graphviz: no SVG, the DOT text in HTML.
    monkeypatch.setenv("PATH", "")
    assert a._repr_svg_() is None
    html = a._repr_html_()
    assert html.startswith("<pre>") and "digraph" in html and "&gt;" in html
