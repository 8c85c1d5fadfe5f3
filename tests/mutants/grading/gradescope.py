"""Planted mistakes for lib/grading/gradescope.py (see tests/mutation_check.py): a Gradescope
autograder that misreports a score, grades without its sandbox, or ships what it must not."""

MODULE = "lib/grading/gradescope.py"
TESTS = ["tests/grading/test_gradescope.py"]
MUTANTS = [
    ("each part's score written as its max_score",
     '"score": float(graded["points"]), "max_score"', '"score": float(part.points), "max_score"',
     "record or wrong"),
    ("the total from the max_scores, not the scores",
     '"score": float(sum(test["score"] for test in tests)),',
     '"score": float(sum(test["max_score"] for test in tests)),', "record or wrong"),
    ("the sandbox check skipped: graded (and failing) without saying why",
     "    if problem and not unsafe:", "    if False:", "without_the_sandbox_nothing"),
    ("the submission run without the sandbox", "unsafe=unsafe, **(", "unsafe=True, **(",
     "forge"),
    ("of several notebooks, the first graded", "    if len(notebooks) == 1:",
     "    if len(notebooks) >= 1:", "two-notebooks"),
    ("the scripts not executable in the zip",
     "mode = SCRIPT_MODE if name in", "mode = 0o644 if name in", "laid_out or executable"),
    ("the leak check skipped",
     "        edition.check_imports(folder, {", "        dict(folder=folder, x={", "refused"),
    ("a failing run leaves no results.json",
     "            write_results(root, zero_results(reason))\n            return 0",
     "            return 0", "failing"),
]
