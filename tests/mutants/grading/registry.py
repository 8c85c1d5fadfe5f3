"""Planted mistakes for lib/grading/registry.py."""

MODULE = "lib/grading/registry.py"
TESTS = ["tests/grading/test_registry.py"]
MUTANTS = [
    ("a problem's points taken from the homework", 'problem["max_points"], problem["kind"]',
     '10, problem["kind"]'),
    ("the practice file's absence breaks the homework",
     "    except (OSError, ValueError):\n        return out",
     "    except KeyError:\n        return out"),
]
