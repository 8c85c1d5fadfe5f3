"""Each planted mistake of tests/mutation_check.py makes the tests that guard its module fail."""

import pytest

import mutation_check


@pytest.mark.parametrize("module", sorted(mutation_check.MUTANTS))
def test_every_planted_mistake_is_caught(module, capsys):
    survivors = mutation_check.run([module])
    report = capsys.readouterr().out
    assert survivors == 0, report
