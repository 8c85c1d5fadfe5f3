"""The Chinese edition's gettext catalogs: keeping them in step with the pages, and checking them.

The book is written in English; the Chinese edition (:mod:`lib.book.editions`) is the same
pages with Sphinx's gettext catalogs applied, one catalog per page:
``book/locale/zh_CN/LC_MESSAGES/book/<page>.po``. A message is one paragraph, heading, list
item or table cell of a page, as Sphinx extracts it (``sphinx-build -b gettext``).

* :func:`update` extracts the messages (Jupyter Book's gettext builder, into
  ``_build/gettext/``) and merges them into the catalogs with ``sphinx-intl update``: a new
  message arrives untranslated, and a message whose English changed keeps its old translation
  marked *fuzzy* — which Sphinx does not use, and :func:`statistics` counts as not done.
* :func:`statistics` counts a catalog's messages: translated, fuzzy, untranslated.
* :func:`markup_problems` checks that a translation keeps what the pages share between the
  editions: math, code, the targets of cross-references and citations, link URLs. A
  translation may reword the prose around them, never them.

Command line: ``python3 -m lib.tasks translations`` (``python -m lib.book.translations --update``:
update, then print the statistics), ``python -m lib.book.translations [--check] [CATALOG ...]``
(print the statistics; with ``--check``, fail on a fuzzy or untranslated message or a markup
problem).

>>> markup("Let $q = (x_1, y_1)$; see {eq}`eq-a1` and {doc}`the statement <statement>`.")
('$q = (x_1, y_1)$', '{doc}statement', '{eq}eq-a1')
>>> for problem in markup_problems("Gravity $g$ acts along $-y$.", "重力 $g$ 沿 $y$ 负方向。"):
...     print(problem)
math $-y$ is missing from the translation
math $y$ is in the translation but not in the English
>>> needs_no_translation("$m_{1}$"), needs_no_translation("the mass $m_1$")
(True, False)
"""

from __future__ import annotations

import re
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from lib.tasks import ROOT

LANGUAGE = "zh_CN"
LOCALE = ROOT / "book" / "locale"
# Jupyter Book's gettext build has its own output folder: Sphinx refuses to share the doctrees
# of the HTML build with another builder
GETTEXT_OUTPUT = ROOT / "_build" / "gettext"
TEMPLATES = GETTEXT_OUTPUT / "_build" / "gettext"
# the share of a catalog's messages that must be translated (not fuzzy) for the edition
REQUIRED_SHARE = 0.95

# What the two editions share inside a message, in the order it is searched for (display math
# before inline math, roles before plain code). A cross-reference's shown title may be
# translated; its target may not.
_DISPLAY_MATH = r"\$\$.+?\$\$"
_INLINE_MATH = r"(?<![\\$])\$(?!\$)(?:\\.|[^$\\])+?\$"
_ROLE = r"\{(?P<role>[a-z][\w:-]*)\}`(?P<content>[^`]*)`"
_CODE = r"(?P<ticks>`+)(?P<code>.+?)(?P=ticks)"
_LINK = r"\[(?:[^\]]*)\]\((?P<url>[^)\s]+)\)"
_MARKUP = re.compile("|".join(f"(?P<{name}>{pattern})" for name, pattern in [
    ("display", _DISPLAY_MATH), ("role_all", _ROLE), ("code_all", _CODE),
    ("inline", _INLINE_MATH), ("link", _LINK)]), re.S)
# roles whose backquoted text is "title <target>" or "target"
_TITLED = {"doc", "ref", "numref", "term", "download", "any"}


def markup(text: str) -> tuple[str, ...]:
    """What of a message both editions must share: its math, code, cross-reference and citation
    targets and link URLs, sorted (each once per occurrence)."""
    found = []
    for match in _MARKUP.finditer(text):
        if match["role_all"]:
            role, content = match["role"], match["content"]
            if role in _TITLED:
                titled = re.fullmatch(r"(?s).*<(?P<target>[^<>]+)>", content)
                content = titled["target"] if titled else content
            found.append(f"{{{role}}}{content.strip()}")
        elif match["code_all"]:
            found.append(f"`{match['code']}`")
        elif match["link"]:
            found.append(f"link {match['url']}")
        else:
            found.append(match.group(0))
    return tuple(sorted(found))


def _words(item: str) -> str:
    kind = ("math" if item.startswith("$") else "code" if item.startswith("`")
            else "link" if item.startswith("link ") else "reference")
    return f"{kind} {item.removeprefix('link ')}"


def markup_problems(english: str, translation: str) -> list[str]:
    """What the translation lost or added of the message's shared markup (empty: none)."""
    wanted, have = Counter(markup(english)), Counter(markup(translation))
    problems = [f"{_words(item)} is missing from the translation"
                for item in sorted(wanted - have)]
    problems += [f"{_words(item)} is in the translation but not in the English"
                 for item in sorted(have - wanted)]
    return problems


def needs_no_translation(message: str) -> bool:
    """Whether a message is markup alone (a symbol, a formula, code): its translation is
    itself."""
    prose = _MARKUP.sub(" ", message)
    return not re.search(r"[A-Za-z]{2,}", prose)


def read_catalog(path: Path):
    """The catalog (babel's :class:`~babel.messages.catalog.Catalog`) of one .po file."""
    from babel.messages.pofile import read_po

    with open(path, "rb") as file:
        return read_po(file)


@dataclass(frozen=True)
class Statistics:
    """A catalog's messages: translated (and not fuzzy), fuzzy, untranslated."""

    catalog: str
    translated: int
    fuzzy: int
    untranslated: int

    @property
    def total(self) -> int:
        return self.translated + self.fuzzy + self.untranslated

    @property
    def share(self) -> float:
        """The translated share (1 for an empty catalog)."""
        return self.translated / self.total if self.total else 1.0

    def line(self) -> str:
        return (f"{self.catalog}: {self.translated}/{self.total} translated "
                f"({100 * self.share:.1f} %), {self.fuzzy} fuzzy, {self.untranslated} untranslated")


def _messages(catalog):
    return [message for message in catalog if message.id and not message.pluralizable]


def statistics(path: Path) -> Statistics:
    """Count one catalog's messages."""
    messages = _messages(read_catalog(path))
    fuzzy = sum(1 for message in messages if message.fuzzy)
    untranslated = sum(1 for message in messages if not message.fuzzy and not message.string)
    return Statistics(_name(path), len(messages) - fuzzy - untranslated, fuzzy, untranslated)


def _name(path: Path) -> str:
    path = Path(path)
    try:
        return str(path.relative_to(catalog_folder()))
    except ValueError:
        return str(path)


def catalog_folder(language: str = LANGUAGE, locale: Path = LOCALE) -> Path:
    return locale / language / "LC_MESSAGES"


def catalogs(language: str = LANGUAGE, locale: Path = LOCALE) -> list[Path]:
    """Every page's catalog of one language, sorted."""
    return sorted(catalog_folder(language, locale).rglob("*.po"))


def problems(path: Path) -> list[str]:
    """Every reason a catalog is not ready: fuzzy and untranslated messages (named by their
    first words) and translations that lost shared markup."""
    found = []
    for message in _messages(read_catalog(path)):
        start = message.id.replace("\n", " ")[:60]
        if message.fuzzy:
            found.append(f"fuzzy (its English changed): {start!r}")
        elif not message.string:
            found.append(f"untranslated: {start!r}")
        else:
            found += [f"{problem}: {start!r}" for problem in
                      markup_problems(message.id, message.string)]
    return [f"{_name(path)}: {problem}" for problem in found]


def fill_markup_only(path: Path) -> int:
    """Translate, as themselves, the untranslated messages that are markup alone
    (:func:`needs_no_translation`); returns how many. Other messages are left alone."""
    from babel.messages.pofile import write_po

    catalog, filled = read_catalog(path), 0
    for message in _messages(catalog):
        if not message.string and not message.fuzzy and needs_no_translation(message.id):
            message.string, filled = message.id, filled + 1
    if filled:
        with open(path, "wb") as file:
            write_po(file, catalog, width=0)
    return filled


def extract(jupyter_book: Path, output: Path = GETTEXT_OUTPUT, environment=None) -> int:
    """Extract every page's messages into ``output/_build/gettext/`` (one .pot per page);
    returns the build's exit status. The notebooks are executed (their cached outputs reused),
    since the text a cell displays is part of its page."""
    command = [str(jupyter_book), "build", str(ROOT), "--path-output", str(output),
               "--builder", "custom", "--custom-builder", "gettext", "-W", "-n", "--keep-going"]
    return subprocess.run(command, cwd=ROOT, env=environment).returncode


def merge(sphinx_intl: Path, templates: Path = TEMPLATES, language: str = LANGUAGE,
          locale: Path = LOCALE) -> int:
    """Merge the extracted messages into the catalogs (``sphinx-intl update``): new messages
    untranslated, changed ones fuzzy, vanished ones dropped. Returns the exit status."""
    command = [str(sphinx_intl), "update", "--pot-dir", str(templates), "--language", language,
               "--locale-dir", str(locale), "--line-width", "-1"]
    status = subprocess.run(command, cwd=ROOT, stdout=subprocess.DEVNULL).returncode
    if status == 0:
        for path in catalogs(language, locale):
            _drop_obsolete(path)
            fill_markup_only(path)
    return status


def _drop_obsolete(path: Path) -> None:
    """sphinx-intl keeps a vanished message as an obsolete ``#~`` entry; the catalogs are in
    git, so its history keeps old translations, and the catalog only the live ones."""
    from babel.messages.pofile import write_po

    catalog = read_catalog(path)
    if catalog.obsolete:
        catalog.obsolete.clear()
        with open(path, "wb") as file:
            write_po(file, catalog, width=0)


def update() -> int:
    """Extract the English pages' messages and merge them into the catalogs (what
    ``python3 -m lib.tasks translations`` runs); the exit status."""
    import os

    from lib.tasks import forget_stale_outputs

    tools = Path(sys.executable).parent
    # a cell's output is part of its page's messages, and it comes from lib/ too: the outputs
    # cached before lib/ changed are dropped, as for the HTML book
    if forget_stale_outputs(GETTEXT_OUTPUT / "_build"):
        print("lib/ changed since the last extraction: every notebook runs again.", flush=True)
    # the messages are the English pages': their notebooks run in English
    status = extract(tools / "jupyter-book", environment={**os.environ, "BOOK_LANGUAGE": "en"})
    return status if status != 0 else merge(tools / "sphinx-intl")


def main(argv: list[str]) -> int:
    if "--update" in argv:
        status = update()
        if status != 0:
            return status
        argv = [arg for arg in argv if arg != "--update"]
    check = "--check" in argv
    paths = [Path(arg) for arg in argv if arg != "--check"] or catalogs()
    failures, translated, total = [], 0, 0
    for path in paths:
        counted = statistics(path)
        translated, total = translated + counted.translated, total + counted.total
        print(counted.line())
        failures += problems(path)
    print(f"all: {translated}/{total} translated ({100 * translated / max(total, 1):.1f} %)")
    if check and failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
