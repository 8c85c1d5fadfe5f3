"""The book's interactive explorers: anywidget widgets whose physics runs in the browser.

They work in the static HTML book (no kernel, no network) and live in JupyterLab, from one
implementation: the computation is JavaScript printed from lib's sympy results
(:mod:`lib.book.javascript`), the drawing and controls are the ``.js`` files in this folder.

- :mod:`lib.book.explorers.controls` — the controls, defined once, and the ES module text.
- :mod:`lib.book.explorers.fourbar` — the four-bar explorer (chapter "The four-bar in motion").
- :mod:`lib.book.explorers.exercise1` — exercise 1's explorer (chapter "One motion, three
  formulations").
"""
