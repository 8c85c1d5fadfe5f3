"""The layout of lib/ keeps its rules (README, "Layout"): physics imports nothing from
presentation or grading, no module reaches into another's private names, modules stay small,
and tests/ and tests/mutants/ mirror lib/.

Each rule is a function over a source tree that returns the violations it finds, so the tests
below run it on the repository (no violation) and on a small planted tree (the violation is
found): a rule that cannot fail is not a test.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from tests.conftest import ROOT, lib_name_exists

PHYSICS = ("lib.exercise1", "lib.fourbar", "lib.planar", "lib.symbols")
PRESENTATION_AND_GRADING = ("lib.book", "lib.grading", "lib.grade")
MAX_LINES = 650  # "~600": a module that passes it is split by responsibility
# The modules whose tests live in a file not named after them, and why.
TESTED_ELSEWHERE = {
    "lib/book/sphinx_extension.py": "tests/test_book.py builds the book with it and checks "
                                    "every page in a browser",
    "lib/problems/homework/_exercise1.py": "what parts 1a–1e share: tests/problems/homework/"
                                           "test_1a.py … test_1e.py test the parts built on it",
    "lib/problems/homework/_exercise2.py": "what parts 2a and 2b share: tests/problems/homework/"
                                           "test_2a.py and test_2b.py",
}
# The module names of the flat layout; nothing may be left there.
OLD_MODULES = ("exercise1", "approach1", "approach2", "newton_euler", "equivalence",
               "exercise1_simulation", "exercise1_mistakes", "fourbar", "fourbar_mistakes",
               "figures", "fourbar_plots", "animation", "widgets", "show", "book_html")


def modules(root: Path) -> dict[str, Path]:
    """Every module under root/lib, by dotted name (a package by its own name)."""
    found = {}
    for path in sorted((root / "lib").rglob("*.py")):
        name = ".".join(path.relative_to(root).with_suffix("").parts).removesuffix(".__init__")
        found[name] = path
    return found


def _imports(tree: ast.AST, name: str, is_package: bool):
    """(imported module, imported name or None, line) for every import in a module, at any
    depth (a function-level import counts), with relative imports resolved."""
    package = name if is_package else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, None, alias.asname, node.lineno
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parts, base] if base else parts)
            for alias in node.names:
                yield base, alias.name, alias.asname, node.lineno


def _within(module: str, packages) -> bool:
    return any(module == p or module.startswith(p + ".") for p in packages)


def physics_imports_presentation(root: Path) -> list[str]:
    """Imports of lib.book or lib.grading (or lib.grade) from a physics module."""
    found = modules(root)
    bad = []
    for name, path in found.items():
        if not _within(name, PHYSICS):
            continue
        tree = ast.parse(path.read_text(), str(path))
        for module, imported, _, line in _imports(tree, name, path.name == "__init__.py"):
            target = f"{module}.{imported}" if imported and f"{module}.{imported}" in found \
                else module
            if _within(target, PRESENTATION_AND_GRADING):
                bad.append(f"{path.relative_to(root)}:{line} imports {target}")
    return bad


def _dotted(node: ast.AST) -> str | None:
    """'a.b.c' for a chain of attribute accesses on a name, else None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        return ".".join([node.id, *reversed(parts)])
    return None


def private_imports(root: Path) -> list[str]:
    """Uses of another lib module's private names: ``from lib.x import _y``, or ``m._y`` where
    m names another lib module (imported as a module, or reached as ``lib.x``)."""
    found = modules(root)
    bad = []
    for name, path in found.items():
        tree = ast.parse(path.read_text(), str(path))
        aliases = {}  # local name -> lib module it refers to
        for module, imported, asname, line in _imports(tree, name, path.name == "__init__.py"):
            if not _within(module, ("lib",)):
                continue
            if imported is None:  # import lib.x.y [as m]
                if asname:
                    aliases[asname] = module
                else:
                    aliases[module.split(".")[0]] = module.split(".")[0]
            elif f"{module}.{imported}" in found:  # from lib.x import y (a module)
                aliases[asname or imported] = f"{module}.{imported}"
            # ``_`` is gettext's name (lib.grading.language), public by convention
            elif imported.startswith("_") and not imported.startswith("__") and module != name \
                    and imported != "_":
                bad.append(f"{path.relative_to(root)}:{line} imports {module}.{imported}")
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                    and not node.attr.startswith("__")):
                continue
            chain = _dotted(node.value)
            if chain is None:
                continue
            head, _, rest = chain.partition(".")
            if head not in aliases:
                continue
            target = aliases[head] + ("." + rest if rest else "")
            if target in found and target != name:
                bad.append(f"{path.relative_to(root)}:{node.lineno} uses {target}.{node.attr}")
    return bad


def long_modules(root: Path, limit: int = MAX_LINES) -> list[str]:
    return [f"{path.relative_to(root)}: {n} lines (more than {limit})"
            for path in modules(root).values()
            if (n := len(path.read_text().splitlines())) > limit]


def _defines_something(path: Path) -> bool:
    return any(isinstance(node, (ast.FunctionDef, ast.ClassDef))
               for node in ast.parse(path.read_text()).body)


def untested_modules(root: Path) -> list[str]:
    """Modules without tests/<package>/test_<module>.py. A package's __init__.py that only
    hands names on needs none; one that defines functions is tested as
    tests/<parent>/test_<package>.py."""
    bad = []
    for path in modules(root).values():
        relative = path.relative_to(root / "lib")
        if str(path.relative_to(root)) in TESTED_ELSEWHERE or path.name == "__main__.py":
            continue
        if path.name == "__init__.py":
            if not _defines_something(path) or len(relative.parts) == 1:
                continue
            relative = relative.parent.with_suffix(".py")
        expected = root / "tests" / relative.parent / f"test_{relative.name}"
        if not expected.is_file():
            bad.append(f"{path.relative_to(root)} has no {expected.relative_to(root)}")
    return bad


def stray_tests(root: Path) -> list[str]:
    """Test files under a mirror folder of tests/ whose module does not exist in lib/ (a
    test left behind by a move). Top-level tests/ also holds the tests of the whole book."""
    bad = []
    for path in sorted((root / "tests").rglob("test_*.py")):
        relative = path.relative_to(root / "tests")
        if len(relative.parts) == 1 or relative.parts[0] in ("mutants", "artifacts"):
            continue
        module = root / "lib" / relative.parent / path.name.removeprefix("test_")
        if not module.is_file() and not (module.with_suffix("") / "__init__.py").is_file():
            bad.append(f"{path.relative_to(root)}: no {module.relative_to(root)}")
    return bad


def misplaced_mutants(root: Path) -> list[str]:
    """Files of planted mistakes not at tests/mutants/<the module's path under lib/> (for a
    hand-written script, lib/<path>/<name>.js: tests/mutants/<path>/<name>_js.py)."""
    bad = []
    folder = root / "tests" / "mutants"
    for path in sorted(folder.rglob("*.py")):
        tree = ast.parse(path.read_text())
        module = next((node.value.value for node in tree.body
                       if isinstance(node, ast.Assign)
                       and any(getattr(t, "id", None) == "MODULE" for t in node.targets)
                       and isinstance(node.value, ast.Constant)), None)
        expected = "lib/" + str(path.relative_to(folder))
        if path.stem.endswith("_js"):  # the planted mistakes of a hand-written script
            expected = expected.removesuffix("_js.py") + ".js"
        if module != expected:
            bad.append(f"{path.relative_to(root)} mutates {module}, not {expected}")
    return bad


def left_at_old_paths(root: Path) -> list[str]:
    return [f"lib/{name}.py" for name in OLD_MODULES if (root / "lib" / f"{name}.py").exists()]


def readme_table_disagrees(root: Path) -> list[str]:
    """The README's module table ("Layout") names every module outside lib/grading/ (which
    has its own list, in its __init__.py), and every path it names exists. A folder of
    problem files (each one problem, added without editing anything else, issue #15) is
    one row, ``lib/problems/practice/<key>.py``: every file there must have its test."""
    rows = [line for line in (root / "README.md").read_text().splitlines()
            if line.startswith("| `lib/")]
    bad, listed = [], set()
    for row in rows:
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        paths = [cells[0], *cells[-1].split(",")]
        for path in (part.strip().strip("`") for part in paths):
            if "<key>" in path:
                continue  # a folder's pattern, checked per file below
            if path.startswith(("lib/", "tests/")) and not (root / path).exists():
                bad.append(f"README names {path}, which does not exist")
        listed.add(cells[0].strip("`"))
    patterns = [p for p in listed if "<key>" in p]
    for path in modules(root).values():
        relative = str(path.relative_to(root))
        if path.name == "__init__.py" or relative.startswith("lib/grading/"):
            continue
        covered = [p for p in patterns if re.fullmatch(
            re.escape(p).replace(re.escape("<key>"), r"[a-z0-9_]+"), relative)]
        if relative not in listed and not covered:
            bad.append(f"README's module table does not list {relative}")
    return bad


def package_lists_disagree(root: Path) -> list[str]:
    """Each package's __init__.py docstring lists its modules (``:mod:`lib.grading.judge```):
    every module of the package, and no module that is not there."""
    bad = []
    found = modules(root)
    for package, path in found.items():
        if path.name != "__init__.py" or package == "lib":
            continue
        doc = ast.get_docstring(ast.parse(path.read_text())) or ""
        members = {name for name in found
                   if name.rpartition(".")[0] == package and not name.endswith("__main__")}
        named = set(re.findall(r":mod:`(" + re.escape(package) + r"\.\w+)`", doc))
        bad += [f"{path.relative_to(root)} does not list {m}" for m in sorted(members - named)]
        bad += [f"{path.relative_to(root)} lists {m}, which is not there"
                for m in sorted(named - set(found))]
    return bad


RULES = [physics_imports_presentation, private_imports, long_modules, untested_modules,
         stray_tests, misplaced_mutants, left_at_old_paths, readme_table_disagrees,
         package_lists_disagree]


@pytest.mark.parametrize("rule", RULES, ids=lambda rule: rule.__name__)
def test_the_repository_keeps_the_rule(rule):
    violations = rule(ROOT)
    assert not violations, "\n".join(violations)


# ----------------------------------------------------------------------------- planted
def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for relative, text in files.items():
        path = tmp_path / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        if text is None:  # planted: the file is gone
            path.unlink(missing_ok=True)
        else:
            path.write_text(text)
    return tmp_path


CLEAN = {
    "lib/__init__.py": "",
    "lib/planar.py": "def twist():\n    return 1\n\n\ndef _hidden():\n    return 2\n",
    "lib/fourbar/__init__.py": '"""- :mod:`lib.fourbar.kinematics`"""\n'
                               "from lib.fourbar.kinematics import closure\n",
    "lib/fourbar/kinematics.py": "from lib import planar\n\n\ndef closure():\n"
                                 "    return planar.twist()\n",
    "lib/book/__init__.py": '"""- :mod:`lib.book.plots`"""\n',
    "lib/book/plots.py": "from lib import fourbar\n",
    "tests/test_planar.py": "", "tests/fourbar/test_kinematics.py": "",
    "tests/book/test_plots.py": "",
    "tests/mutants/planar.py": 'MODULE = "lib/planar.py"\n',
    "README.md": "| `lib/planar.py` | twists | `tests/test_planar.py` |\n"
                 "| `lib/fourbar/kinematics.py` | closure | `tests/fourbar/test_kinematics.py` |\n"
                 "| `lib/book/plots.py` | plots | `tests/book/test_plots.py` |\n",
}


def test_a_clean_tree_keeps_every_rule(tmp_path):
    root = _tree(tmp_path, CLEAN)
    for rule in RULES:
        assert rule(root) == [], rule.__name__


@pytest.mark.parametrize("rule, files, expected", [
    pytest.param(physics_imports_presentation,
                 {"lib/fourbar/kinematics.py": "from lib.book import plots\n"},
                 "kinematics.py:1 imports lib.book.plots", id="physics-imports-book"),
    pytest.param(physics_imports_presentation,
                 {"lib/planar.py": "def f():\n    import lib.grading.checks\n"},
                 "planar.py:2 imports lib.grading.checks", id="function-level-import"),
    pytest.param(physics_imports_presentation,
                 {"lib/fourbar/kinematics.py": "from ..book import plots\n"},
                 "imports lib.book", id="relative-import"),
    pytest.param(private_imports,
                 {"lib/book/plots.py": "from lib.planar import _hidden\n"},
                 "plots.py:1 imports lib.planar._hidden", id="from-import"),
    pytest.param(private_imports,
                 {"lib/book/plots.py": "from lib import planar\nx = planar._hidden()\n"},
                 "plots.py:2 uses lib.planar._hidden", id="module-attribute"),
    pytest.param(private_imports,
                 {"lib/book/plots.py": "import lib.planar\nx = lib.planar._hidden()\n"},
                 "uses lib.planar._hidden", id="dotted-path"),
    pytest.param(private_imports,
                 {"lib/book/plots.py": "import lib.planar as p\nx = p._hidden\n"},
                 "uses lib.planar._hidden", id="aliased-module"),
    pytest.param(long_modules, {"lib/planar.py": "x = 1\n" * (MAX_LINES + 1)},
                 "lib/planar.py", id="long-module"),
    pytest.param(untested_modules, {"lib/fourbar/lagrange.py": ""},
                 "tests/fourbar/test_lagrange.py", id="untested-module"),
    pytest.param(untested_modules, {"lib/book/figures/__init__.py": "def draw():\n    pass\n"},
                 "tests/book/test_figures.py", id="untested-package"),
    pytest.param(stray_tests, {"tests/fourbar/test_gone.py": ""},
                 "no lib/fourbar/gone.py", id="stray-test"),
    pytest.param(misplaced_mutants, {"tests/mutants/fourbar.py": 'MODULE = "lib/planar.py"\n'},
                 "not lib/fourbar.py", id="misplaced-mutants"),
    pytest.param(left_at_old_paths, {"lib/approach1.py": ""}, "lib/approach1.py",
                 id="old-path"),
    pytest.param(readme_table_disagrees, {"lib/fourbar/lagrange.py": ""},
                 "does not list lib/fourbar/lagrange.py", id="module-missing-from-readme"),
    pytest.param(package_lists_disagree, {"lib/book/figures.py": ""},
                 "does not list lib.book.figures", id="package-list-misses-a-module"),
    pytest.param(package_lists_disagree,
                 {"lib/book/__init__.py": '"""- :mod:`lib.book.plots` - :mod:`lib.book.gone`"""'},
                 "lists lib.book.gone", id="package-list-names-a-gone-module"),
    pytest.param(readme_table_disagrees, {"tests/book/test_plots.py": None},
                 "names tests/book/test_plots.py", id="readme-names-a-missing-file"),
])
def test_a_planted_violation_is_found(tmp_path, rule, files, expected):
    root = _tree(tmp_path, {**CLEAN, **files})
    violations = rule(root)
    assert any(expected in v for v in violations), violations


def test_a_module_may_use_its_own_private_names(tmp_path):
    root = _tree(tmp_path, {**CLEAN, "lib/planar.py": "def _a():\n    return 1\n\n\n"
                                                      "import lib.planar\nx = lib.planar._a\n"})
    assert private_imports(root) == []


# ----------------------------------------------------------------------------- pages
def stale_names(root: Path) -> list[str]:
    """Names ``lib.x.y`` and paths ``lib/x/y.py`` in the book's pages, notebooks, README and
    configuration that do not exist (a page left behind by a move). Names are resolved by
    importing the real package: the longest importable prefix must have the rest as
    attributes."""
    files = [*sorted((root / "book").rglob("*.md")), *sorted((root / "book").rglob("*.ipynb")),
             root / "README.md", root / "_config.yml"]
    bad = []
    for path in (p for p in files if p.is_file()):
        text = path.read_text()
        for name in sorted(set(re.findall(r"(?<![\w/.])lib(?:\.[a-z_]\w*)+", text))):
            if name in ("lib.x",):  # the README's rule uses it as a placeholder
                continue
            found = lib_name_exists(name)
            if not found:
                bad.append(f"{path.relative_to(root)} names {name}")
        for relative in sorted(set(re.findall(r"(?<![\w/])lib/[\w/]+\.py", text))):
            if not (root / relative).exists():
                bad.append(f"{path.relative_to(root)} names {relative}")
    return bad


def test_the_pages_name_only_what_exists():
    assert stale_names(ROOT) == []


def test_a_stale_name_on_a_page_is_found(tmp_path):
    root = _tree(tmp_path, {"README.md": "see `lib.approach1` and lib/fourbar.py\n",
                            "lib/__init__.py": ""})
    assert stale_names(root) == ["README.md names lib.approach1", "README.md names lib/fourbar.py"]
