"""The book as one PDF, and the homework alone as a printable hand-out (``python3 -m lib.tasks
pdf``), both of the English edition.

============  ==========================  ===============================================
PDF           what is in it               its table of contents
============  ==========================  ===============================================
``book``      every page of ``_toc.yml``  ``_toc.yml``; parts, numbered chapters,
                                          equations (2.5) and figures, the glossary
``homework``  ``book/statement.ipynb``    a generated one-page toc (:func:`handout_toc`):
                                          the statement, its two figures and point weights
============  ==========================  ===============================================

The hand-out is the statement alone: the assignment notebook (``book/assignments/
homework.ipynb``) is for answering in Jupyter, its check cells run the checker, and is not for
paper. Each PDF is built in two steps: Jupyter Book's ``latex`` builder writes the LaTeX (every
notebook executed, warnings are errors, as in the HTML build), then Sphinx's own Makefile runs
latexmk with XeLaTeX and xindy (the index) in the folder it wrote. All the working output is
under ``_build/latex-work/<name>/`` (:func:`work_folder`); the PDFs are copied to
``_build/pdf/`` (:func:`pdf_path`). The TeX comes from Debian's packages
(:data:`DEBIAN_PACKAGES`); where a tool is missing the build stops at once with one line:

>>> print(missing_tex_message(["xelatex", "xindy"]))  # doctest: +ELLIPSIS
TeX is missing (no xelatex, xindy on PATH): as root, apt-get install texlive-xetex ... poppler-utils
>>> pdf_path("homework").relative_to(ROOT).as_posix()
'_build/pdf/homework.pdf'
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from lib.tasks import ROOT

BUILD = ROOT / "_build"

__all__ = ["BUILD", "DEBIAN_PACKAGES", "HANDOUT_PAGE", "HANDOUT_TITLE", "LATEXOPTS", "TOOLS",
           "build_all", "build_one", "handout_config", "handout_toc", "latex_folder", "main",
           "missing_tex_message", "missing_tools", "pdf_path", "sphinx_command", "work_folder",
           "write_handout_files"]

#: The Debian packages the PDFs need (``.ci/run`` installs them as root): XeLaTeX and the LaTeX
#: packages Sphinx and sphinx-jupyterbook-latex load (measured: every file the builds read),
#: xeCJK and the ctexhook.sty it needs (texlive-lang-chinese) for the glossary's Chinese, the
#: fonts (FreeSerif, DejaVu, Latin Modern Math, Noto CJK), latexmk, xindy (the index), make
#: (Sphinx's Makefile) and poppler-utils (the tests read the PDFs with pdfinfo, pdftotext and
#: pdfimages). Not texlive-fonts-extra (1.4 GB): book/_latex/bbm.sty stands in for its bbm.sty.
DEBIAN_PACKAGES = ("texlive-xetex", "texlive-latex-recommended", "texlive-latex-extra",
                   "texlive-fonts-recommended", "texlive-pictures", "texlive-lang-chinese",
                   "fonts-freefont-otf", "fonts-dejavu-core", "fonts-lmodern", "fonts-noto-cjk",
                   "latexmk", "xindy", "make", "poppler-utils")
#: The programs a PDF build runs (each from one of :data:`DEBIAN_PACKAGES`).
TOOLS = ("xelatex", "latexmk", "xindy", "make")
#: The hand-out's one page, and its title page's title.
HANDOUT_PAGE = "book/statement"
HANDOUT_TITLE = "Planar Multibody Dynamics: the homework"
#: What LaTeX runs with: no prompt on an error (there is no one to answer), stop at the first.
LATEXOPTS = "-interaction=nonstopmode -halt-on-error"


# =========================================================================== paths
def work_folder(name: str, build: Path = BUILD) -> Path:
    """Jupyter Book's output path of one PDF's build (its doctrees, notebook cache, LaTeX);
    ``build`` is the repository's _build/ or, for the tests, a temporary folder."""
    return build / "latex-work" / name


def latex_folder(work: Path) -> Path:
    """Where Jupyter Book's latex builder writes the .tex, and latexmk the PDF."""
    return work / "_build" / "latex"


def pdf_path(name: str, build: Path = BUILD) -> Path:
    """Where a finished PDF goes: ``_build/pdf/<name>.pdf``."""
    return build / "pdf" / f"{name}.pdf"


# =========================================================================== TeX
def missing_tools(which=shutil.which) -> list[str]:
    """The programs of :data:`TOOLS` that are not on PATH."""
    return [tool for tool in TOOLS if which(tool) is None]


def missing_tex_message(missing) -> str:
    """One line: which programs are missing, and the Debian packages to install."""
    return (f"TeX is missing (no {', '.join(missing)} on PATH): as root, apt-get install "
            f"{' '.join(DEBIAN_PACKAGES)}")


# =========================================================================== the hand-out
def handout_toc(page: str = HANDOUT_PAGE) -> str:
    """The hand-out's _toc.yml: one page, the root of a jb-book."""
    return ("# written by lib.book.pdf: the homework hand-out, one page\n"
            f"format: jb-book\nroot: {page}\n")


def handout_config(config: dict) -> dict:
    """The hand-out's _config.yml from the book's (parsed): its title; Sphinx's own ``howto``
    document (an article: sections, no parts, no chapters, no table of contents) without
    sphinx-jupyterbook-latex; figures numbered 1, 2; no code, only the cells' outputs; and the
    links to pages it leaves out as plain text."""
    import copy

    handout = copy.deepcopy(config)
    handout["title"] = HANDOUT_TITLE
    handout["latex"] = {**handout.get("latex", {}), "use_jupyterbook_latex": False,
                        "latex_documents": {"targetname": "homework.tex", "theme": "howto"}}
    sphinx = handout.setdefault("sphinx", {}).setdefault("config", {})
    sphinx["nb_remove_code_source"] = True
    sphinx["numfig_secnum_depth"] = 0  # Fig. 1 and Fig. 2, as on the HTML page
    # four pages need no table of contents
    sphinx["latex_elements"] = {**sphinx.get("latex_elements", {}), "tableofcontents": ""}
    # {doc}`notation` and the like: the other pages are not in this build
    sphinx["suppress_warnings"] = [*sphinx.get("suppress_warnings", []), "ref.doc", "ref.ref",
                                   "myst.xref_missing"]
    return handout


def write_handout_files(root: Path = ROOT, build: Path = BUILD) -> tuple[Path, Path]:
    """Write the hand-out's _toc.yml and _config.yml (from root's) into its work folder;
    their paths."""
    import yaml

    work = work_folder("homework", build)
    work.mkdir(parents=True, exist_ok=True)
    toc, config = work / "_toc.yml", work / "_config.yml"
    toc.write_text(handout_toc(), encoding="utf-8")
    book_config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    config.write_text("# written by lib.book.pdf.handout_config from _config.yml: do not edit\n"
                      + yaml.safe_dump(handout_config(book_config), allow_unicode=True,
                                       sort_keys=False), encoding="utf-8")
    return toc, config


# =========================================================================== building
def sphinx_command(jupyter_book, work: Path, toc: Path | None = None,
                   config: Path | None = None) -> list[str]:
    """Jupyter Book's LaTeX build of the book in the repository root, into ``work``; warnings
    are errors, as in the HTML build (``lib.tasks.BUILD_COMMAND``)."""
    command = [str(jupyter_book), "build", ".", "--builder", "latex", "--path-output", str(work),
               "-W", "-n", "--keep-going"]
    if toc is not None:
        command += ["--toc", str(toc)]
    if config is not None:
        command += ["--config", str(config)]
    return command


def _run_logged(command, cwd: Path, log: Path, env: dict) -> int:
    print("+", " ".join(str(c) for c in command), f"  (log: {log})", flush=True)
    with log.open("w", encoding="utf-8") as out:
        return subprocess.call([str(c) for c in command], cwd=cwd, env=env, stdout=out,
                               stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)


def _tail(log: Path, lines: int = 30) -> str:
    return "\n".join(log.read_text(encoding="utf-8", errors="replace").splitlines()[-lines:])


def build_one(name: str, jupyter_book, root: Path = ROOT, build: Path = BUILD,
          toc: Path | None = None, config: Path | None = None) -> Path:
    """Build one PDF (``book`` or ``homework``) into ``_build/pdf/``; its path. A failed step
    stops the program with the end of its log and the log's path."""
    from lib.book.editions import LANGUAGE_VARIABLE
    from lib.tasks import forget_stale_outputs

    work = work_folder(name, build)
    work.mkdir(parents=True, exist_ok=True)
    forget_stale_outputs(work / "_build", root)  # lib/ changed: run the notebooks again
    # the English edition: the notebooks' checker speaks English whatever the shell says
    env = {**os.environ, LANGUAGE_VARIABLE: "en"}
    steps = [(sphinx_command(jupyter_book, work, toc, config), root, work / "sphinx.log", env),
             (["make", "all-pdf"], latex_folder(work), work / "latexmk.log",
              {**env, "LATEXOPTS": LATEXOPTS})]
    for command, cwd, log, environment in steps:
        if _run_logged(command, cwd, log, environment) != 0:
            sys.exit(f"{_tail(log)}\n\nThe {name} PDF failed: see {log}")
    target = pdf_path(name, build)
    target.parent.mkdir(parents=True, exist_ok=True)
    stem = "homework" if name == "homework" else "book"
    shutil.copyfile(latex_folder(work) / f"{stem}.pdf", target)
    return target


def build_all(jupyter_book, root: Path = ROOT, build: Path = BUILD,
              names=("book", "homework")) -> list[Path]:
    """Check that TeX is there, then build the PDFs; their paths."""
    missing = missing_tools()
    if missing:
        sys.exit(missing_tex_message(missing))
    built = []
    for name in names:
        start = time.monotonic()
        toc, config = write_handout_files(root, build) if name == "homework" else (None, None)
        built.append(build_one(name, jupyter_book, root, build, toc, config))
        print(f"{name}: {built[-1]} ({time.monotonic() - start:.0f} s)", flush=True)
    return built


def main(argv=None, python=None) -> int:
    """``python3 -m lib.tasks pdf [book|homework]``: both PDFs, or the one named. ``python`` is
    the interpreter of the project's .venv (lib.tasks runs under any python3): the build runs
    there, after TeX was found here."""
    import argparse

    parser = argparse.ArgumentParser(prog="python3 -m lib.tasks pdf", description=(
        "The book (_build/pdf/book.pdf) and the homework hand-out (_build/pdf/homework.pdf)."))
    # not choices= with nargs="*": argparse refuses the empty default against the choices
    # (Python 3.11), so `pdf` alone would fail; the names are checked here instead
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help="book or homework (default: both)")
    argv = list(sys.argv[1:] if argv is None else argv)
    names = tuple(parser.parse_args(argv).names) or ("book", "homework")
    unknown = [name for name in names if name not in ("book", "homework")]
    if unknown:
        parser.error(f"argument NAME: invalid choice: {unknown[0]!r} (choose from 'book', "
                     "'homework')")
    missing = missing_tools()
    if missing:
        sys.exit(missing_tex_message(missing))
    if python is not None and Path(python).absolute() != Path(sys.executable).absolute():
        return subprocess.call([str(python), "-m", "lib.book.pdf", *argv], cwd=ROOT)
    build_all(Path(sys.executable).parent / "jupyter-book", names=names)
    return 0


if __name__ == "__main__":
    sys.exit(main())
