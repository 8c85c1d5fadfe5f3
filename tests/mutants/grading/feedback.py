"""Planted mistakes for lib/grading/feedback.py (see tests/mutation_check.py).

Each is a way the feedback goes wrong unnoticed: a wrong answer marked right, the wrong factor
guessed at a special angle, a student's object that breaks the feedback;
tests/grading/test_feedback.py and tests/grading/test_checks.py must catch each.
"""

MODULE = "lib/grading/feedback.py"
TESTS = ["tests/grading/test_feedback.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("a wrong answer's line marked ✓",
     '        if self.verdict == "correct":\n            return _("✓',
     '        if self.verdict != "undecided":\n            return _("✓'),
    ("sin θ guessed where cos θ vanishes",
     '    factor = "cos" if abs(np.cos(theta)) < 1e-9 else',
     '    factor = "cos" if abs(np.sin(theta)) < 1e-9 else'),
    ("a student's object whose str fails breaks the feedback",
     "    except Exception:  # any failure of a foreign __str__",
     "    except ArithmeticError:  # any failure of a foreign __str__"),
    ("Chinese feedback wrapped as English (one unbroken line)",
     "    if not _CJK.search(text):\n",
     "    if True:\n"),
    ("a Chinese line may start with a comma",
     "        sticky = token in _NO_LINE_START or",
     "        sticky = False or"),
    ("a Chinese character counted one column wide",
     '    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)',
     "    return len(text)"),
]
