"""Planted mistakes for lib/grading/language.py (see tests/mutation_check.py).

Each is a way the feedback's language or its catalog goes wrong unnoticed: a setting ignored, a
stale (fuzzy) translation shown, a translation that drops a value passed as complete, the
module tables' messages left out of the catalog; tests/grading/test_language.py must catch each.
"""

MODULE = "lib/grading/language.py"
TESTS = ["tests/grading/test_language.py"]
MUTANTS = [
    ("BOOK_LANGUAGE ignored",
     '    value = os.environ.get(VARIABLE) or "en"',
     '    value = "en"'),
    ("an unknown language accepted",
     "    if value not in LANGUAGES:",
     "    if value not in (*LANGUAGES, \"fr\", \"de\"):"),
    ("a fuzzy translation shown",
     "    return {m.id: m.string for m in entries if m.id and m.string and not m.fuzzy}",
     "    return {m.id: m.string for m in entries if m.id and m.string}"),
    ("a fuzzy entry passed as complete",
     "        elif entry.fuzzy:",
     "        elif entry.fuzzy and False:"),
    ("a translation's fields not compared with the English's",
     "        elif _fields(entry.string) != _fields(text):",
     "        elif len(_fields(entry.string)) > len(_fields(text)):"),
    ("the N_-marked messages left out of the catalog",
     '                    and node.func.id in ("_", "N_") and node.args):',
     '                    and node.func.id == "_" and node.args):'),
]
