"""Planted mistakes for lib/book/translations.py (see tests/mutation_check.py)."""

MODULE = "lib/book/translations.py"
TESTS = ["tests/book/test_translations.py"]
MUTANTS = [
    ("fuzzy translations counted as done",
     "    fuzzy = sum(1 for message in messages if message.fuzzy)\n",
     "    fuzzy = 0\n"),
    ("a fuzzy message is not reported",
     "        if message.fuzzy:\n            found.append(",
     "        if False:\n            found.append("),
    ("math added by a translation is not reported",
     "    problems += [f\"{_words(item)} is in the translation but not in the English\"\n"
     "                 for item in sorted(have - wanted)]\n",
     ""),
    ("a reference's title compared instead of its target",
     '                content = titled["target"] if titled else content\n',
     ""),
    ("inline math not found",
     '("inline", _INLINE_MATH), ',
     ""),
    ("a formula with words taken for markup alone",
     '    return not re.search(r"[A-Za-z]{2,}", prose)',
     '    return True'),
    ("obsolete entries kept",
     "        catalog.obsolete.clear()\n",
     "        pass\n"),
]
