"""The examples in lib's docstrings are true (they double as documentation). Every module of
lib/ and of its packages is collected, so a new module's examples are tested without anyone
adding it here."""

import doctest
import importlib
import pkgutil

import pytest

import lib

MODULES = sorted(m.name for m in pkgutil.walk_packages(lib.__path__, "lib.")
                 if not m.name.endswith(".__main__"))  # a command, not a library
# modules whose behaviour is all in figures, commands or tables, without docstring examples
WITHOUT_EXAMPLES = {"lib", "lib.exercise1", "lib.book", "lib.book.explorers", "lib.book.diagrams",
                    "lib.book.figures",
                    "lib.tasks",
                    "lib.exercise1.system", "lib.exercise1.mistakes", "lib.book.animation",
                    "lib.grade", "lib.grading", "lib.grading.runner", "lib.grading.zygote",
                    "lib.grading.fingerprints"}


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    if name not in WITHOUT_EXAMPLES:
        assert result.attempted > 0, f"{name} has no docstring examples"
