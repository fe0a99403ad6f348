"""fsg.pyi describes the module as built, and everything public is documented."""
import ast
import inspect
import os
import pathlib

import fsg

STUB = pathlib.Path(os.environ["FSG_SOURCE_DIR"]) / "python" / "fsg.pyi"
TYPING_ONLY = {"Float64Array", "SceneRef", "Detection", "EdgeScore"}  # aliases that exist only for type checkers


def stub_tree():
    return ast.parse(STUB.read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_classes():
    out = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            out[node.name] = members
    return out


def test_stub_names_are_the_module_names():
    names = set()
    for node in stub_tree().body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    assert public(names) - TYPING_ONLY == public(dir(fsg))


def test_stub_classes_have_the_module_members():
    for name, members in stub_classes().items():
        cls = getattr(fsg, name)
        if issubclass(cls, BaseException):
            continue  # attributes set per instance (checked in test_errors)
        assert public(members) == public(vars(cls)), name
        for dunder in ("__len__", "__getitem__", "__iter__", "__next__", "__enter__", "__exit__", "__init__"):
            if dunder in members:
                assert dunder in vars(cls), f"{name}.{dunder}"


def documentation(obj):
    """The text of a docstring beyond pybind11's generated signature line."""
    doc = inspect.getdoc(obj) or ""
    lines = doc.splitlines()
    if lines and "(" in lines[0] and "->" in lines[0]:
        lines = lines[1:]
    return "\n".join(lines).strip()


def test_everything_public_is_documented():
    assert documentation(fsg)
    for name in public(dir(fsg)) - {"__version__", "schema_version"}:
        obj = getattr(fsg, name)
        if isinstance(obj, (str, int)):
            continue
        assert documentation(obj), f"fsg.{name} has no docstring"
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for member, value in vars(obj).items():
                if member.startswith("_") or isinstance(value, property):
                    continue
                assert documentation(value), f"fsg.{name}.{member} has no docstring"
