# Jupyter Book 1.x configuration (jupyter-book>=1.0.4.post1,<2; see requirements.txt).
# Build:  python3 -m lib.tasks book      (runs: jupyter-book build . -W -n --keep-going)

title: "Planar Multibody Dynamics, One Homework Three Ways"
author: The course book authors
copyright: "2026"
logo: ""

only_build_toc_files: true

# book/references.md lists every entry; chapters cite them with {cite:t}`key` or {cite:p}`key`
bibtex_bibfiles:
  - book/references.bib
exclude_patterns:
  - .venv
  - _build
  - lib
  - tests
  - bench
  - .ci
  - README.md
  - .pytest_cache
  - .ruff_cache
  - "*.egg-info"
  - "**.ipynb_checkpoints"
  - book/_static
  - book/locale

execute:
  # Every notebook runs in every build; cached results are reused only when the notebook's
  # code is unchanged (jupyter-cache). Any cell error fails the build.
  execute_notebooks: cache
  raise_on_error: true
  timeout: 600
  exclude_patterns: []

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution

html:
  # use_repository_button is not set here: lib/book/hosting.py turns it on when the build knows
  # the book's repository (jupyter-book refuses it without a repository url)
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  extra_footer: "Every equation in this book is computed by the code in <code>lib/</code> and checked by its tests."

repository:
  # The repository comes from where the book is built, not from here: lib/book/hosting.py
  # takes BOOK_REPOSITORY=OWNER/NAME (`python3 -m lib.tasks book --repository OWNER/NAME`;
  # the GitHub Pages workflow sets it), else the checkout's `origin` remote on GitHub; with
  # none, the repository and launch buttons are left out. It sets the launch buttons too
  # (the rocket on each notebook page: the notebook live in JupyterLab on mybinder.org, or in
  # Colab). The branch: BOOK_BRANCH, else the checked-out branch, else this one.
  # Left empty so that jupyter-book's default (its own repository) never shows.
  url: ""
  branch: main
  path_to_book: ""

latex:
  # `python3 -m lib.tasks pdf` (lib/book/pdf.py): the book as one PDF, _build/pdf/book.pdf.
  # XeLaTeX reads the pages' Unicode (θ, –, the glossary's 中文) and uses system fonts
  latex_engine: xelatex
  # sphinx-jupyterbook-latex: the toc's captions become LaTeX parts, the root page the preface
  use_jupyterbook_latex: true
  latex_documents:
    targetname: book.tex

sphinx:
  # lib/book/sphinx_extension.py: fixes so that every page loads without a browser console error
  extra_extensions:
    - lib.book.sphinx_extension
    # lib/book/hosting.py: the repository of the buttons, and _build/vendor/ for a plain
    # `jupyter-book build .`
    - lib.book.hosting
    - lib.book.downloads  # pins the downloadable notebooks' set-up cell to this commit
    - lib.book.editions  # the link on every page to the other edition (English / 中文)
  config:
    # pydata-sphinx-theme reads the initial light/dark mode from the page context; unset, the
    # browser console reports "Got invalid theme mode"
    html_context:
      default_mode: light
    # JavaScript served by the book itself (no CDN): `python3 -m lib.tasks book` fetches the
    # pinned packages into _build/vendor/ with npm, and Sphinx copies them into _static/.
    # book/_static/ holds the book's own small scripts (widgets-offline.js, see
    # lib/book/sphinx_extension.py).
    html_static_path: ["_build/vendor", "book/_static"]
    mathjax_path: mathjax/es5/tex-mml-chtml.js
    nb_ipywidgets_js:
      requirejs/require.js: {}
      widgets-offline.js: {}
      html-manager/dist/embed-amd.js: {}
    # sympy's typeset output (text/latex) is preferred to its PNG rendering
    nb_mime_priority_overrides:
      - ["html", "text/latex", 45]
      - ["dirhtml", "text/latex", 45]
      - ["singlehtml", "text/latex", 45]
    # Markdown that a cell displays (tables of symbols, the statement) is parsed as MyST,
    # so its $math$ is typeset
    nb_render_markdown_format: myst
    # equations are numbered per page and referable with {eq}`label`
    math_numfig: true
    numfig: true
    math_eqref_format: "({number})"
    nitpicky: true
    bibtex_reference_style: author_year
    # The Chinese edition (lib/book/editions.py; `python3 -m lib.tasks book --language zh_CN`)
    # is this book with Sphinx's gettext catalogs: one per page, book/locale/zh_CN/LC_MESSAGES/
    # book/<page>.po, kept in step by `python3 -m lib.tasks translations`.
    language: en
    locale_dirs: ["book/locale/"]
    gettext_compact: false
    # no source locations: they change with every edit above a message and would churn the
    # catalogs; each page has its own catalog anyway
    gettext_location: false
    gettext_uuid: false
    html_show_copyright: true
    suppress_warnings: []
    # LaTeX only (the PDF, lib/book/pdf.py). xeCJK typesets the glossary's Chinese with the
    # Noto CJK fonts (Debian's fonts-noto-cjk); without it XeLaTeX drops every CJK glyph
    # ("Missing character"); dashes, quotes and … stay the text font's (xeCJK would take them for
    # Chinese punctuation: wide, and eating the space after them)
    latex_elements:
      preamble: |
        \usepackage{xeCJK}
        \setCJKmainfont{Noto Serif CJK SC}[AutoFakeSlant]
        \setCJKsansfont{Noto Sans CJK SC}[AutoFakeSlant]
        \setCJKmonofont{Noto Sans Mono CJK SC}[AutoFakeSlant]
        \xeCJKDeclareCharClass{Default}{"2013, "2014, "2018, "2019, "201C, "201D, "2026, "00B7}
      # Sphinx's FreeSerif for the text; DejaVu (Debian's fonts-dejavu-core) for headings and
      # code, which have ✗ ⇔ ⇒ ᵀ (FreeSans Bold and FreeMono lack them)
      fontpkg: |
        \setmainfont{FreeSerif}[Extension=.otf, UprightFont=*, ItalicFont=*Italic,
          BoldFont=*Bold, BoldItalicFont=*BoldItalic]
        \setsansfont{DejaVu Sans}
        \setmonofont{DejaVu Sans Mono}[Scale=0.85]
    # jupyterBook.cls loads bbm.sty, which only the 1.4 GB texlive-fonts-extra has: a stand-in
    latex_additional_files: ["book/_latex/bbm.sty"]
