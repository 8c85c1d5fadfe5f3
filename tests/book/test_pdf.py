"""lib.book.pdf without TeX: the missing-TeX message, the hand-out's generated toc and config,
the paths and the build command, and that _config.yml, .ci/run and README agree with it.

Building the PDFs (minutes) is tests/test_pdf.py's: the planted mistakes of
tests/mutants/book/pdf.py run this file, which must stay fast.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys

import yaml

from lib.book import pdf
from tests.conftest import ROOT


def book_config() -> dict:
    return yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))


def test_missing_tools_are_those_not_on_path():
    on_path = {"xelatex", "latexmk", "make"}
    found = pdf.missing_tools(lambda tool: f"/usr/bin/{tool}" if tool in on_path else None)
    assert found == ["xindy"]
    assert pdf.missing_tools(lambda tool: f"/usr/bin/{tool}") == []
    assert pdf.missing_tools(lambda tool: None) == list(pdf.TOOLS)


def test_missing_tex_message_is_one_line_naming_the_tools_and_every_package():
    message = pdf.missing_tex_message(["xelatex", "latexmk"])
    assert "\n" not in message
    assert "xelatex, latexmk" in message and "apt-get install" in message
    for package in pdf.DEBIAN_PACKAGES:
        assert re.search(rf"(?<![\w-]){re.escape(package)}(?![\w-])", message), package


def test_the_packages_provide_every_tool_and_the_fonts_of_the_config():
    packages = set(pdf.DEBIAN_PACKAGES)
    # xelatex, latexmk, xindy, make and the readers of the tests
    assert {"texlive-xetex", "latexmk", "xindy", "make", "poppler-utils"} <= packages
    preamble = book_config()["sphinx"]["config"]["latex_elements"]
    assert "Noto Serif CJK SC" in preamble["preamble"] and "fonts-noto-cjk" in packages
    # xeCJK needs ctexhook.sty, which Debian packs in texlive-lang-chinese
    assert "xeCJK" in preamble["preamble"] and "texlive-lang-chinese" in packages
    assert "Latin Modern Math" not in preamble["fontpkg"] and "fonts-lmodern" in packages
    assert "DejaVu Sans" in preamble["fontpkg"] and "fonts-dejavu-core" in packages
    assert "FreeSerif" in preamble["fontpkg"] and "fonts-freefont-otf" in packages
    assert "texlive-fonts-extra" not in packages  # 1.4 GB: book/_latex/bbm.sty stands in


def test_without_tex_the_command_fails_with_one_line_and_no_traceback(tmp_path):
    # a PATH with python alone: no TeX, no make
    (tmp_path / "python").symlink_to(sys.executable)
    result = subprocess.run([sys.executable, "-m", "lib.book.pdf", "homework"], cwd=ROOT,
                            capture_output=True, text=True, timeout=120,
                            env={**os.environ, "PATH": str(tmp_path)})
    assert result.returncode == 1
    assert result.stderr.strip() == pdf.missing_tex_message(list(pdf.TOOLS))
    assert "Traceback" not in result.stderr + result.stdout


def test_paths_are_under_the_build_folder(tmp_path):
    assert pdf.pdf_path("book") == ROOT / "_build" / "pdf" / "book.pdf"
    assert pdf.pdf_path("homework", tmp_path) == tmp_path / "pdf" / "homework.pdf"
    work = pdf.work_folder("book", tmp_path)
    assert work == tmp_path / "latex-work" / "book"
    assert pdf.latex_folder(work) == work / "_build" / "latex"
    assert pdf.work_folder("book") != pdf.work_folder("homework")


def test_the_sphinx_build_is_latex_and_strict(tmp_path):
    command = pdf.sphinx_command("jupyter-book", tmp_path)
    assert command[:3] == ["jupyter-book", "build", "."]
    assert command[command.index("--builder") + 1] == "latex"
    assert command[command.index("--path-output") + 1] == str(tmp_path)
    assert {"-W", "-n", "--keep-going"} <= set(command)
    assert "--toc" not in command and "--config" not in command
    handout = pdf.sphinx_command("jupyter-book", tmp_path, tmp_path / "t.yml", tmp_path / "c.yml")
    assert handout[handout.index("--toc") + 1] == str(tmp_path / "t.yml")
    assert handout[handout.index("--config") + 1] == str(tmp_path / "c.yml")


def test_handout_toc_is_the_statement_alone():
    toc = yaml.safe_load(pdf.handout_toc())
    assert toc == {"format": "jb-book", "root": "book/statement"}
    assert (ROOT / f"{toc['root']}.ipynb").is_file()
    # the statement is a chapter of the book's toc too
    assert "book/statement" in (ROOT / "_toc.yml").read_text()


def test_handout_config_is_an_article_without_code():
    config = book_config()
    before = yaml.safe_dump(config)
    handout = pdf.handout_config(config)
    assert yaml.safe_dump(config) == before  # the book's own config is left alone
    assert handout["title"] == pdf.HANDOUT_TITLE
    assert handout["latex"]["use_jupyterbook_latex"] is False
    assert handout["latex"]["latex_engine"] == "xelatex"
    assert handout["latex"]["latex_documents"] == {"targetname": "homework.tex",
                                                   "theme": "howto"}
    sphinx = handout["sphinx"]["config"]
    assert sphinx["nb_remove_code_source"] is True
    assert sphinx["numfig_secnum_depth"] == 0
    assert sphinx["latex_elements"]["tableofcontents"] == ""
    assert "xeCJK" in sphinx["latex_elements"]["preamble"]  # the book's preamble kept
    assert {"ref.doc", "myst.xref_missing"} <= set(sphinx["suppress_warnings"])
    assert handout["sphinx"]["extra_extensions"] == config["sphinx"]["extra_extensions"]


def test_handout_files_are_written_into_the_work_folder(tmp_path):
    toc, config = pdf.write_handout_files(ROOT, tmp_path)
    assert toc.parent == config.parent == pdf.work_folder("homework", tmp_path)
    assert yaml.safe_load(toc.read_text()) == yaml.safe_load(pdf.handout_toc())
    assert yaml.safe_load(config.read_text()) == pdf.handout_config(book_config())


def test_the_book_config_builds_latex_with_xelatex_and_cjk_fonts():
    config = book_config()
    assert config["latex"]["latex_engine"] == "xelatex"
    assert config["latex"]["latex_documents"]["targetname"] == "book.tex"
    sphinx = config["sphinx"]["config"]
    assert "\\usepackage{xeCJK}" in sphinx["latex_elements"]["preamble"]
    for name in sphinx["latex_additional_files"]:
        assert (ROOT / name).is_file(), name
    assert "\\ProvidesPackage{bbm}" in (ROOT / "book/_latex/bbm.sty").read_text()


def test_ci_installs_the_packages_and_requires_tex():
    script = (ROOT / ".ci" / "run").read_text()
    for package in pdf.DEBIAN_PACKAGES:
        assert re.search(rf"(?<![\w-]){re.escape(package)}(?![\w-])", script), package
    assert "BOOK_REQUIRE_TEX=1" in script


def test_readme_names_the_command_the_outputs_and_the_packages():
    readme = (ROOT / "README.md").read_text()
    assert "python3 -m lib.tasks pdf" in readme
    assert "_build/pdf/book.pdf" in readme and "_build/pdf/homework.pdf" in readme
    for package in pdf.DEBIAN_PACKAGES:
        assert package in readme, package


def test_the_pdf_command_is_listed():
    from lib import tasks

    assert tasks.COMMANDS["pdf"] is tasks.pdf
    assert "python3 -m lib.tasks pdf" in tasks.__doc__


def test_the_command_alone_builds_both_and_a_name_picks_one(monkeypatch):
    """README's `python3 -m lib.tasks pdf` (no name) and `pdf book`; an unknown name is
    refused naming the choices (argparse's choices= would refuse the empty default too)."""
    built = []
    monkeypatch.setattr(pdf, "missing_tools", lambda: [])
    monkeypatch.setattr(pdf, "build_all", lambda jupyter_book, names: built.append(names))
    assert pdf.main([]) == 0 and pdf.main(["book"]) == 0
    assert built == [("book", "homework"), ("book",)]


def test_an_unknown_pdf_is_refused_naming_the_choices(capsys):
    import pytest

    with pytest.raises(SystemExit) as stop:
        pdf.main(["handout"])
    assert stop.value.code == 2
    assert "invalid choice: 'handout' (choose from 'book', 'homework')" in capsys.readouterr().err
