"""lib.grading.language: the feedback's language, and the Chinese catalog of its sentences."""

from __future__ import annotations

import ast
import re
import shutil

import pytest
from babel.messages.pofile import read_po, write_po

from lib.grading import language
from lib.grading.checks import grade
from lib.grading.language import LanguageError, _, catalog_problems, set_language
from tests.grading.corpus.answers import CORPUS

CJK = re.compile(r"[\u4e00-\u9fff]")


@pytest.fixture(autouse=True)
def _english_afterwards(monkeypatch):
    monkeypatch.delenv(language.VARIABLE, raising=False)
    yield
    set_language(None)


# --------------------------------------------------------------------------- the setting
def test_the_language_is_the_notebooks_setting_else_the_environment_else_english(monkeypatch):
    assert language.language() == "en"
    monkeypatch.setenv(language.VARIABLE, "zh_CN")
    assert language.language() == "zh_CN"
    set_language("en")
    assert language.language() == "en"
    set_language(None)
    assert language.language() == "zh_CN"


def test_a_bad_language_names_the_setting_and_the_languages(monkeypatch):
    with pytest.raises(LanguageError, match=r"set_language's language must be one of en, zh_CN, "
                                            r"not 'fr'"):
        set_language("fr")
    monkeypatch.setenv(language.VARIABLE, "de")
    with pytest.raises(LanguageError, match=r"the environment variable BOOK_LANGUAGE must be one "
                                            r"of en, zh_CN, not 'de'"):
        language.language()


def test_english_is_the_message_itself_and_chinese_its_translation():
    message = "✓ {part} — {points}/{max_points} points. {feedback}"
    assert _(message) is message
    set_language("zh_CN")
    assert _(message) == "✓ {part} — {points}/{max_points} 分。{feedback}"
    assert _("a sentence no catalog has") == "a sentence no catalog has"


# --------------------------------------------------------------------------- the feedback
def _case(part, mistake=None):
    return next(c for c in CORPUS if c.part == part and (mistake is None or mistake in c.mistakes)
                and c.verdict == "wrong")


def _answer(case):
    scope: dict = {}
    exec(case.code, scope)
    return scope[f"answer_{case.part}"]


def test_a_wrong_homework_answer_gets_chinese_feedback_and_english_stays_the_same():
    from lib.symbols import ex1, t

    english = grade("1a", [ex1.x1.diff(t, 2)])
    assert english.line() == ("✗ 1a — 0/10 points. answer_1a has 1 equation; expected three "
                              "equations, one per coordinate x1, y1, θ.")
    set_language("zh_CN")
    chinese = grade("1a", [ex1.x1.diff(t, 2)])
    assert chinese.line() == ("✗ 1a — 0/10 分。answer_1a 有 1 个方程；应为三个方程，每个坐标 "
                              "x1、y1、θ 一个。")
    assert (chinese.verdict, chinese.points) == (english.verdict, english.points)


def test_a_recognised_mistake_is_named_with_its_hint_in_chinese():
    case = _case("1a", "1a.swapped_y_terms")
    english = grade("1a", _answer(case))
    assert english.feedback.startswith("✗ Recognised a common mistake: θ̈ and θ̇² swapped in the "
                                       "y1 equation. In the y1 equation")
    set_language("zh_CN")
    chinese = grade("1a", _answer(case))
    assert chinese.mistakes == english.mistakes == ("1a.swapped_y_terms",)
    assert chinese.feedback.startswith("✗ 识别出一个常见错误：y1 方程中 θ̈ 与 θ̇² 互换了。y1 方程中")
    assert "1a" in chinese.line() and "0/10 分" in chinese.line()


def test_a_wrong_practice_answer_gets_chinese_feedback_with_the_problems_hint():
    from lib.grading import practice
    from lib.symbols import t

    key = "cart_pendulum_lagrange"
    x, theta, *_others = practice.symbols(key)
    answer = [x.diff(t, 2), theta.diff(t, 2)]
    english = grade(key, answer)
    hint = practice.problem(key)["hint"]
    assert english.verdict == "wrong" and english.feedback.endswith(hint)
    assert "differ from the reference" in english.feedback
    set_language("zh_CN")
    chinese = grade(key, answer)
    line = chinese.line()
    assert CJK.search(chinese.feedback) and key in line and f"0/{english.max_points:g} 分" in line
    assert chinese.feedback.endswith(language.translations()[hint])
    assert "与参考值不同" in chinese.feedback


def test_the_check_cell_prints_chinese(capsys):
    from lib.grading.checks import check

    set_language("zh_CN")
    check("1a", "F = m a")
    printed = capsys.readouterr().out
    assert printed.startswith("✗ 1a — 0/10 分。answer_1a 是一个 Python 字符串")


# --------------------------------------------------------------------------- the catalog
def test_every_message_of_the_code_and_data_is_translated_with_its_fields():
    assert catalog_problems() == []
    assert len(language.messages()) > 300


def test_every_translation_has_chinese_and_keeps_the_code_names():
    with open(language.CATALOG, "rb") as file:
        entries = [m for m in read_po(file) if m.id]
    for entry in entries:
        for name in re.findall(r"`[^`]+`|check\([^)]*\)|answer_\w+|lib\.symbols", entry.id):
            assert name.replace("`", "") in entry.string, (entry.id, name)
    assert sum(bool(CJK.search(m.string)) for m in entries) > 0.95 * len(entries)


def _copy(tmp_path):
    copy = tmp_path / "feedback.po"
    shutil.copyfile(language.CATALOG, copy)
    return copy


def _rewrite(path, change):
    with open(path, "rb") as file:
        catalog = read_po(file, locale="zh_CN")
    for message in catalog:
        change(message)
    with open(path, "wb") as file:
        write_po(file, catalog, width=0)


def test_a_changed_english_message_becomes_fuzzy_and_is_reported(tmp_path, monkeypatch):
    copy = _copy(tmp_path)
    old = "{name} is nested too deeply; expected {expected}."
    new = "{name} is nested far too deeply; expected {expected}."
    messages = language.messages()
    assert old in messages
    changed = {(new if text == old else text): where for text, where in messages.items()}
    monkeypatch.setattr(language, "messages", lambda: changed)
    total, pending = language.update(copy)
    assert (total, pending) == (len(changed), 1)
    with open(copy, "rb") as file:
        entry = read_po(file)[new]
    assert entry.fuzzy and "嵌套过深" in entry.string
    assert catalog_problems(copy) == [f"fuzzy (its English changed): {new[:60]!r}"]
    assert new not in language.translations("zh_CN", copy)  # fuzzy stays English


def test_update_adds_a_new_message_untranslated(tmp_path, monkeypatch):
    copy = _copy(tmp_path)
    added = {**language.messages(), "A sentence new in the code.": "lib/grading/x.py:1"}
    monkeypatch.setattr(language, "messages", lambda: added)
    assert language.update(copy)[1] == 1
    assert catalog_problems(copy) == ["untranslated: 'A sentence new in the code.'"]


def test_a_translation_that_drops_or_renames_a_field_is_reported(tmp_path):
    copy = _copy(tmp_path)
    dropped = "{name} is the number {number}; expected {expected}."
    renamed = "{name} is nested too deeply; expected {expected}."

    def plant(message):
        if message.id == dropped:
            message.string = "{name} 是数；应为 {expected}。"
        elif message.id == renamed:
            message.string = "{name} 嵌套过深；应为 {expectation}。"

    _rewrite(copy, plant)
    problems = catalog_problems(copy)
    assert len(problems) == 2
    assert any("['expected', 'name'] are not the English's ['expected', 'name', 'number']" in p
               for p in problems)
    assert any("['expectation', 'name']" in p and "nested too deeply" in p for p in problems)


def test_a_removed_translation_is_reported(tmp_path):
    copy = _copy(tmp_path)
    removed = "✓ {part} — {points}/{max_points} points. {feedback}"

    def plant(message):
        if message.id == removed:
            message.string = ""

    _rewrite(copy, plant)
    assert catalog_problems(copy) == [f"untranslated: {removed[:60]!r}"]


def test_a_message_missing_from_the_catalog_is_reported(tmp_path, monkeypatch):
    copy = _copy(tmp_path)
    monkeypatch.setattr(language, "messages", lambda: {"Not there.": "x"})
    assert catalog_problems(copy) == ["not in the catalog (run python -m lib.grading.language): "
                                      "'Not there.'"]


def test_the_check_command_prints_complete(capsys):
    assert language.main(["--check"]) == 0
    assert capsys.readouterr().out.strip().endswith("feedback.po: complete")


# --------------------------------------------------------------------------- the code
#: The ``_()`` calls whose argument is not a literal, and why they need not be one: the
#: fingerprint files' sentences (data_messages), tables of N_-marked messages, and a practice
#: problem's N_-marked source.
NON_LITERAL = {
    "lib/grading/equations.py": {'_(mistake["name"])', '_(mistake["hint"])',
                                 "_(fourbar_models.NEITHER_MODEL)"},
    "lib/grading/forces.py": {'_(mistake["name"])', '_(mistake["hint"])'},
    "lib/grading/problem_kinds.py": {'_(mistake["name"])', '_(mistake["hint"])',
                                     '_(entry["hint"])'},
    "lib/grading/practice.py": {'_(entry["title"])'},
    "lib/grading/answers.py": {"_(self.source)"},
    "lib/grading/language.py": {"_(self._messages[key])"},
}


def _calls():
    root = language.LIB.parent
    for source in language.SOURCES:
        path = language.LIB / source
        for file in sorted(path.rglob("*.py")) if path.is_dir() else [path]:
            text = file.read_text(encoding="utf-8")
            for node in ast.walk(ast.parse(text)):
                if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                        and node.func.id in ("_", "N_"):
                    yield str(file.relative_to(root)), node, ast.get_source_segment(text, node)


def test_every_message_passed_to_gettext_is_a_literal_or_a_named_data_lookup():
    found = {}
    for where, node, segment in _calls():
        assert len(node.args) == 1 and not node.keywords, (where, segment)
        argument = node.args[0]
        if not (isinstance(argument, ast.Constant) and isinstance(argument.value, str)):
            found.setdefault(where, set()).add(segment)
    assert found == NON_LITERAL


def test_no_module_that_translates_uses_the_name_for_anything_else():
    checked = 0
    for source in ("grading", "problems", "grade.py"):
        path = language.LIB / source
        for file in sorted(path.rglob("*.py")) if path.is_dir() else [path]:
            text = file.read_text(encoding="utf-8")
            if not re.search(r"^from lib\.grading\.language import .*\b_\b", text, re.M):
                continue  # a module that does not translate may use _ as a throw-away name
            tree = ast.parse(text)
            stored = [n for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id == "_"
                      and isinstance(n.ctx, ast.Store)]
            assert not stored, f"{file}: _ assigned at line {stored[0].lineno if stored else 0}"
            checked += 1
    assert checked >= 10


def test_the_messages_tables_are_translated_when_read():
    from lib.grading import fourbar_models
    from lib.grading.answers import EXPECTED

    english = EXPECTED["2a"]
    tables = [*EXPECTED.values(), *fourbar_models.MODEL_NOTES.values(),
              *fourbar_models.BRANCH_MEANING.values(), fourbar_models.NEITHER_MODEL]
    assert set(filter(None, tables)) <= set(language.code_messages())  # N_ marks them
    set_language("zh_CN")
    assert EXPECTED["2a"] == language.translations()[english]
    assert fourbar_models.MODEL_NOTES["rigid"] == ""
    assert CJK.search(fourbar_models.MODEL_NOTES["point_mass"])
    assert sorted(EXPECTED) == ["1a", "1b", "1c", "2a", "2b"]


def test_data_messages_are_the_mistakes_and_the_problems_sentences():
    data = language.data_messages()
    assert "gravity missing" in data and "A pendulum on a cart: Cartesian coordinates" in data
    assert all(":" in where for where in data.values())
    assert not any(re.fullmatch(r"[\w.]+", text) for text in data)  # no ids, keys or names


def test_the_verdict_and_points_do_not_depend_on_the_language():
    """What the homework page says: the checks' language changes their words only. Every
    answer of the corpus (right, wrong, malformed, each recognised mistake) is graded alike."""
    for case in CORPUS:
        answer = _answer(case)
        set_language("en")
        english = grade(case.part, answer)
        set_language("zh_CN")
        chinese = grade(case.part, answer)
        assert (chinese.verdict, chinese.points, chinese.mistakes) == \
            (english.verdict, english.points, english.mistakes), case.part
        if english.feedback:
            assert CJK.search(chinese.line()), (case.part, chinese.line())
