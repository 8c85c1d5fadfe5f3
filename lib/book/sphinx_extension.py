"""Sphinx extension: what the book's HTML needs so that every page loads without a console error.

Listed in ``_config.yml`` under ``sphinx: extra_extensions``. It is not a chapter module. With
``book/_static/widgets-offline.js`` it makes three fixes that the pinned versions of the tool
chain need and that the browser test in ``tests/test_book.py`` checks:

* **Scripts added twice.** sphinx-thebe and sphinx-togglebutton register their inline
  scripts on an event that fires again once the builder exists, so each page declared
  ``const THEBE_JS_URL`` twice, which is a SyntaxError in the browser. Each page's scripts are
  de-duplicated here, keeping the first of each.
* **MathJax 2 calls from the widget manager.** @jupyter-widgets/html-manager 1.0.x typesets
  widget labels with MathJax 2's ``MathJax.Hub.Queue``; the book serves MathJax 3, which has
  no ``Hub``. ``book/_static/widgets-offline.js`` gives it a small ``Hub`` that forwards to
  MathJax 3's ``typesetPromise``.
* **Widget icon fonts.** The widget manager finds its fonts next to the AMD module that asked
  for them, and require.js resolves module names relative to the page, so every page asked
  for ``<page folder>/@jupyter-widgets/.../*.woff2`` (404). ``widgets-offline.js`` maps
  those module names to the served copy in ``_static/html-manager/dist/``, where the fonts are.

It also adds one directive, ``lib-text``: a page shows a text constant of lib verbatim, as a
code block (the "Grading a class" page shows the instructor's example problem file from
:mod:`lib.problems.example`, the text the test of that recipe runs — one source for both):

    ```{lib-text} lib.problems.example.PROBLEM_FILE
    :language: python
    ```
"""

import importlib
from typing import ClassVar

from docutils import nodes
from docutils.parsers.rst import Directive, directives
from sphinx.application import Sphinx


def constant_text(dotted: str) -> str:
    """The text of a module-level string constant of lib, named ``lib.module.NAME``.

    >>> constant_text("lib.problems.example.KEY")
    'bead_on_turning_rod'
    """
    module, _, name = dotted.rpartition(".")
    if not module.startswith("lib."):
        raise ValueError(f"lib-text: {dotted!r} is not a constant of lib (lib.module.NAME)")
    value = getattr(importlib.import_module(module), name, None)
    if not isinstance(value, str):
        raise ValueError(f"lib-text: {dotted} is not a string constant")
    return value


class LibText(Directive):
    """``{lib-text} lib.module.NAME`` with an optional ``:language:``: the constant as a code
    block."""

    required_arguments = 1
    option_spec: ClassVar[dict] = {"language": directives.unchanged}

    def run(self):
        try:
            text = constant_text(self.arguments[0])
        except (ValueError, ImportError) as error:
            raise self.error(str(error)) from None
        block = nodes.literal_block(text, text)
        block["language"] = self.options.get("language", "text")
        return [block]


def _unique_scripts(app: Sphinx, pagename, templatename, context, doctree) -> None:
    """Keep the first of each script on the page (same file or inline body, same attributes).

    >>> from sphinx.builders.html._assets import _JavaScript
    >>> thebe = 'const THEBE_JS_URL = "..."'
    >>> context = {"script_files": [_JavaScript(None, body=thebe), _JavaScript("a.js"),
    ...                             _JavaScript("", body=thebe)]}
    >>> _unique_scripts(None, "page", "page.html", context, None)
    >>> [(js.filename, js.attributes) for js in context["script_files"]]
    [(None, {'body': 'const THEBE_JS_URL = "..."'}), ('a.js', {})]
    """
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        # an inline script's filename is None or "" depending on which API added it
        key = (script.filename or "", tuple(sorted(script.attributes.items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def setup(app: Sphinx) -> dict:
    app.add_directive("lib-text", LibText)
    # after myst-nb has added the page's widget scripts (priority 500)
    app.connect("html-page-context", _unique_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
