"""The type stubs (_ltlc.pyi) name exactly what the extension has, and every public class,
function and method has a docstring or is a documented property."""

import ast
import inspect
from pathlib import Path

import ltlc
from ltlc import _ltlc

STUB = Path(ltlc.__file__).with_name("_ltlc.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_stub_is_installed_next_to_the_module():
    assert STUB.exists() and STUB.with_name("py.typed").exists()


def test_stub_names_match_the_module():
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    module_names = {n for n in dir(_ltlc) if not n.startswith("__")}
    assert public(classes) | public(functions) == public(module_names)
    assert "_check" in functions and "_check" in module_names
    for name, node in classes.items():
        stubbed = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        stubbed |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        runtime = getattr(_ltlc, name)
        if issubclass(runtime, BaseException):
            assert stubbed <= {"diagnostics", "text"}
            continue
        have = {n for n in vars(runtime) if not n.startswith("_")}
        # Methods the package adds in Python (save, columns) are stubbed too.
        have |= {n for n in vars(runtime) if n in ("save", "columns")}
        assert public(stubbed) == have, name


def test_docstrings():
    for name in public(dir(_ltlc)):
        obj = getattr(_ltlc, name)
        if inspect.isclass(obj) or callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    for fn in (ltlc.compile, ltlc.simulate, ltlc.translate, ltlc.load_spec, ltlc.parse,
               ltlc.check, ltlc.Task.step, ltlc.Controller.velocity, ltlc.Automaton.accepts):
        assert fn.__doc__ and len(fn.__doc__) > 40, fn
