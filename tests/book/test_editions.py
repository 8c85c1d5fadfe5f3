"""The book's two editions (lib.book.editions): which there are, the Chinese edition's
configuration, the link between them, and the fixes its build needs. The Chinese book itself
is built and checked in tests/test_book_zh.py."""

from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from lib import tasks
from lib.book import editions
from lib.tasks import ROOT


# --- which editions -------------------------------------------------------------------------------
def test_the_editions_and_their_folders():
    assert list(editions.EDITIONS) == ["en", "zh_CN"]
    assert editions.edition(None).language == editions.edition("").language == "en"
    assert editions.output_folder() == ROOT / "_build" / "html"
    assert editions.output_folder("zh_CN") == ROOT / "_build" / "html-zh_CN"
    assert editions.other("en").language == "zh_CN" and editions.other("zh_CN").language == "en"


@pytest.mark.parametrize("value", ["fr", "zh", "zh-CN", "ZH_CN", "en_US"])
def test_an_unknown_edition_is_refused_naming_the_setting_and_the_editions(value):
    with pytest.raises(editions.EditionError) as error:
        editions.edition(value)
    assert str(error.value) == f"--language must be one of en, zh_CN, not {value!r}"
    with pytest.raises(editions.EditionError, match="BOOK_LANGUAGE must be one of en, zh_CN"):
        editions.language_of({"BOOK_LANGUAGE": value})


def test_the_language_of_the_environment():
    assert editions.language_of({}) == "en"
    assert editions.language_of({"BOOK_LANGUAGE": "zh_CN"}) == "zh_CN"


# --- python3 -m lib.tasks book --language ---------------------------------------------------------
def test_the_language_option_sets_the_kernels_language():
    options, environment = tasks.book_environment(["--language", "zh_CN"], {"PATH": "/bin"})
    assert options.language == "zh_CN" and environment["BOOK_LANGUAGE"] == "zh_CN"
    # an English build is English whatever the caller's environment says
    assert tasks.book_environment([], {"BOOK_LANGUAGE": "zh_CN"})[1]["BOOK_LANGUAGE"] == "en"


def test_an_unknown_language_fails_before_anything_is_installed_or_built(capsys, monkeypatch):
    monkeypatch.setattr(tasks, "setup", pytest.fail)
    with pytest.raises(SystemExit) as stop:
        tasks.main(["book", "--language", "fr"])
    assert stop.value.code == 2
    assert "argument --language: invalid choice: 'fr' (choose from en, zh_CN)" in \
        capsys.readouterr().err.replace("'en', 'zh_CN'", "en, zh_CN")


def test_the_chinese_build_has_its_own_config_and_output_path(tmp_path):
    command = editions.build_command("zh_CN", tmp_path)
    assert command[:2] == ["build", str(ROOT)]
    assert command[command.index("--path-output") + 1] == str(tmp_path)
    assert command[-3:] == ["-W", "-n", "--keep-going"]  # warnings are errors, as in English
    written = yaml.safe_load(Path(command[command.index("--config") + 1]).read_text())
    book = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert written["sphinx"]["config"]["language"] == "zh_CN"
    assert written["title"] == editions.EDITIONS["zh_CN"].title
    assert "中" in written["html"]["extra_footer"] or "代码" in written["html"]["extra_footer"]
    assert written["sphinx"]["config"]["nb_code_prompt_show"] == "显示代码单元"
    # everything else is the English book's
    for key in ("execute", "parse", "bibtex_bibfiles", "exclude_patterns", "repository"):
        assert written[key] == book[key]
    assert written["sphinx"]["extra_extensions"] == book["sphinx"]["extra_extensions"]
    changed = {"language", "nb_code_prompt_show", "nb_code_prompt_hide"}
    assert {k: v for k, v in written["sphinx"]["config"].items() if k not in changed} == \
        {k: v for k, v in book["sphinx"]["config"].items() if k not in changed}


def test_publishing_puts_the_edition_beside_the_english_one(tmp_path):
    work = tmp_path / "edition-zh_CN"
    (work / "_build" / "html" / "book").mkdir(parents=True)
    (work / "_build" / "html" / "book" / "a.html").write_text("new")
    output = tmp_path / "_build" / "html-zh_CN"
    (output / "old").mkdir(parents=True)
    editions.publish(work, output)
    assert (output / "book" / "a.html").read_text() == "new" and not (output / "old").exists()


# --- the link between the editions ----------------------------------------------------------------
def _href(link: str) -> str:
    return link.split('href="', 1)[1].split('"', 1)[0]


@pytest.mark.parametrize("uri", ["index.html", "book/approach1.html",
                                 "book/assignments/homework.html", "search.html"])
@pytest.mark.parametrize("language", ["en", "zh_CN"])
def test_each_page_links_to_the_same_page_of_the_other_edition(tmp_path, uri, language):
    here = tmp_path / "_build" / editions.edition(language).folder / uri
    there = tmp_path / "_build" / editions.other(language).folder / uri
    for page in (here, there):
        page.parent.mkdir(parents=True, exist_ok=True)
        page.write_text("page")
    link = editions.switch_link(uri, language)
    assert (here.parent / _href(link)).resolve() == there.resolve()
    assert not _href(link).startswith(("/", "http"))  # relative: any host, and file://
    words = editions.other(language).link_text
    assert f">{words}</a>" in link
    assert f'hreflang="{editions.other(language).html_language}"' in link


def test_the_banner_is_set_on_every_page_the_builder_writes():
    app = SimpleNamespace(builder=SimpleNamespace(get_target_uri=lambda name: f"{name}.html"),
                          config=SimpleNamespace(language="zh_CN"))
    context = {}
    editions._banner(app, "book/statement", "page.html", context, None)
    assert context["theme_announcement"] == editions.switch_link("book/statement.html", "zh_CN")
    assert "../../html/book/statement.html" in context["theme_announcement"]


# --- the Chinese build's fixes --------------------------------------------------------------------
class Document(dict):
    """Just what myst-nb's glue lookup reads of a docutils document."""

    def __init__(self, temp_data, renderer=None):
        super().__init__()
        self.settings = SimpleNamespace(env=SimpleNamespace(temp_data=temp_data))
        if renderer is not None:
            self["nb_renderer"] = renderer


def test_a_translated_message_reads_the_glue_of_its_page():
    seen = []

    def retrieve(document, key):
        if "nb_renderer" not in document:
            raise LookupError(key)
        seen.append((document["nb_renderer"], key))
        return key

    lookup = editions.glue_data_of_the_page(retrieve)
    page_data = {}
    assert lookup(Document(page_data, renderer="page's renderer"), "a") == "a"  # the English
    translated = Document(page_data)  # Sphinx's Locale parses the translation alone
    assert lookup(translated, "a") == "a"
    assert seen[-1] == ("page's renderer", "a") and "nb_renderer" not in translated
    with pytest.raises(LookupError):  # another page: nothing remembered
        lookup(Document({}), "a")


def test_the_glue_lookup_is_patched_once():
    from myst_nb.ext.glue import directives, roles

    editions._patch_glue()
    editions._patch_glue()
    for module in (roles, directives):
        original = module.retrieve_glue_data.original
        assert not hasattr(original, "original")


# --- the published site ------------------------------------------------------------------------
def test_the_site_holds_both_editions_side_by_side(tmp_path):
    build = tmp_path / "_build"
    for folder in ("html", "html-zh_CN"):
        (build / folder / "book").mkdir(parents=True)
        (build / folder / "index.html").write_text(folder)
        (build / folder / "book" / "a.html").write_text(folder)
    site = editions.assemble_site(build, tmp_path / "site")
    assert (site / "html" / "book" / "a.html").read_text() == "html"
    assert (site / "html-zh_CN" / "book" / "a.html").read_text() == "html-zh_CN"
    index = (site / "index.html").read_text()
    assert 'url=html/index.html' in index and 'href="html-zh_CN/index.html"' in index
    assert (site / ".nojekyll").exists()
    # the edition links of a page hold in the site as under _build/
    link = editions.switch_link("book/a.html", "en")
    assert (site / "html" / "book" / _href(link)).resolve() == \
        (site / "html-zh_CN" / "book" / "a.html").resolve()


def test_a_site_without_both_editions_names_the_missing_one(tmp_path):
    (tmp_path / "_build" / "html").mkdir(parents=True)
    (tmp_path / "_build" / "html" / "index.html").write_text("en")
    with pytest.raises(editions.EditionError) as error:
        editions.assemble_site(tmp_path / "_build", tmp_path / "site")
    assert str(error.value) == ("build the editions first: zh_CN "
                                "(`python3 -m lib.tasks book --language zh_CN`)")


def test_the_chinese_book_is_built_in_the_venv(monkeypatch):
    """`python3 -m lib.tasks book --language zh_CN` runs under any python3, which may lack the
    yaml the edition's config is written with: the build itself runs in .venv/."""
    ran = []
    monkeypatch.setattr(tasks, "setup", lambda: None)
    monkeypatch.setattr(tasks, "vendor", lambda: None)
    monkeypatch.setattr(tasks, "_run", lambda command, **options: ran.append(
        (command, options["env"]["BOOK_LANGUAGE"])) or 0)
    assert tasks.main(["book", "--language", "zh_CN"]) == 0
    assert ran == [([tasks._bin("python"), "-m", "lib.book.editions", "build", "zh_CN"],
                    "zh_CN")]


@pytest.mark.parametrize("argv", [[], ["build"], ["build", "en"], ["build", "fr"], ["sites"]])
def test_the_command_line_names_its_commands(argv, capsys):
    assert editions.main(argv) == 2
    assert "python -m lib.book.editions build zh_CN" in capsys.readouterr().err
