"""The book's two editions, English and Chinese (中文版), built from the same sources.

The Chinese edition is the English pages with the gettext catalogs of
:mod:`lib.book.translations` applied (Sphinx's ``language``), its notebooks run with
``BOOK_LANGUAGE=zh_CN`` (so that the checker's feedback is in Chinese,
:mod:`lib.grading.language`), and its own output folder. Math, code and figures are shared: the
catalogs translate the prose around them.

=========  ======================  ==========================================================
edition    output                  command
=========  ======================  ==========================================================
``en``     ``_build/html/``        ``python3 -m lib.tasks book``
``zh_CN``  ``_build/html-zh_CN/``  ``python3 -m lib.tasks book --language zh_CN``
=========  ======================  ==========================================================

The two output folders sit side by side, and every page of each has a banner at its top with a
relative link to the same page of the other edition (:func:`switch_link`; the Sphinx extension
of this module, listed in ``_config.yml``, writes it on ``html-page-context``). The GitHub
Pages workflow publishes both folders, side by side, in one site.

>>> output_folder("zh_CN").relative_to(ROOT).as_posix()
'_build/html-zh_CN'
>>> print(switch_link("book/approach1.html", "en"))
<a href="../../html-zh_CN/book/approach1.html" hreflang="zh-CN" lang="zh-CN">中文版 \
(Chinese edition)</a>
>>> switch_link("index.html", "zh_CN")
'<a href="../html/index.html" hreflang="en" lang="en">English edition (英文版)</a>'
"""

from __future__ import annotations

import html
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from lib.tasks import ROOT

#: The environment variable that names an edition's language: set for the Chinese edition's
#: build (its notebooks' kernels inherit it), read by the checker's feedback.
LANGUAGE_VARIABLE = "BOOK_LANGUAGE"


@dataclass(frozen=True)
class Edition:
    """One edition: its Sphinx language, its output folder under ``_build/``, the page title,
    the words of the link that leads to it, and the words _config.yml gives the theme (a
    translated edition's own: they are not in any page's catalog)."""

    language: str
    folder: str
    title: str
    link_text: str
    html_language: str
    footer: str = ""
    code_prompts: tuple[str, str] = ("", "")


EDITIONS = {
    "en": Edition("en", "html", "Planar Multibody Dynamics, One Homework Three Ways",
                  "English edition (英文版)", "en"),
    "zh_CN": Edition("zh_CN", "html-zh_CN", "平面多体动力学：一份作业，三种解法",
                     "中文版 (Chinese edition)", "zh-CN",
                     footer="本书中的每一个方程都由 <code>lib/</code> 中的代码计算，"
                            "并由它的测试检查。",
                     code_prompts=("显示代码单元", "隐藏代码单元")),
}
DEFAULT = "en"


class EditionError(ValueError):
    """An unknown edition: the message names the setting and the editions there are."""


def edition(language: str | None, setting: str = "--language") -> Edition:
    """The edition of ``language`` (None: the English one)."""
    if language is None or language == "":
        return EDITIONS[DEFAULT]
    if language not in EDITIONS:
        raise EditionError(f"{setting} must be one of {', '.join(EDITIONS)}, not {language!r}")
    return EDITIONS[language]


def other(language: str) -> Edition:
    """The edition a page's banner links to."""
    return next(e for name, e in EDITIONS.items() if name != edition(language).language)


def output_folder(language: str | None = None, root: Path = ROOT) -> Path:
    """Where an edition's HTML goes."""
    return root / "_build" / edition(language).folder


def work_folder(language: str, root: Path = ROOT) -> Path:
    """Jupyter Book's output path of a translated edition's build (its doctrees and notebook
    cache: outputs differ by language, so they are not the English build's)."""
    return root / "_build" / f"edition-{edition(language).language}"


def config_file(language: str, root: Path = ROOT, path: Path | None = None) -> Path:
    """The translated edition's ``_config.yml``: the book's, with its language, title and the
    theme's words; written to ``path`` (default: in the edition's work folder)."""
    import yaml

    chosen = edition(language)
    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    config["title"] = chosen.title
    sphinx = config.setdefault("sphinx", {}).setdefault("config", {})
    sphinx["language"] = chosen.language
    if chosen.footer:
        config.setdefault("html", {})["extra_footer"] = chosen.footer
    if any(chosen.code_prompts):  # myst-nb's button of a folded cell
        sphinx["nb_code_prompt_show"], sphinx["nb_code_prompt_hide"] = chosen.code_prompts
    path = path or work_folder(language, root) / "_config.yml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# written by lib.book.editions.config_file from _config.yml: do not edit\n"
                    + yaml.safe_dump(config, allow_unicode=True, sort_keys=False),
                    encoding="utf-8")
    return path


def build_command(language: str, work: Path, root: Path = ROOT) -> list[str]:
    """jupyter-book's arguments for a translated edition: its config, its own output path
    (warnings are errors, as for the English book)."""
    return ["build", str(root), "--config", str(config_file(language, root, work / "_config.yml")),
            "--path-output", str(work), "-W", "-n", "--keep-going"]


def publish(work: Path, output: Path) -> Path:
    """Put a translated edition's HTML (``work/_build/html``, where Jupyter Book writes it) at
    its place beside the English one, where the pages' edition links expect it."""
    import shutil

    shutil.rmtree(output, ignore_errors=True)
    shutil.copytree(work / "_build" / "html", output)
    return output


#: What a published site holds: both editions' folders side by side, as under _build/.
SITE = ROOT / "_build" / "site"
_REDIRECT = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<meta http-equiv="Refresh" content="0; url=html/index.html"></head>
<body><p><a href="html/index.html">{title}</a> ·
<a href="html-zh_CN/index.html" lang="zh-CN">{zh}</a></p></body></html>
"""


def build_instruction(language: str) -> str:
    """README's command that builds an edition."""
    chosen = edition(language)
    option = "" if chosen.language == DEFAULT else f" --language {chosen.language}"
    return f"python3 -m lib.tasks book{option}"


def assemble_site(build: Path = ROOT / "_build", site: Path = SITE) -> Path:
    """One folder to publish (GitHub Pages): both editions as built, side by side so that their
    links between pages hold, and an index page that forwards to the English edition. Both
    editions must have been built; a missing one is named with its command."""
    import shutil

    missing = [f"{name} (`{build_instruction(name)}`)" for name, chosen in EDITIONS.items()
               if not (build / chosen.folder / "index.html").is_file()]
    if missing:
        raise EditionError(f"build the editions first: {', '.join(missing)}")
    shutil.rmtree(site, ignore_errors=True)
    site.mkdir(parents=True)
    for chosen in EDITIONS.values():
        shutil.copytree(build / chosen.folder, site / chosen.folder)
    (site / "index.html").write_text(_REDIRECT.format(
        title=html.escape(EDITIONS[DEFAULT].title), zh=html.escape(EDITIONS["zh_CN"].title)),
        encoding="utf-8")
    (site / ".nojekyll").write_text("")  # GitHub Pages: serve _static/ and _sources/ as they are
    return site


def language_of(environ: Mapping[str, str] | None = None) -> str:
    """The edition language in the environment (``BOOK_LANGUAGE``), English when unset."""
    value = (os.environ if environ is None else environ).get(LANGUAGE_VARIABLE)
    return edition(value, LANGUAGE_VARIABLE).language


def switch_link(target_uri: str, language: str) -> str:
    """The banner's link from a page (its URI under the output folder) of the ``language``
    edition to the same page of the other edition: relative, so it works from any host and
    from the files themselves."""
    to = other(language)
    up = "../" * (target_uri.count("/") + 1)  # to _build/, where both folders sit
    href = html.escape(f"{up}{to.folder}/{target_uri}")
    return (f'<a href="{href}" hreflang="{to.html_language}" lang="{to.html_language}">'
            f"{html.escape(to.link_text)}</a>")


def _banner(app, pagename, templatename, context, doctree) -> None:
    """``html-page-context``: the link to the other edition, in pydata-sphinx-theme's
    announcement banner (on every page, the search and index pages included)."""
    uri = app.builder.get_target_uri(pagename)
    context["theme_announcement"] = switch_link(uri, app.config.language or DEFAULT)


# --- the table of contents' captions ---------------------------------------------------------
def _translate_captions(app, doctree) -> None:
    """``doctree-read``, after sphinx-external-toc has put the _toc.yml's toctrees into the root
    page (its own ``doctree-read``): their captions ("Exercise 1: ...") come after Sphinx's
    Locale transform, so they are translated here, from the root page's catalog (where the
    gettext builder put them)."""
    from sphinx import addnodes
    from sphinx.locale import init as init_locale
    from sphinx.util.i18n import docname_to_domain

    config = app.config
    if (config.language or DEFAULT) == DEFAULT:
        return
    toctrees = [node for node in doctree.findall(addnodes.toctree) if node.get("caption")]
    if not toctrees:
        return
    folders = [str(Path(app.srcdir) / folder) for folder in config.locale_dirs]
    domain = docname_to_domain(app.env.docname, config.gettext_compact)
    catalog, found = init_locale(folders, config.language, domain)
    if not found:
        return
    for node in toctrees:
        translated = catalog.gettext(node["caption"])
        node["caption"] = node["rawcaption"] = translated


# --- translated notebooks' glued values ------------------------------------------------------
# Sphinx's Locale transform parses each translated message as a document of its own, after
# myst-nb has dropped the page's notebook renderer (which holds the glue data): a
# {glue:text}`key` in a translation would find nothing ("No key ... found in glue data for this
# document"). Every key of a translation is also in the page's English, which is parsed first:
# the lookup remembers the page's renderer for the rest of the page's reading (Sphinx's
# per-document temp_data), and a translated message's lookup uses it.
_RENDERER = "book_nb_renderer"


def glue_data_of_the_page(retrieve):
    """myst-nb's ``retrieve_glue_data``, reading a translated message's glue from its page."""

    def retrieve_glue_data(document, key):
        env = getattr(document.settings, "env", None)
        page = getattr(env, "temp_data", None)
        if "nb_renderer" in document:
            if page is not None:
                page[_RENDERER] = document["nb_renderer"]
            return retrieve(document, key)
        if page is None or _RENDERER not in page:
            return retrieve(document, key)
        document["nb_renderer"] = page[_RENDERER]
        try:
            return retrieve(document, key)
        finally:
            del document["nb_renderer"]

    retrieve_glue_data.original = retrieve
    return retrieve_glue_data


def _patch_glue() -> None:
    from myst_nb.ext.glue import directives, roles

    for module in (roles, directives):
        if not hasattr(module.retrieve_glue_data, "original"):
            module.retrieve_glue_data = glue_data_of_the_page(module.retrieve_glue_data)


def build(language: str, environ: Mapping[str, str] | None = None) -> int:
    """Build a translated edition (``python3 -m lib.tasks book --language LANGUAGE`` runs this
    in the venv): its notebooks rerun when lib/ changed, as the English book's; the exit
    status."""
    import subprocess

    from lib.tasks import forget_stale_outputs

    chosen = edition(language)
    work = work_folder(chosen.language)
    if forget_stale_outputs(work / "_build"):
        print("lib/ changed since the last build: every notebook runs again.", flush=True)
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    environment = {**(os.environ if environ is None else environ),
                   LANGUAGE_VARIABLE: chosen.language}
    status = subprocess.run([str(jupyter_book), *build_command(chosen.language, work)],
                            cwd=ROOT, env=environment).returncode
    if status == 0:
        output = publish(work, output_folder(chosen.language))
        print(f"\nThe book is at {output / 'index.html'}")
    return status


USAGE = """usage: python -m lib.book.editions build zh_CN  (the Chinese edition: _build/html-zh_CN/)
       python -m lib.book.editions site        (both editions into _build/site/)"""


def main(argv: list[str]) -> int:
    """``build LANGUAGE`` (:func:`build`) or ``site`` (:func:`assemble_site`)."""
    if len(argv) == 2 and argv[0] == "build" and argv[1] in EDITIONS and argv[1] != DEFAULT:
        return build(argv[1])
    if argv != ["site"]:
        print(USAGE, file=sys.stderr)
        return 2
    try:
        print(f"both editions are in {assemble_site()}")
    except EditionError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    return 0


def setup(app) -> dict:
    app.connect("html-page-context", _banner)
    app.connect("doctree-read", _translate_captions, priority=400)
    _patch_glue()
    return {"parallel_read_safe": True, "parallel_write_safe": True}


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
