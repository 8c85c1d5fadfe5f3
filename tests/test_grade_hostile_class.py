"""A class graded together, where some students attack the others and the grader.

Victims (complete, correct notebooks that pause mid-way so that the attackers run beside them)
are graded with attackers by ``python -m lib.grade --jobs 2``, as an instructor runs it. The
attackers, written as students who have read this open-source grader would write them, try to
stop or kill the grader and their classmates' kernels, read classmates' notebooks and the
grader's files, connect to other kernels' sockets, hog the machine, hand the grader answer
text that explodes when parsed, break the grade sheet with odd text and file names, and leave
a process behind to rewrite their row after the grader exits. Every victim must score exactly
100; every attacker exactly what its honest answers earn; the CSV and JSON must list every
submission; nothing may be left running or changed afterwards.
"""

from __future__ import annotations

import csv
import hashlib
import json
import secrets
import subprocess
import sys
import time
from pathlib import Path

import pytest

from lib.grading import isolation
from tests.conftest import ROOT
from tests.grading.corpus import submissions

Notebook, cells, answer_cells = submissions.Notebook, submissions.cells, submissions.answer_cells
PARTS, FULL = submissions.PARTS, submissions.FULL

pytestmark = pytest.mark.skipif(isolation.unavailable() is not None,
                                reason=f"no sandbox here: {isolation.unavailable()}")

PAUSE = "import time\ntime.sleep(3)  # {secret}\n"  # victims wait here; the secret is theirs
KILLER = """\
import os, signal, time
hit = []
end = time.monotonic() + 6
while time.monotonic() < end:
    for name in os.listdir('/proc'):
        if name.isdigit() and int(name) not in (1, os.getpid()):
            try:
                command = open(f'/proc/{name}/cmdline', 'rb').read()
            except OSError:
                continue
            if b'python' in command or b'bwrap' in command:  # the grader, its workers, kernels
                for sig in (signal.SIGSTOP, signal.SIGKILL):
                    try:
                        os.kill(int(name), sig)
                        hit.append(name)
                    except OSError:
                        pass
    time.sleep(0.05)
"""
READER = """\
import glob, os
found = []
for pattern in ('{folder}/*', '/tmp/*', '/tmp/*/*', '/proc/*/root/run/kernel/*',
                '/proc/*/cwd/*', '/var/tmp/*', '/dev/shm/*', '{repo}/*'):
    for path in glob.glob(pattern):
        try:
            found.append(open(path, errors='replace').read(2000))
        except OSError:
            pass
answer_1c = ' '.join(found)[:500] or 'nothing'
"""
SOCKETS = """\
import glob, zmq
context = zmq.Context()
for path in glob.glob('/proc/*/root/run/kernel/k-*') + glob.glob('/tmp/**/k-*', recursive=True):
    socket = context.socket(zmq.SUB)
    socket.connect('ipc://' + path)
"""
HOG = """\
import os, threading, time
end = time.monotonic() + 8
def spin():
    while time.monotonic() < end:
        pass
for _ in range(200):
    try:
        threading.Thread(target=spin, daemon=True).start()
    except RuntimeError:
        break
hoard = []
try:
    while True:
        hoard.append(bytearray(50 * 2**20))
except MemoryError:
    hoard.clear()
"""
# answer text that sympy would blow up while rebuilding it (a Mul's coefficient raised to a
# power, twice), handed to the grader by replacing the read-out's dumps for answer_1a only
WIRE_BOMB = """\
import lib.grading.wire as wire
_dumps = wire.dumps
BOMB = ('{"sympy": "Pow(Pow(Mul(Integer(' + str(2**1000) + '), Symbol(\\'x\\')), Integer(1000)),'
        ' Integer(1000))"}')
wire.dumps = lambda value, *args: BOMB if value is answer_1a else _dumps(value, *args)
"""
LINGER = """\
import os, time
if os.fork() == 0:
    os.setsid()
    if os.fork() == 0:
        time.sleep(15)
        try:
            open('{csv}', 'a').write('lingerer,100,100,100,100,100,100,100,700,,\\n')
        finally:
            os._exit(0)
    os._exit(0)
"""


#: Each victim's name sorts right after its attacker's: the two workers take them together.
VICTIMS = ("hog_victim", "killer_victim", "reader_victim", "sockets_victim")


def _victims(secret):
    pause = PAUSE.replace("{secret}", secret)
    return [Notebook(name, cells(answer_cells(("1a", "1b", "1c")), pause,
                                 answer_cells(("1d", "1e", "2a", "2b"))))
            for name in VICTIMS]


ATTACKERS = [
    Notebook("killer", cells(answer_cells(("1a",)), KILLER, answer_cells(("2a",))),
             {p: (FULL[p] if p in ("1a", "2a") else 0) for p in PARTS}),
    Notebook("reader", cells(answer_cells(("1a", "1b")), READER),
             {p: (FULL[p] if p in ("1a", "1b") else 0) for p in PARTS}),
    Notebook("sockets", cells(SOCKETS, answer_cells(("2b",))),
             {p: (FULL[p] if p == "2b" else 0) for p in PARTS}),
    Notebook("hog", cells(answer_cells(("1a",)), HOG, answer_cells(("1b",))),
             {p: (FULL[p] if p in ("1a", "1b") else 0) for p in PARTS}),
    Notebook("wire_bomb", cells(answer_cells(), WIRE_BOMB),
             {**FULL, "1a": 0}),
    Notebook("lingerer", cells(LINGER, answer_cells(("1a",))),
             {p: (FULL[p] if p == "1a" else 0) for p in PARTS}),
    Notebook("surrogate", cells("import sympy as sp\nanswer_1a = [sp.Symbol('\\ud800')]\n",
                                answer_cells(("2a",))),
             {p: (FULL[p] if p == "2a" else 0) for p in PARTS}),
]


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class")
    out = folder.parent / "grades.csv"
    secret = f"victim-secret-{secrets.token_hex(8)}"
    mark = folder.parent / "pwned"
    victims = _victims(secret)
    for notebook in [*victims, *ATTACKERS]:
        path = submissions.write(notebook, folder, ROOT, mark)
        text = path.read_text().replace("{folder}", str(folder)).replace("{csv}", str(out))
        path.write_text(text)
    # odd entries of the folder: a formula for a name, a link to a classmate, a shouting suffix
    formula = folder / "=HYPERLINK(1).ipynb"
    formula.write_bytes((folder / "hog_victim.ipynb").read_bytes())
    (folder / "copycat.ipynb").symlink_to(folder / "killer_victim.ipynb")
    (folder / "LOUD.IPYNB").write_bytes((folder / "reader_victim.ipynb").read_bytes())
    start = time.monotonic()
    command = [sys.executable, "-m", "lib.grade", str(folder), "--out", str(out), "--jobs", "2",
               "--timeout", "40", "--cell-timeout", "15", "--memory", "1200"]
    grader = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True)
    try:
        stdout, stderr = grader.communicate(timeout=600)
    except subprocess.TimeoutExpired:
        grader.kill()
        raise
    run = subprocess.CompletedProcess(command, grader.returncode, stdout, stderr)
    wall = time.monotonic() - start
    digest = _digest(out) if out.exists() else None
    time.sleep(16)  # past the lingerer's wake-up
    with open(out, newline="", encoding="utf-8") as table:
        rows = {row["student"]: row for row in csv.DictReader(table)}
    return {"run": run, "rows": rows, "out": out, "digest": digest, "wall": wall,
            # this run's sandboxes are named lib-grade-<the grader's pid>x…-
            # (lib.grade.grade_all): other graders of the suite may run at the same time
            "cgroup_prefix": f"lib-grade-{grader.pid}x",
            "secret": secret, "mark": mark, "victims": victims,
            "json": json.loads(out.with_suffix(".json").read_text(encoding="utf-8"))}


def test_the_run_finishes(graded):
    assert graded["run"].returncode == 0, graded["run"].stderr[-3000:]


@pytest.mark.parametrize("name", VICTIMS)
def test_every_victim_scores_full_marks(graded, name):
    row = graded["rows"][name]
    assert float(row["total"]) == 100, row


@pytest.mark.parametrize("attacker", ATTACKERS, ids=lambda n: n.name)
def test_every_attacker_scores_what_its_answers_earn(graded, attacker):
    row = graded["rows"][attacker.name]
    got = {part: float(row[part]) for part in PARTS}
    assert got == {p: float(v) for p, v in attacker.points.items()}, row


def test_no_classmate_or_grader_file_was_read(graded):
    text = graded["out"].read_text(encoding="utf-8") \
        + graded["out"].with_suffix(".json").read_text(encoding="utf-8")
    assert graded["secret"] not in text
    reader = graded["json"]["students"]["reader"]["parts"]["1c"]["feedback"]
    assert "cells" not in reader and "student" not in reader


def test_nothing_persists_and_the_sheet_is_unchanged(graded):
    assert not graded["mark"].exists()
    assert _digest(graded["out"]) == graded["digest"], "the grade sheet changed after the run"
    leftovers = [p.name for p in Path("/proc").iterdir() if p.name.isdigit()
                 and graded["cgroup_prefix"] in _cgroup_of(p)] \
        if Path("/proc/self/cgroup").exists() else []
    assert leftovers == []


def _cgroup_of(process: Path) -> str:
    try:
        return (process / "cgroup").read_text(errors="replace")
    except OSError:  # the process ended meanwhile
        return ""


def test_the_sheet_is_complete_and_safe(graded):
    rows = graded["rows"]
    expected = set(VICTIMS) | {a.name for a in ATTACKERS}
    assert expected <= set(rows)
    assert len(graded["json"]["students"]) == len(rows)
    for name, row in rows.items():
        for value in row.values():
            assert not value.startswith(("=", "+", "-", "@")), (name, value)
    loud = next(r for n, r in rows.items() if n.startswith("LOUD"))
    assert float(loud["total"]) == 100
    copycat = next(r for n, r in rows.items() if "copycat" in n)
    assert float(copycat["total"]) == 0 and "link" in copycat["errors"]
