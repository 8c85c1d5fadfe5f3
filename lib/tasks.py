"""The project's commands: set up, build the book, test, run JupyterLab, benchmark.

Run with any Python 3.11+ from the repository root; it needs only the standard library, because
its first job is to create the environment everything else runs in::

    python3 -m lib.tasks book     # set up .venv/ and build the book into _build/html/
    python3 -m lib.tasks book --language zh_CN   # the Chinese edition, _build/html-zh_CN/
    python3 -m lib.tasks translations  # update the Chinese edition's catalogs (book/locale/)
    python3 -m lib.tasks pdf      # the book and the homework hand-out as PDFs, _build/pdf/
    python3 -m lib.tasks test     # set up .venv/, lint, run tests/ and every notebook
    python3 -m lib.tasks lab      # set up .venv/ and open the notebooks in JupyterLab
    python3 -m lib.tasks bench    # set up .venv/ and print the benchmark table (bench/)
    python3 -m lib.tasks strip    # remove outputs from the notebooks under book/
    python3 -m lib.tasks setup    # only create/refresh .venv/

Set-up creates ``.venv/`` with the running Python and installs ``requirements.txt`` into it;
it reinstalls only when requirements.txt or pyproject.toml changed since the last install.
Extra arguments after ``test``, ``lab`` and ``bench`` go to pytest, JupyterLab and the
benchmark script; ``book --repository OWNER/NAME`` names the GitHub repository the pages'
buttons point at (see :mod:`lib.book.hosting`).
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / ".venv"
STAMP = VENV / ".installed-requirements"
BUILD_COMMAND = ["build", ".", "-W", "-n", "--keep-going"]  # warnings are errors

# JavaScript the HTML book serves from its own static files, so that it renders with no network
# and no CDN: MathJax for the equations, require.js and the widget manager for the embedded
# widget state. Pinned versions from the npm registry, fetched by ``npm pack`` at build time
# into _build/vendor/ (not committed); _config.yml points Sphinx and myst-nb there.
VENDOR = ROOT / "_build" / "vendor"
VENDOR_PACKAGES = {
    # npm package: (folder under _build/vendor/, glob patterns of the files to keep)
    "mathjax@3.2.2": ("mathjax", ["es5/tex-mml-chtml.js", "es5/output/chtml/fonts/woff-v2/*",
                                  "es5/input/tex/extensions/*", "es5/ui/*", "es5/a11y/*",
                                  "es5/sre/*", "LICENSE"]),
    "requirejs@2.3.7": ("requirejs", ["require.js"]),
    # embed-amd.js and the icon fonts it loads from its own folder
    "@jupyter-widgets/html-manager@1.0.15": ("html-manager", [
        "dist/embed-amd.js", "dist/*.woff2", "dist/*.woff", "dist/*.ttf", "dist/*.eot",
        "dist/*.svg", "LICENSE"]),
    # the front end of the book's explorers (lib/book/explorers/), an AMD module the widget
    # manager loads by name (book/_static/widgets-offline.js maps the name to this copy)
    "anywidget@0.11.0": ("anywidget", ["dist/index.js", "LICENSE"]),
}
# What a page loads when npm could not fetch the files: the same files from a public CDN, so
# the book still builds on a machine without Node.js (but then needs the network to render).
VENDOR_FALLBACK = {
    "mathjax/es5/tex-mml-chtml.js": "https://cdn.jsdelivr.net/npm/mathjax@3.2.2/es5/tex-mml-chtml.js",
    "requirejs/require.js": "https://cdn.jsdelivr.net/npm/requirejs@2.3.7/require.js",
    "html-manager/dist/embed-amd.js":
        "https://cdn.jsdelivr.net/npm/@jupyter-widgets/html-manager@1.0.15/dist/embed-amd.js",
    # an AMD module that require.js loads by name: the fallback is a module that loads it
    "anywidget/dist/index.js": "https://cdn.jsdelivr.net/npm/anywidget@0.11.0/dist/index.js",
}


def _bin(name: str) -> Path:
    folder = "Scripts" if os.name == "nt" else "bin"
    suffix = ".exe" if os.name == "nt" else ""
    return VENV / folder / f"{name}{suffix}"


def _run(command, **kwargs) -> int:
    print("+", " ".join(str(c) for c in command), flush=True)
    return subprocess.call([str(c) for c in command], cwd=ROOT, **kwargs)


def _requirements_digest() -> str:
    digest = hashlib.sha256()
    for name in ("requirements.txt", "pyproject.toml"):
        digest.update((ROOT / name).read_bytes())
    digest.update(sys.version.encode())
    return digest.hexdigest()


def setup() -> None:
    """Create .venv/ and install requirements.txt into it, unless already up to date."""
    # the pinned numpy and matplotlib need 3.11; this check runs under any python3
    if sys.version_info < (3, 11):  # noqa: UP036
        sys.exit(f"Python 3.11 or newer is needed (the pinned numpy and matplotlib); this is "
                 f"{sys.version.split()[0]}.")
    if not _bin("python").exists():
        print(f"Creating the virtual environment {VENV.relative_to(ROOT)}/ ...", flush=True)
        if _run([sys.executable, "-m", "venv", VENV]) != 0:
            sys.exit("Could not create the virtual environment (is the 'venv' module installed?"
                     " On Debian/Ubuntu: apt-get install python3-venv).")
    digest = _requirements_digest()
    if STAMP.exists() and STAMP.read_text() == digest:
        return
    print("Installing requirements.txt into .venv/ (first run: a few minutes) ...", flush=True)
    pip = [_bin("python"), "-m", "pip", "--disable-pip-version-check"]
    if _run([*pip, "install", "--quiet", "--requirement", "requirements.txt"]) != 0:
        sys.exit("pip could not install requirements.txt; see the messages above.")
    STAMP.write_text(digest)


def vendor(folder: Path = VENDOR) -> Path:
    """Fetch the pinned JavaScript of VENDOR_PACKAGES into _build/vendor/ (once), with npm.

    Without npm, write small loader files in their place that fetch the same versions from a
    CDN, and say so: the book then builds, but renders only with network access. ``folder``
    is another checkout's _build/vendor/ when a build's lib/ is imported from elsewhere
    (lib.book.hosting).
    """
    stamp = folder / ".packages"
    wanted = "\n".join(sorted(VENDOR_PACKAGES))
    if stamp.exists() and stamp.read_text() == wanted:
        return folder
    import fnmatch
    import shutil
    import tarfile
    import tempfile

    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    npm = shutil.which("npm")
    if npm is None:
        print("npm not found: the book will load MathJax and the widget manager from a CDN "
              "(install Node.js/npm to serve them from the book itself).", flush=True)
        for relative, url in VENDOR_FALLBACK.items():
            target = folder / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            load = (f"define([{url!r}], function (module) {{ return module; }});\n"
                    if relative.startswith("anywidget/") else
                    f"document.write('<script src=\"{url}\"></' + 'script>');\n")
            target.write_text("// npm was not available at build time: load the pinned file "
                              "from its CDN.\n" + load)
        return folder
    with tempfile.TemporaryDirectory() as tmp:
        for package, (package_folder, keep) in VENDOR_PACKAGES.items():
            result = subprocess.run([npm, "pack", package, "--silent", "--pack-destination", tmp],
                                    capture_output=True, text=True)
            if result.returncode != 0:
                sys.exit(f"npm pack {package} failed:\n{result.stderr}")
            archive = Path(tmp) / result.stdout.strip().splitlines()[-1]
            with tarfile.open(archive) as tar:
                for member in tar.getmembers():
                    name = member.name.removeprefix("package/")
                    if not member.isfile() or name.endswith(".map"):
                        continue
                    if any(fnmatch.fnmatch(name, pattern) for pattern in keep):
                        target = folder / package_folder / name
                        target.parent.mkdir(parents=True, exist_ok=True)
                        target.write_bytes(tar.extractfile(member).read())
    stamp.write_text(wanted)
    return folder


def lib_fingerprint(root: Path = ROOT) -> str:
    """A hash of every file under lib/ (code, scripts, styles, data): what the pages' outputs
    are computed from, besides the notebooks themselves."""
    import hashlib

    digest = hashlib.sha256()
    for path in sorted((root / "lib").rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            digest.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def forget_stale_outputs(build: Path = ROOT / "_build", root: Path = ROOT) -> bool:
    """Jupyter Book reuses a notebook's cached outputs (jupyter-cache) and Sphinx its parsed
    pages (.doctrees) while the notebook is unchanged; but the outputs also come from lib/
    (equations, figures, the explorers' scripts). When lib/ has changed since they were made,
    drop both, so that every notebook runs again. Returns whether they were dropped."""
    import shutil

    stamp, fingerprint = build / ".lib-fingerprint", lib_fingerprint(root)
    cache = build / ".jupyter_cache"
    # a cache without a stamp was filled from a lib/ nobody recorded: stale too
    stale = stamp.read_text() != fingerprint if stamp.exists() else cache.exists()
    if stale:
        shutil.rmtree(cache, ignore_errors=True)
        shutil.rmtree(build / ".doctrees", ignore_errors=True)
    build.mkdir(parents=True, exist_ok=True)
    stamp.write_text(fingerprint)
    return stale


def book(args) -> int:
    """Build the HTML book; any notebook error or Sphinx warning fails the build.

    ``--repository OWNER/NAME`` names the GitHub repository that the pages' repository and
    launch buttons point at (it sets BOOK_REPOSITORY for the build; lib.book.hosting).
    ``--language zh_CN`` builds the Chinese edition into _build/html-zh_CN/ (lib.book.editions).
    """
    options, environment = book_environment(args)  # before set-up: a wrong option fails at once
    setup()
    vendor()
    from lib.book import editions

    chosen = editions.edition(options.language)
    if chosen.language != editions.DEFAULT:
        # in the venv: the edition's _config.yml is written with its yaml
        return _run([_bin("python"), "-m", "lib.book.editions", "build", chosen.language],
                    env=environment)
    if forget_stale_outputs():
        print("lib/ changed since the last build: every notebook runs again.", flush=True)
    status = _run([_bin("jupyter-book"), *BUILD_COMMAND], env=environment)
    if status == 0:
        print(f"\nThe book is at {editions.output_folder() / 'index.html'}")
    return status


def book_environment(args, environ=None):
    """The options of ``book`` and the environment of its build: this one, with
    BOOK_REPOSITORY from ``--repository OWNER/NAME`` when given and BOOK_LANGUAGE the edition's
    (both checked here, so a wrong one fails in a second, not after the build's minutes)."""
    import argparse

    from lib.book.editions import EDITIONS, LANGUAGE_VARIABLE
    from lib.book.hosting import HostingError, checked_slug

    def repository(value: str) -> str:
        try:
            return checked_slug(value, "--repository")
        except HostingError as error:
            raise argparse.ArgumentTypeError(str(error)) from None

    parser = argparse.ArgumentParser(prog="python3 -m lib.tasks book")
    parser.add_argument("--repository", type=repository, metavar="OWNER/NAME",
                        help="the GitHub repository the repository and launch buttons point at")
    parser.add_argument("--language", choices=list(EDITIONS), default="en",
                        help="the edition: en (English, _build/html/) or zh_CN (Chinese, "
                             "_build/html-zh_CN/)")
    options = parser.parse_args(args)
    environment = dict(os.environ if environ is None else environ)
    if options.repository:
        environment["BOOK_REPOSITORY"] = options.repository
    # the notebooks' kernels inherit it: the checker's feedback in the edition's language
    environment[LANGUAGE_VARIABLE] = options.language
    return options, environment


def translations(_args) -> int:
    """Bring the Chinese edition's catalogs (book/locale/) in step with the pages: extract
    every page's messages, then merge (new ones untranslated, changed ones fuzzy), and print
    how much is translated (lib.book.translations)."""
    setup()
    # in the venv: the catalogs are read and written with babel
    return _run([_bin("python"), "-m", "lib.book.translations", "--update"])


def pdf(args) -> int:
    """Build the English book as one PDF and the homework hand-out, into _build/pdf/ (XeLaTeX
    from Debian's TeX Live; lib.book.pdf says which packages where it is missing)."""
    setup()
    from lib.book import pdf as pdfs

    return pdfs.main(args, python=_bin("python"))


def test(args) -> int:
    """Lint, then run tests/ and every notebook under book/ (nbval), two workers."""
    setup()
    status = _run([_bin("ruff"), "check", "."])
    if status != 0:
        print("ruff found problems (fix them, or `.venv/bin/ruff check --fix .`).")
        return status
    # --dist loadfile keeps each notebook's cells on one worker, in order, in one kernel.
    return _run([_bin("python"), "-m", "pytest", "-n", "2", "--dist", "loadfile", *args])


def lab(args) -> int:
    """Open the book's notebooks in JupyterLab (the ipywidgets extension is included). As root
    (a container, CI) JupyterLab refuses to start unless told ``--allow-root``: it is added."""
    setup()
    return _run(lab_command(args))


def lab_command(args) -> list:
    """The JupyterLab command line of :func:`lab`."""
    extra = ["--allow-root"] if os.geteuid() == 0 and "--allow-root" not in args else []
    return [_bin("jupyter"), "lab", "--notebook-dir", ROOT / "book", *extra, *args]


def bench(args) -> int:
    setup()
    return _run([_bin("python"), ROOT / "bench" / "run.py", *args])


def strip(_args) -> int:
    """Clear outputs and execution counts of every notebook under book/ (commit them clean)."""
    setup()
    code = (
        "import nbformat, pathlib, sys\n"
        "for path in sorted(pathlib.Path('book').rglob('*.ipynb')):\n"
        "    if '.ipynb_checkpoints' in path.parts: continue\n"
        "    nb = nbformat.read(path, as_version=4)\n"
        "    for cell in nb.cells:\n"
        "        if cell.cell_type == 'code':\n"
        "            cell.outputs, cell.execution_count = [], None\n"
        "    nbformat.write(nb, path)\n"
        "    print('stripped', path)\n"
    )
    return _run([_bin("python"), "-c", code])


COMMANDS = {
    "setup": lambda _args: setup() or 0,
    "vendor": lambda _args: print(vendor()) or 0,
    "book": book,
    "translations": translations,
    "pdf": pdf,
    "test": test,
    "lab": lab,
    "bench": bench,
    "strip": strip,
}


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in COMMANDS:
        print(__doc__)
        return 2
    return COMMANDS[argv[0]](argv[1:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
