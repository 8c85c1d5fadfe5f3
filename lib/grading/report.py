"""The grader's output files: the CSV of points (one row per student) and the JSON of every part's
feedback — always written, whole, valid UTF-8 and parseable, whatever the texts in them.

Every text in them can come from a student (a symbol's name in the feedback, an error message,
a file name), so:

- text that UTF-8 cannot encode (lone surrogates, as a symbol ``'\\ud800'`` or a file name that
  was not UTF-8 gives) is escaped visibly, as ``\\ud800``; in the CSV so are control characters
  (newlines, NUL, ...) and the invisible bidirectional controls that reorder what is shown
  (U+202E ...), and a backslash is doubled, so that the escapes cannot be forged;
- a CSV cell that starts with ``=``, ``+``, ``-``, ``@``, a tab or a carriage return is prefixed
  with ``'`` (OWASP's advice against CSV injection: a spreadsheet would run it as a formula);
- each file is written to a temporary file next to it and moved into place (``os.replace``),
  so a crash never leaves half a file.

>>> cell("=HYPERLINK(\\"http://x\\")"), cell("a\\nb"), cell("\\ud800"), cell("-1+1")
('\\'=HYPERLINK("http://x")', 'a\\\\nb', '\\\\ud800', "'-1+1")
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import tempfile
import unicodedata
from pathlib import Path

from lib.homework import PARTS

__all__ = ["cell", "visible", "write_csv", "write_json"]

PART_KEYS = tuple(p.key for p in PARTS)
MAX_POINTS = {p.key: p.points for p in PARTS}
ERRORS_CHARS = 200  # the CSV's errors cell; the JSON has them whole
_FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")
_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t", "\\": "\\\\"}
# the bidirectional controls: they reorder the text around them when it is shown
_BIDI = frozenset("\u061c\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069")


def _escape(char: str) -> str:
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 \
        else f"\\U{code:08x}"


def visible(text, *, controls: bool = True) -> str:
    """``text`` (any value: str() of it) with what cannot be written or seen escaped: lone
    surrogates always; with ``controls``, also control characters and bidirectional controls,
    and backslashes doubled (so the result tells escapes from text)."""
    if not isinstance(text, str):
        try:
            text = str(text)
        except Exception:  # a foreign object's __str__: its type is enough
            text = f"<{type(text).__name__}>"
    out = []
    for char in text:
        code = ord(char)
        if 0xD800 <= code <= 0xDFFF:
            out.append(_escape(char))
        elif not controls:
            out.append(char)
        elif char in _NAMED:
            out.append(_NAMED[char])
        elif char in _BIDI or unicodedata.category(char) in ("Cc", "Cs"):
            out.append(_escape(char))
        else:
            out.append(char)
    return "".join(out)


def cell(text) -> str:
    """A CSV cell: :func:`visible`, and a leading formula character neutralised with ``'``."""
    text = visible(text)
    return "'" + text if text.startswith(_FORMULA_STARTS) else text


def _points(value) -> str:
    try:
        return f"{float(value):g}"
    except (TypeError, ValueError):
        return "0"


def _atomic_write(path: Path, data: bytes) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.",
                                         suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise


def write_csv(path: Path, records: list[dict], notice: str | None = None,
              parts: tuple | None = None) -> None:
    """One row per record: ``student``, the points of each part (``parts``: the assignment's
    keys, the homework's by default), ``total``, ``review`` (the undecided parts) and
    ``errors`` (short; ``notice`` first, when given)."""
    keys = tuple(parts) if parts else PART_KEYS
    table = io.StringIO(newline="")
    writer = csv.writer(table)
    writer.writerow(["student", *keys, "total", "review", "errors"])
    for record in records:
        parts = record.get("parts", {})
        errors = "; ".join(visible(e) for e in ([notice] if notice else [])
                           + list(record.get("errors", [])))
        if len(errors) > ERRORS_CHARS:
            errors = errors[:ERRORS_CHARS - 3] + "..."
        writer.writerow([cell(record.get("student", "")),
                         *(_points(parts.get(k, {}).get("points", 0)) for k in keys),
                         _points(record.get("total", 0)),
                         cell(" ".join(map(str, record.get("review", [])))), cell(errors)])
    _atomic_write(path, table.getvalue().encode("utf-8"))


def _json_safe(value):
    """Every string of ``value`` (keys too) encodable: lone surrogates escaped visibly."""
    if isinstance(value, str):
        return visible(value, controls=False)
    if isinstance(value, dict):
        return {_json_safe(str(k)): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)  # JSON has no NaN nor Infinity
    if value is None or isinstance(value, (bool, int, float)):
        return value
    return visible(value, controls=False)


def write_json(path: Path, records: list[dict], settings: dict, skipped=()) -> None:
    """``{"max_points", "settings", "skipped", "students": {student: record}}``: every record,
    under its student id (made unique with `` (2)``, `` (3)``... should two coincide)."""
    students: dict = {}
    for record in records:
        record = _json_safe(record)
        name, number = record.get("student", ""), 1
        while name in students:
            number += 1
            name = f"{record.get('student', '')} ({number})"
        students[name] = record
    document = {"max_points": MAX_POINTS, "settings": _json_safe(settings),
                "skipped": _json_safe(list(skipped)), "students": students}
    text = json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False, default=str)
    _atomic_write(path, (text + "\n").encode("utf-8"))
