"""The examples in lib's docstrings are true (they double as documentation)."""

import doctest
import importlib

import pytest

MODULES = ["lib.symbols", "lib.planar", "lib.show", "lib.homework", "lib.figures"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    if name != "lib.figures":
        assert result.attempted > 0, f"{name} has no docstring examples"
