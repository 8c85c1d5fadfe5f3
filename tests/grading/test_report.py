"""The grader's output files (lib.grading.report) are always written, whole and valid, whatever a
student put in the texts they hold: lone surrogates, control characters, bidirectional
overrides, spreadsheet formulas, very long strings — in ids, feedback and error texts."""

import csv
import json
import os

import pytest

from lib.grading import report

NASTY = ["\ud800", "a\udcffb", "\x00", "nul\x00inside", "\u202eevil.exe", "line\nbreak",
         "cr\rlf\r\n", "tab\tbed", "=HYPERLINK(\"http://evil\",\"click\")", "+1", "-1+1",
         "@SUM(A1:A9)", "\t=1", "\r=1", "back\\slash \\ud800", "\U0001f600 emoji",
         "x" * 10_000, "'quoted", "\"", ",", "", "\x1b[31mred", "\ufeffbom", "\u2028sep"]


def _record(student, feedback="", errors=(), points=1.0):
    parts = {k: {"verdict": "undecided" if k == "1d" else "wrong", "points": points,
                 "max_points": report.MAX_POINTS[k], "feedback": feedback,
                 "mistakes": [feedback]} for k in report.PART_KEYS}
    return {"student": student, "file": student + ".ipynb", "parts": parts,
            "total": points * len(parts), "max_total": 100, "review": ["1d"],
            "errors": list(errors), "elapsed": 1.0}


@pytest.fixture
def written(tmp_path):
    records = [_record(text, feedback=text, errors=[text, "cell 3: " + text])
               for text in NASTY] + [_record("plain")]
    report.write_csv(tmp_path / "g.csv", records, notice="WARNING: first")
    report.write_json(tmp_path / "g.json", records, {"isolation": False, "odd": "\ud800"},
                      skipped=["notes\udcff.txt: not a notebook"])
    return records, tmp_path


def test_the_csv_is_utf8_and_has_every_row(written):
    records, folder = written
    with open(folder / "g.csv", newline="", encoding="utf-8", errors="strict") as table:
        rows = list(csv.DictReader(table))
    assert len(rows) == len(records)
    assert [row["student"] for row in rows] == [report.cell(r["student"]) for r in records]
    for row in rows:
        assert row["total"] == "7" and row["review"] == "1d"
        assert row["errors"].startswith("WARNING: first")
        assert len(row["errors"]) <= report.ERRORS_CHARS


def test_no_csv_cell_is_a_formula_nor_hides_control_characters(written):
    _, folder = written
    with open(folder / "g.csv", newline="", encoding="utf-8") as table:
        for row in csv.reader(table):
            for value in row:
                assert not value.startswith(("=", "+", "-", "@", "\t", "\r")), value
                assert not any(ord(c) < 32 or 0xD800 <= ord(c) <= 0xDFFF or c == "\u202e"
                               for c in value), repr(value)


def test_escapes_are_visible_and_cannot_be_forged():
    assert report.cell("\ud800") == "\\ud800"
    assert report.cell("\\ud800") == "\\\\ud800"  # the text, not the escape
    assert report.cell("a\nb\x00") == "a\\nb\\x00"
    assert report.cell("\u202eabc") == "\\u202eabc"
    assert report.cell("=1+1") == "'=1+1" and report.cell("-1") == "'-1"
    assert report.cell("\t=1") == "\\t=1"  # escaped: no longer a formula
    assert report.cell("é ∂ θ̈") == "é ∂ θ̈"  # ordinary text stays as it is


def test_the_json_is_valid_utf8_and_complete(written):
    records, folder = written
    document = json.loads((folder / "g.json").read_bytes().decode("utf-8", errors="strict"))
    students = document["students"]
    assert len(students) == len(records)  # even where two ids coincide after escaping
    assert document["settings"] == {"isolation": False, "odd": "\\ud800"}
    assert document["skipped"] == ["notes\\udcff.txt: not a notebook"]
    assert students["\\ud800"]["parts"]["1a"]["feedback"] == "\\ud800"
    assert students["line\nbreak"]["errors"][0] == "line\nbreak"  # JSON escapes it itself
    assert students["x" * 10_000]["parts"]["2b"]["feedback"] == "x" * 10_000


def test_colliding_ids_are_kept_apart(tmp_path):
    report.write_json(tmp_path / "g.json", [_record("ann"), _record("ann")], {})
    assert list(json.loads((tmp_path / "g.json").read_text())["students"]) == ["ann",
                                                                               "ann (2)"]


def test_not_a_number_points_still_give_valid_files(tmp_path):
    record = _record("nan", points=float("nan"))
    report.write_json(tmp_path / "g.json", [record], {})
    report.write_csv(tmp_path / "g.csv", [record])
    assert json.loads((tmp_path / "g.json").read_text())["students"]["nan"]["total"] == "nan"


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "g.csv"
    target.write_text("the old grades\n")

    def crash(*args):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="disk full"):
        report.write_csv(target, [_record("ann")])
    assert target.read_text() == "the old grades\n"
    assert os.listdir(tmp_path) == ["g.csv"]


def test_the_csv_imports_as_a_moodle_grade_sheet(tmp_path):
    """What Moodle's CSV grade import (grade/import/csv) needs, as the page "Grading a class"
    describes it: a header row, one row per student with a unique identifier column to map to
    the username, email or ID number, and a numeric column per part and for the total (the
    review and errors columns are left unmapped, "Ignore")."""
    records = [_record("jdoe", points=2.0), _record("asmith", points=0.5)]
    report.write_csv(tmp_path / "g.csv", records)
    with open(tmp_path / "g.csv", newline="", encoding="utf-8") as table:
        rows = list(csv.reader(table))
    header, body = rows[0], rows[1:]
    assert header == ["student", *report.PART_KEYS, "total", "review", "errors"]
    assert [row[0] for row in body] == ["jdoe", "asmith"]  # one row each, the identifier
    for row in body:
        values = dict(zip(header, row, strict=True))
        parts = [float(values[k]) for k in report.PART_KEYS]
        assert float(values["total"]) == sum(parts)
