"""What draws and shows the book's results (no physics is derived here; it comes from
:mod:`lib.exercise1` and :mod:`lib.fourbar`). Import the modules directly:

- :mod:`lib.book.drawing`           the drawing primitives every figure shares: ink, pins,
  ground hatching, links, centres of mass
- :mod:`lib.book.figures`           the homework's two figures (the two-mass system, the
  four-bar)
- :mod:`lib.book.diagrams`          the explanatory diagrams: constraint force, twist, free-body
  diagrams, the four-bar's special positions
- :mod:`lib.book.fourbar_plots`     the four-bar's drawings and curves over a revolution
- :mod:`lib.book.animation`         the four-bar in motion, as a self-contained JavaScript
  animation (``FuncAnimation`` → ``to_jshtml``)
- :mod:`lib.book.explorers`         the explorers of both exercises (anywidget): the physics
  runs in the browser, in the static page as in JupyterLab
- :mod:`lib.book.practice`          a chapter's practice problems: statement and solution (from
  :mod:`lib.problems`' reference derivations)
- :mod:`lib.book.show`              typeset sympy output and ✓ checks in a notebook
- :mod:`lib.book.javascript`        the physics in JavaScript for the static page, printed from
  lib's sympy results (never typed by hand)
- :mod:`lib.book.sphinx_extension`  the HTML book's Sphinx extension (``_config.yml``)
- :mod:`lib.book.hosting`           the Sphinx extension that takes the repository of the
  pages' buttons from the build's environment, and fetches _build/vendor/ when it is missing
- :mod:`lib.book.downloads`         a downloaded notebook's set-up cell (it installs ``lib``
  at the book's commit where it is missing) and the extension that pins the served copies
- :mod:`lib.book.editions`          the English and Chinese editions: the Chinese build, and
  the extension that links every page to the same page of the other edition
- :mod:`lib.book.translations`      the Chinese edition's gettext catalogs: kept in step with
  the pages, counted and checked
- :mod:`lib.book.pdf`               the book and the homework hand-out as PDFs (``python3 -m
  lib.tasks pdf``: Jupyter Book's LaTeX builder, XeLaTeX)
"""
