"""bench/: every benchmark script imports, and every lib module it names exists (the benches
are not run by the test command — they are slow by design — so a move must not break them
unseen)."""

import ast
import importlib
import importlib.util
import re

import pytest

from tests.conftest import ROOT, lib_name_exists

BENCHES = sorted((ROOT / "bench").glob("bench_*.py"))


@pytest.mark.parametrize("path", BENCHES, ids=lambda p: p.stem)
def test_the_bench_imports_and_names_only_modules_that_exist(path, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "bench"))
    spec = importlib.util.spec_from_file_location(f"bench_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert callable(module.measure)
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            for name in re.findall(r"(?<![\w/])lib(?:\.[a-z_]\w*)+", node.value):
                _importable_prefix(name, path)
            _check_code_imports(node.value, path)
        if isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "import_module":
            # a module name computed at run time could go stale unseen: import statically
            assert isinstance(node.args[0], ast.Constant), \
                f"{path.name}:{node.lineno} imports a module by a computed name"


def _check_code_imports(text: str, path):
    """The lib imports of a string that is Python code (run in a fresh process by a bench)."""
    try:
        tree = ast.parse(text)
    except SyntaxError:
        return
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "lib":
            for alias in node.names:
                _importable_prefix(f"{node.module}.{alias.name}", path)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "lib":
                    _importable_prefix(alias.name, path)


def _importable_prefix(name: str, path):
    assert lib_name_exists(name), f"{path.name} names {name}"


def test_a_planted_stale_name_is_found(tmp_path):
    with pytest.raises(AssertionError, match=r"names lib\.approach1"):
        _importable_prefix("lib.approach1", tmp_path / "bench_x.py")
    with pytest.raises(AssertionError, match=r"names lib\.approach1"):
        _check_code_imports("import time; from lib import approach1, symbols", tmp_path)
    _check_code_imports("from lib.exercise1 import approach1; from lib import symbols", tmp_path)
