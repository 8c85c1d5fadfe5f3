"""The language of the checker's feedback: English, or Chinese (``zh_CN``) in the Chinese edition.

Every sentence the checker writes goes through :func:`_` (gettext's name): a template,
formatted afterwards with ``.format(...)``, so that a translation can put the values where its
grammar wants them. The mistakes' names and hints of the fingerprint files go through it too.
The translations are a gettext catalog, :data:`CATALOG`, read with babel; a message that is
missing from it, or *fuzzy* (its English changed since it was translated), stays English.

The language is the notebook's setting: :func:`set_language` in the notebook, else the
environment variable ``BOOK_LANGUAGE`` — the Chinese edition's build sets it for its notebooks'
kernels, and the set-up cell of a notebook downloaded from the Chinese edition sets it
(:mod:`lib.book.downloads`) — else English.

    python -m lib.grading.language           # bring CATALOG in step with the code and data
    python -m lib.grading.language --check   # exit 1 if a message is untranslated or fuzzy

>>> set_language("en"); _("✗ {part} — {points}/{max_points} points. {feedback}")
'✗ {part} — {points}/{max_points} points. {feedback}'
>>> set_language("zh_CN"); _("✗ {part} — {points}/{max_points} points. {feedback}")
'✗ {part} — {points}/{max_points} 分。{feedback}'
>>> set_language(None)  # back to the environment's choice
"""

from __future__ import annotations

import ast
import json
import os
import string
import sys
from collections.abc import Mapping
from functools import cache
from pathlib import Path

__all__ = [
    "CATALOG",
    "LANGUAGES",
    "N_",
    "VARIABLE",
    "LanguageError",
    "Messages",
    "_",
    "catalog_problems",
    "code_messages",
    "data_messages",
    "language",
    "main",
    "messages",
    "set_language",
    "translations",
    "update",
]

LANGUAGES = ("en", "zh_CN")
VARIABLE = "BOOK_LANGUAGE"
PACKAGE = Path(__file__).resolve().parent
LIB = PACKAGE.parent
CATALOG = PACKAGE / "locale" / "zh_CN" / "LC_MESSAGES" / "feedback.po"
# where the feedback's sentences are written: code (calls of _) and the fingerprint files
# (the mistakes' names and hints, the practice problems' hints)
SOURCES = ("grading", "problems", "grade.py")
_chosen: str | None = None


class LanguageError(ValueError):
    """An unknown language: the message names the setting and the languages there are."""


def _checked(value: str, setting: str) -> str:
    if value not in LANGUAGES:
        raise LanguageError(f"{setting} must be one of {', '.join(LANGUAGES)}, not {value!r}")
    return value


def set_language(value: str | None) -> None:
    """Choose the feedback's language for this kernel: ``"en"`` or ``"zh_CN"``; None goes back
    to the environment's (``BOOK_LANGUAGE``, else English)."""
    global _chosen
    _chosen = None if value is None else _checked(value, "set_language's language")


def language() -> str:
    """The feedback's language now."""
    if _chosen is not None:
        return _chosen
    value = os.environ.get(VARIABLE) or "en"
    return _checked(value, f"the environment variable {VARIABLE}")


def _(message: str) -> str:
    """The message in the feedback's language (itself in English, or when not translated)."""
    if language() == "en" or not message:
        return message
    return translations(language()).get(message, message)


def N_(message: str) -> str:
    """Mark a message for the catalog without translating it (gettext's ``gettext_noop``): a
    module's constant, made at import, is translated where it is read (:class:`Messages`)."""
    return message


class Messages(Mapping):
    """A module's table of messages (each marked with :func:`N_`), translated when read: the
    language is the one at the time of the feedback, not of the import.

    >>> notes = Messages({"none": "", "one": N_("(λ is eliminated in your answer.)")})
    >>> set_language("zh_CN"); notes["one"]
    '（你的答案中消去了 λ。）'
    >>> set_language(None); notes["one"], notes["none"]
    ('(λ is eliminated in your answer.)', '')
    """

    def __init__(self, messages: Mapping[str, str]):
        self._messages = dict(messages)

    def __getitem__(self, key):
        return _(self._messages[key])

    def __iter__(self):
        return iter(self._messages)

    def __len__(self):
        return len(self._messages)


@cache
def translations(language: str = "zh_CN", catalog: Path | None = None) -> dict[str, str]:
    """A language's translations, English → translated; fuzzy and empty ones left out."""
    path = catalog or CATALOG
    if language == "en" or not path.is_file():
        return {}
    from babel.messages.pofile import read_po

    with open(path, "rb") as file:
        entries = read_po(file)
    return {m.id: m.string for m in entries if m.id and m.string and not m.fuzzy}


def _literal(node) -> str | None:
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None


def code_messages(root: Path = LIB) -> dict[str, str]:
    """Every literal passed to ``_`` (or marked with ``N_``) in lib's grading and problem
    code → where it is."""
    found = {}
    paths = []
    for source in SOURCES:
        path = root / source
        paths += sorted(path.rglob("*.py")) if path.is_dir() else [path]
    for path in paths:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                    and node.func.id in ("_", "N_") and node.args):
                text = _literal(node.args[0])
                if text is not None:
                    found.setdefault(text, f"{path.relative_to(root.parent)}:{node.lineno}")
    return found


def data_messages(files: list[Path] | None = None) -> dict[str, str]:
    """The sentences of the fingerprint files the feedback shows: each mistake's name and hint
    (homework parts and practice problems), and each practice problem's title and hint.
    ``files``: the homework's fingerprints and the practice ones (default: the assignment's)."""
    from lib.grading.checks import assignment_file

    found = {}
    for path in files or [assignment_file("fingerprints.json"), assignment_file("practice.json")]:
        data = json.loads(path.read_text(encoding="utf-8"))
        entries = [(f"parts/{key}", part, ()) for key, part in data.get("parts", {}).items()]
        entries += [(f"problems/{key}", problem, ("title", "hint"))
                    for key, problem in data.get("problems", {}).items()]
        for where, entry, own in entries:
            for field in own:
                if entry.get(field):
                    found.setdefault(entry[field], f"{path.name}:{where}/{field}")
            for mistake in entry.get("mistakes", []):
                for field in ("name", "hint"):
                    if mistake.get(field):
                        found.setdefault(mistake[field],
                                         f"{path.name}:{where}/{mistake['id']}/{field}")
    return found


def messages() -> dict[str, str]:
    """Every message of the feedback, English → where it comes from."""
    return {**data_messages(), **code_messages()}


def _fields(text: str) -> list[str]:
    try:
        return sorted(name for _text, name, _spec, _conv in string.Formatter().parse(text)
                      if name is not None)
    except ValueError:
        return ["<malformed>"]


def update(catalog: Path = CATALOG) -> tuple[int, int]:
    """Merge :func:`messages` into the catalog (babel's update: a new message untranslated, a
    changed one fuzzy with its old translation); returns (messages, untranslated or fuzzy)."""
    from babel.messages.catalog import Catalog
    from babel.messages.pofile import read_po, write_po

    template = Catalog(project="planar-multibody-book feedback")
    for text, where in messages().items():
        template.add(text, locations=[(where.rsplit(":", 1)[0], 0)])
    if catalog.is_file():
        with open(catalog, "rb") as file:
            current = read_po(file, locale="zh_CN")
    else:
        current = Catalog(locale="zh_CN", project="planar-multibody-book feedback")
    current.update(template, update_header_comment=False)
    current.obsolete.clear()  # git keeps old translations
    catalog.parent.mkdir(parents=True, exist_ok=True)
    with open(catalog, "wb") as file:
        write_po(file, current, width=0, omit_header=False, include_lineno=False)
    translations.cache_clear()
    pending = [m for m in current if m.id and (m.fuzzy or not m.string)]
    return len([m for m in current if m.id]), len(pending)


def catalog_problems(catalog: Path = CATALOG) -> list[str]:
    """Why the catalog is not ready: a message of the code or data missing, untranslated or
    fuzzy, or a translation whose {fields} differ from the English's."""
    from babel.messages.pofile import read_po

    with open(catalog, "rb") as file:
        entries = {m.id: m for m in read_po(file) if m.id}
    problems = []
    for text in messages():
        start = text[:60]
        entry = entries.get(text)
        if entry is None:
            problems.append(f"not in the catalog (run python -m lib.grading.language): {start!r}")
        elif entry.fuzzy:
            problems.append(f"fuzzy (its English changed): {start!r}")
        elif not entry.string:
            problems.append(f"untranslated: {start!r}")
        elif _fields(entry.string) != _fields(text):
            problems.append(f"the translation's fields {_fields(entry.string)} are not the "
                            f"English's {_fields(text)}: {start!r}")
    return problems


def main(argv: list[str]) -> int:
    if "--check" in argv:
        problems = catalog_problems()
        print("\n".join(problems) or f"{CATALOG.relative_to(LIB.parent)}: complete")
        return 1 if problems else 0
    total, pending = update()
    print(f"{CATALOG.relative_to(LIB.parent)}: {total} messages, {pending} to translate")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
