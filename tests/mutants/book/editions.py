"""Planted mistakes for lib/book/editions.py (see tests/mutation_check.py)."""

MODULE = "lib/book/editions.py"
TESTS = ["tests/book/test_editions.py"]
MUTANTS = [
    ("the link one folder short",
     '    up = "../" * (target_uri.count("/") + 1)',
     '    up = "../" * target_uri.count("/")'),
    ("the link to the page's own edition",
     "    to = other(language)\n",
     "    to = edition(language)\n"),
    ("the Chinese build in English",
     '    sphinx["language"] = chosen.language\n',
     ""),
    ("an unknown language taken for English",
     '    if language not in EDITIONS:\n',
     '    if False:\n'),
    ("a translated message's glue looked up without its page",
     "        document[\"nb_renderer\"] = page[_RENDERER]\n",
     "        pass\n"),
    ("the renderer left on the translated message",
     '            del document["nb_renderer"]\n',
     "            pass\n"),
    ("the edition's HTML not replaced",
     "    shutil.rmtree(output, ignore_errors=True)\n    shutil.copytree",
     "    shutil.copytree"),
]
