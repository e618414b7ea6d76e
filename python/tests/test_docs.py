"""docs/python.md's example runs as shown; the type stubs name every public name; every function has a docstring."""
import ast
import os
import re

import flexarm
from conftest import SOURCE_DIR


def test_the_worked_example_runs(tmp_path, capsys):
    page = (SOURCE_DIR / "docs" / "python.md").read_text()
    block = re.search(r"## A worked example.*?```python\n(.*?)```", page, re.S).group(1)
    here = os.getcwd()
    os.chdir(tmp_path)  # the plot, if matplotlib is there, lands here
    try:
        exec(compile(block, "docs/python.md", "exec"), {})
    finally:
        os.chdir(here)
    printed = capsys.readouterr().out
    assert "peak torque 2.787 N m, degree 19" in printed  # the README's example prints 2.78..., degree 19


def stub_names():
    tree = ast.parse((SOURCE_DIR / "python" / "flexarm" / "__init__.pyi").read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def test_stubs_cover_the_module():
    missing = {name for name in flexarm.__all__ if not name.startswith("__")} - stub_names()
    assert not missing


def test_every_public_name_is_documented():
    for name in flexarm.__all__:
        value = getattr(flexarm, name)
        if callable(value):
            assert value.__doc__ and value.__doc__.strip(), name
        if isinstance(value, type) and not issubclass(value, BaseException):
            for member, attribute in vars(value).items():
                if member.startswith("_"):
                    continue
                assert getattr(attribute, "__doc__", None), f"{name}.{member}"
