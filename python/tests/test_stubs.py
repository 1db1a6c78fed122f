"""The type stubs state what the compiled module has: every name and method in
babble/_babble.pyi exists at run time, and every public one at run time is in the stubs."""

import ast
import os

import babble
from babble import _babble

STUBS = os.path.join(os.path.dirname(__file__), "..", "babble", "_babble.pyi")


def stub_names():
    tree = ast.parse(open(STUBS, encoding="utf-8").read())
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {
                item.name for item in node.body if isinstance(item, ast.FunctionDef)
            }
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = set()
    return names


def test_every_stub_exists():
    for name, members in stub_names().items():
        assert hasattr(_babble, name), name
        for member in members - {"__init__"}:
            assert hasattr(getattr(_babble, name), member), f"{name}.{member}"


def test_every_public_name_has_a_stub_and_a_docstring():
    stubs = stub_names()
    for name in dir(_babble):
        if name.startswith("_"):
            continue
        assert name in stubs, name
        assert getattr(_babble, name).__doc__, name
        assert hasattr(babble, name), f"babble.{name}"
