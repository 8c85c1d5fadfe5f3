"""lib/book/hosting.py: which repository the book's buttons point at, decided from the build's
environment, the theme options that follow (run through sphinx-book-theme's own button code),
the `--repository` option of `python3 -m lib.tasks book`, and _build/vendor/ for a plain
`jupyter-book build .`. Nothing here builds the book (tests/test_book.py does, once)."""

from __future__ import annotations

import subprocess
from pathlib import Path
from types import SimpleNamespace

import pytest

from lib import tasks
from lib.book import hosting
from lib.book.hosting import HostingError, Repository, book_repository, theme_options
from tests.conftest import ROOT

EXAMPLE = "example-owner/planar-multibody-book"
NOTEBOOK_PAGE = "book/fourbar_motion"


# --- the decision --------------------------------------------------------------------------
def test_the_environment_names_the_repository_before_the_remote():
    found = book_repository({"BOOK_REPOSITORY": EXAMPLE},
                            origin="git@github.com:someone-else/fork.git", head="main")
    assert found == Repository(EXAMPLE, "main", "BOOK_REPOSITORY")
    assert found.url == f"https://github.com/{EXAMPLE}"


@pytest.mark.parametrize("remote", [
    "https://github.com/octo-org/course-book",
    "https://github.com/octo-org/course-book.git",
    "https://github.com/octo-org/course-book/",
    "https://x-access-token@github.com/octo-org/course-book.git",
    "git@github.com:octo-org/course-book.git",
    "git@github.com:octo-org/course-book",
    "ssh://git@github.com/octo-org/course-book.git",
])
def test_a_github_remote_names_the_repository(remote):
    found = book_repository({}, origin=remote, head="main")
    assert found == Repository("octo-org/course-book", "main", "git remote origin")


@pytest.mark.parametrize("remote", [
    "https://gitlab.com/octo-org/course-book.git",
    "git@gitlab.com:octo-org/course-book.git",
    "https://github.com.example.org/octo-org/course-book",
    "https://notgithub.com/octo-org/course-book",
    "http://github.com/octo-org/course-book",
    "/srv/git/course-book.git",
    "../course-book",
    "https://github.com/octo-org/course-book/tree/main",
    "https://github.com/octo-org",
    "git@github.com:octo_org/course-book.git",  # no GitHub account has an underscore
    None,
])
def test_any_other_remote_names_none(remote):
    assert book_repository({}, origin=remote, head="main") is None
    assert book_repository({"BOOK_REPOSITORY": ""}, origin=remote, head="main") is None


@pytest.mark.parametrize("slug", ["a/b", "Octo-Org/course.book_2", "x" * 39 + "/n",
                                  "o/" + "n" * 100, "octo-org/.github"])
def test_every_github_form_is_accepted(slug):
    assert book_repository({"BOOK_REPOSITORY": slug}, None, None).slug == slug


@pytest.mark.parametrize("slug", [
    "planar-multibody-book", "octo-org/course-book/extra", "https://github.com/octo-org/b",
    "-octo/book", "octo_org/book", "octo org/book", "octo/bo ok", "octo/..", "octo/.",
    "x" * 40 + "/n", "o/" + "n" * 101, "octo/book\n", "/book", "octo/",
])
def test_a_wrong_repository_is_one_line_that_names_the_variable_and_the_form(slug):
    with pytest.raises(HostingError) as error:
        book_repository({"BOOK_REPOSITORY": slug}, origin="git@github.com:o/n.git", head=None)
    message = str(error.value)
    assert message.startswith("BOOK_REPOSITORY: ") and "OWNER/NAME" in message
    assert repr(slug) in message and "\n" not in message


@pytest.mark.parametrize("environ, head, branch", [
    ({"BOOK_BRANCH": "gh-pages-source"}, "main", "gh-pages-source"),
    ({}, "edition/2026", "edition/2026"),
    ({}, "HEAD", "main"),  # a detached checkout names no branch
    ({}, None, "main"),
    ({"BOOK_BRANCH": ""}, "course", "course"),
])
def test_the_branch_comes_from_the_environment_then_git_then_main(environ, head, branch):
    found = book_repository({**environ, "BOOK_REPOSITORY": EXAMPLE}, None, head)
    assert found.branch == branch
    assert book_repository({"BOOK_REPOSITORY": EXAMPLE}, None, "HEAD",
                           default_branch="trunk").branch == "trunk"


@pytest.mark.parametrize("branch", ["main..x", "-x", "x/", "x y", "x.", "a;b"])
def test_a_wrong_branch_is_one_line_that_names_the_variable(branch):
    with pytest.raises(HostingError, match=r"^BOOK_BRANCH: .* is not a branch name"):
        book_repository({"BOOK_REPOSITORY": EXAMPLE, "BOOK_BRANCH": branch}, None, None)


# --- the theme options -----------------------------------------------------------------------
def test_a_repository_turns_on_its_buttons_and_the_launch_buttons():
    given = {"extra_footer": "lib/", "launch_buttons": {"thebe": False, "binderhub_url": ""},
             "use_issues_button": False}
    options = theme_options(given, Repository(EXAMPLE, "edition", "BOOK_REPOSITORY"))
    assert options["repository_url"] == f"https://github.com/{EXAMPLE}"
    assert options["repository_branch"] == "edition" and options["use_repository_button"]
    assert options["launch_buttons"] == {
        "thebe": False, "notebook_interface": "jupyterlab", "binderhub_url": "https://mybinder.org",
        "colab_url": "https://colab.research.google.com"}
    assert options["extra_footer"] == "lib/" and not options["use_issues_button"]
    assert given["launch_buttons"] == {"thebe": False, "binderhub_url": ""}  # not changed


def test_no_repository_leaves_every_button_that_needs_one_out():
    given = {"repository_url": "https://github.com/executablebooks/jupyter-book",
             "use_repository_button": True, "use_edit_page_button": True,
             "launch_buttons": {"binderhub_url": "https://mybinder.org", "thebe": True}}
    options = theme_options(given, None)
    assert "repository_url" not in options and options["launch_buttons"] == {}
    assert not any(options[button] for button in hosting.REPOSITORY_BUTTONS)


def book_theme_options(repository: Repository | None) -> dict:
    """The html_theme_options of a build of this book: jupyter-book's from the real
    _config.yml, then this module's."""
    from jupyter_book.config import get_final_config

    config, _ = get_final_config(user_yaml=ROOT / "_config.yml", sourcedir=ROOT,
                                 cli_config={"latex_individualpages": False})
    assert "lib.book.hosting" in config["extensions"]
    return theme_options(config["html_theme_options"], repository)


class _Config(dict):
    __getattr__ = dict.__getitem__


def page_buttons(options: dict, pagename: str = NOTEBOOK_PAGE) -> list[dict]:
    """The header buttons sphinx-book-theme's own code gives a page of the book under these
    theme options (a page context as Sphinx builds it, without a build)."""
    from sphinx_book_theme.header_buttons import update_context_with_repository_info
    from sphinx_book_theme.header_buttons.launch import add_launch_buttons
    from sphinx_book_theme.header_buttons.source import add_source_buttons

    source = ROOT / f"{pagename}.ipynb"
    app = SimpleNamespace(
        config=_Config(html_theme_options=dict(options), html_context={}),
        env=SimpleNamespace(doc2path=lambda name: str(source),
                            metadata={pagename: {"kernelspec": {"name": "python3"}}}))
    update_context_with_repository_info(app)
    context = {**app.config.html_context, "pagename": pagename, "header_buttons": [],
               "sourcename": f"{pagename}.ipynb", "page_source_suffix": ".ipynb"}
    add_launch_buttons(app, pagename, "page.html", context, None)
    add_source_buttons(app, pagename, "page.html", context, None)
    return context["header_buttons"]


def links(buttons: list[dict]) -> dict[str, str]:
    """label or text → url of every link among the buttons, groups opened."""
    found = {}
    for button in buttons:
        for inner in button.get("buttons", [button]):
            if inner.get("type") == "link":
                found[inner.get("label") or str(inner["text"])] = inner["url"]
    return found


def test_the_theme_draws_binder_colab_and_the_repository_from_these_options():
    buttons = page_buttons(book_theme_options(Repository(EXAMPLE, "main", "BOOK_REPOSITORY")))
    assert links(buttons) == {
        "Binder": f"https://mybinder.org/v2/gh/{EXAMPLE}/main?urlpath=lab/tree/"
                  f"{NOTEBOOK_PAGE}.ipynb",
        "Colab": f"https://colab.research.google.com/github/{EXAMPLE}/blob/main/"
                 f"{NOTEBOOK_PAGE}.ipynb",
        "source-repository-button": f"https://github.com/{EXAMPLE}",
    }


def test_the_theme_draws_no_repository_or_launch_button_from_the_options_of_none():
    buttons = page_buttons(book_theme_options(None))
    assert buttons == [] and links(buttons) == {}


# --- the Sphinx hook -------------------------------------------------------------------------
def complete_vendor(folder: Path) -> Path:
    for name in hosting.VENDOR_FALLBACK:
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text("// vendored")
    return folder


def configured(book: Path, options: dict | None = None) -> dict:
    """html_theme_options after the config-inited hook, for a book checked out at ``book``."""
    config = SimpleNamespace(html_theme_options=options or {"repository_branch": "main"})
    hosting.configure(SimpleNamespace(confdir=str(book)), config)
    return config.html_theme_options


def _git(folder: Path, *arguments: str) -> None:
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@example.org",
                    "-c", "init.defaultBranch=main", "-c", "commit.gpgsign=false", *arguments],
                   cwd=folder, check=True, capture_output=True)


@pytest.fixture
def checkout(tmp_path, monkeypatch):
    """A book folder with its vendored JavaScript, outside any git repository, in an
    environment without the hosting variables."""
    monkeypatch.delenv("BOOK_REPOSITORY", raising=False)
    monkeypatch.delenv("BOOK_BRANCH", raising=False)
    complete_vendor(tmp_path / "_build" / "vendor")
    return tmp_path


def test_the_hook_reads_the_github_remote_and_branch_of_the_checkout(checkout):
    _git(checkout, "init")
    _git(checkout, "checkout", "-b", "edition-2026")
    _git(checkout, "commit", "--allow-empty", "-m", "start")
    _git(checkout, "remote", "add", "origin", "git@github.com:octo-org/course-book.git")
    options = configured(checkout)
    assert options["repository_url"] == "https://github.com/octo-org/course-book"
    assert options["repository_branch"] == "edition-2026"
    assert options["launch_buttons"]["binderhub_url"] == "https://mybinder.org"


def test_the_hook_prefers_the_variable_and_leaves_buttons_out_without_a_repository(
        checkout, monkeypatch):
    _git(checkout, "init")
    _git(checkout, "remote", "add", "origin", "https://gitlab.com/octo-org/course-book.git")
    options = configured(checkout)  # a remote not on GitHub, no variable
    assert "repository_url" not in options and options["launch_buttons"] == {}
    monkeypatch.setenv("BOOK_REPOSITORY", EXAMPLE)
    options = configured(checkout)
    assert options["repository_url"] == f"https://github.com/{EXAMPLE}"
    assert options["repository_branch"] == "main"  # no commit yet: _config.yml's branch


def test_the_hook_stops_a_wrong_variable_with_its_one_line(checkout, monkeypatch):
    monkeypatch.setenv("BOOK_REPOSITORY", "https://github.com/octo-org/course-book")
    with pytest.raises(SystemExit) as stop:
        configured(checkout)
    assert str(stop.value).startswith("error: BOOK_REPOSITORY: ")
    assert "OWNER/NAME" in str(stop.value) and "\n" not in str(stop.value)


def test_the_hook_runs_before_sphinx_checks_the_static_path_it_fills():
    connected = []
    hosting.setup(SimpleNamespace(connect=lambda *args, **kw: connected.append((args, kw))))
    [((event, handler), keywords)] = connected
    assert (event, handler) == ("config-inited", hosting.configure)
    # sphinx.builders.html connects validate_html_static_path, which warns about a missing
    # _build/vendor/, to config-inited at priority 800
    assert keywords["priority"] < 800


def test_the_log_line_says_where_the_buttons_point():
    assert hosting.announcement(Repository(EXAMPLE, "main", "BOOK_REPOSITORY")) == (
        f"lib.book.hosting: buttons point at https://github.com/{EXAMPLE}, branch main "
        "(from BOOK_REPOSITORY)")
    assert "left out" in hosting.announcement(None)


# --- _build/vendor/ --------------------------------------------------------------------------
def test_complete_vendored_javascript_is_not_fetched_again(tmp_path):
    folder = complete_vendor(tmp_path / "vendor")
    assert hosting.ensure_vendor(folder, fetch=pytest.fail) == folder


def test_missing_vendored_javascript_is_fetched_into_the_books_own_folder(checkout, monkeypatch):
    folder = checkout / "_build" / "vendor"
    (folder / "requirejs" / "require.js").unlink()  # a fetch that stopped half-way
    fetched = []
    monkeypatch.setattr(hosting, "vendor", lambda into: fetched.append(complete_vendor(into)))
    configured(checkout)
    assert fetched == [folder]


def test_a_failed_fetch_stops_with_one_line_naming_what_is_missing_and_the_command(tmp_path):
    def npm_fails(folder):
        folder.mkdir(parents=True)
        raise SystemExit("npm pack mathjax@3.2.2 failed:\nnpm ERR! network ENOTFOUND")

    with pytest.raises(HostingError) as error:
        hosting.ensure_vendor(tmp_path / "vendor", fetch=npm_fails)
    message = str(error.value)
    assert "\n" not in message and f"{tmp_path / 'vendor'}" in message
    assert "mathjax/es5/tex-mml-chtml.js" in message and "requirejs/require.js" in message
    assert "npm pack mathjax@3.2.2 failed" in message
    assert "`python3 -m lib.tasks book`" in message
    assert "python3 -m lib.tasks book" in (ROOT / "README.md").read_text()


def test_a_fetch_that_leaves_files_out_stops_too_and_the_hook_says_it_in_one_line(
        checkout, monkeypatch):
    (checkout / "_build" / "vendor" / "anywidget" / "dist" / "index.js").unlink()
    monkeypatch.setattr(hosting, "vendor", lambda into: None)
    with pytest.raises(SystemExit) as stop:
        configured(checkout)
    assert str(stop.value).startswith("error: ") and "anywidget/dist/index.js" in str(stop.value)
    assert "python3 -m lib.tasks book" in str(stop.value) and "\n" not in str(stop.value)


def test_the_cdn_loaders_of_a_machine_without_npm_are_a_complete_vendor_folder(
        tmp_path, monkeypatch):
    monkeypatch.setattr("shutil.which", lambda name: None)  # no npm
    folder = tasks.vendor(tmp_path / "vendor")
    assert folder == tmp_path / "vendor" and hosting.missing_vendor_files(folder) == []
    assert not tasks.VENDOR.is_relative_to(tmp_path)


# --- python3 -m lib.tasks book --repository ---------------------------------------------------
def test_the_repository_option_sets_the_variable_for_the_build():
    assert tasks.book_environment(["--repository", EXAMPLE], {"PATH": "/bin"})[1] == {
        "PATH": "/bin", "BOOK_REPOSITORY": EXAMPLE, "BOOK_LANGUAGE": "en"}
    environment = tasks.book_environment([f"--repository={EXAMPLE}"], {})[1]
    assert environment["BOOK_REPOSITORY"] == EXAMPLE
    assert tasks.book_environment([], {"BOOK_REPOSITORY": "a/b"})[1] == {
        "BOOK_REPOSITORY": "a/b", "BOOK_LANGUAGE": "en"}


@pytest.mark.parametrize("args", [["--repository", "planar-multibody-book"],
                                  ["--repository", "https://github.com/a/b"]])
def test_a_wrong_repository_option_fails_before_the_build_naming_the_option(
        args, capsys, monkeypatch):
    monkeypatch.setattr(tasks, "setup", pytest.fail)  # nothing is installed or built
    with pytest.raises(SystemExit) as stop:
        tasks.main(["book", *args])
    assert stop.value.code == 2
    error = capsys.readouterr().err.strip().splitlines()[-1]
    assert error.startswith("python3 -m lib.tasks book: error: argument --repository: ")
    assert f"--repository: {args[1]!r} is not OWNER/NAME" in error


def test_an_unknown_book_argument_is_refused(capsys):
    with pytest.raises(SystemExit):
        tasks.book_environment(["--repo-url", EXAMPLE], {})
    assert "unrecognized arguments: --repo-url" in capsys.readouterr().err


# --- what Binder builds the launch buttons' repository from -----------------------------------
def test_binder_finds_the_book_environment_at_the_repository_root():
    # repo2docker reads requirements.txt and runtime.txt at the root; a requirements.txt with a
    # local reference (-e .) is installed after the whole repository is copied, from its root
    requirements = (ROOT / "requirements.txt").read_text().splitlines()
    assert "-e ." in requirements
    for package in ("jupyterlab", "ipywidgets", "anywidget", "ipykernel"):
        assert any(line.startswith(f"{package}==") for line in requirements), package
    runtime = (ROOT / "runtime.txt").read_text().strip()
    assert runtime == "python-3.11"
    # the Python that publishes the book is the one Binder runs it with
    workflow = (ROOT / ".github" / "workflows" / "book.yml").read_text()
    assert f'python-version: "{runtime.removeprefix("python-")}"' in workflow
