"""The GitHub Actions workflows (.github/workflows/): each is valid against the workflow schema
(check-jsonschema and the schema it ships, offline; a broken one planted in a temporary folder
is rejected), and the book's publishes what README's build command makes."""

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

WORKFLOWS = sorted((ROOT / ".github" / "workflows").glob("*.yml"))
BOOK = ROOT / ".github" / "workflows" / "book.yml"
# the workflow schema, and the rule that every job has a timeout (a hung build would otherwise
# hold the Pages deployment for six hours)
SCHEMAS = ("vendor.github-workflows", "custom.github-workflows-require-timeout")


def lint(path: Path) -> subprocess.CompletedProcess:
    """check-jsonschema (requirements.txt) over one workflow with each of SCHEMAS: the first
    failure, else the last success."""
    checker = Path(sys.executable).parent / "check-jsonschema"
    for schema in SCHEMAS:
        result = subprocess.run([checker, "--builtin-schema", schema, path],
                                capture_output=True, text=True, timeout=120)
        if result.returncode != 0:
            break
    return result


def readme_build_command() -> str:
    """The command README's quick start gives for building the book."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("**Build the book**", 1)[1]
    return re.search(r"```bash\n(.+?)\n```", section, re.S)[1].strip()


def steps(workflow: dict) -> list[dict]:
    return [step for job in workflow["jobs"].values() for step in job["steps"]]


def test_there_is_a_book_workflow():
    assert BOOK in WORKFLOWS


@pytest.mark.parametrize("path", WORKFLOWS, ids=lambda path: path.name)
def test_every_workflow_is_valid(path):
    result = lint(path)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize("mistake, old, new", [
    ("a misspelt key", "    steps:\n", "    step:\n"),
    ("a permission that does not exist", "pages: write", "pages: publish"),
    ("a step that both runs and uses", "        run: python3 -m lib.tasks book\n",
     "        run: python3 -m lib.tasks book\n        uses: actions/cache@v4\n"),
    ("a job without a timeout", "    timeout-minutes: 60\n", ""),
])
def test_the_linter_rejects_a_broken_workflow(tmp_path, mistake, old, new):
    text = BOOK.read_text()
    assert text.count(old) == 1, mistake
    broken = tmp_path / "book.yml"
    broken.write_text(text.replace(old, new))
    assert lint(broken).returncode != 0, mistake


def test_the_book_workflow_builds_with_readmes_command_and_publishes_its_html():
    from lib.tasks import BUILD_COMMAND

    command = readme_build_command()
    assert command == "python3 -m lib.tasks book"
    workflow = yaml.safe_load(BOOK.read_text())
    triggers = workflow.get("on", workflow.get(True))  # YAML 1.1 reads a bare `on` as True
    assert triggers["push"]["branches"] == ["main"]
    build = [step for step in steps(workflow) if step.get("run") == command]
    assert len(build) == 1, "the book is built with README's command, once"
    assert build[0]["env"]["BOOK_REPOSITORY"] == "${{ github.repository }}"
    # what that command's `jupyter-book build .` writes (no --path-output) is what is uploaded
    assert BUILD_COMMAND[:2] == ["build", "."] and "--path-output" not in BUILD_COMMAND
    upload = [step for step in steps(workflow)
              if step.get("uses", "").startswith("actions/upload-pages-artifact@")]
    # both editions, as README builds them, side by side in the folder that is uploaded
    chinese = f"{command} --language zh_CN"
    assert [s["env"]["BOOK_REPOSITORY"] for s in steps(workflow) if s.get("run") == chinese] == [
        "${{ github.repository }}"]
    site = ".venv/bin/python -m lib.book.editions site"
    from lib.book.editions import SITE
    from lib.tasks import ROOT

    assert [step["with"]["path"] for step in upload] == [SITE.relative_to(ROOT).as_posix()]
    order = [step.get("uses", step.get("run", "")).partition("@")[0] for step in steps(workflow)]
    assert (order.index("actions/checkout") < order.index("actions/setup-python")
            < order.index(command) < order.index(chinese) < order.index(site)
            < order.index("actions/upload-pages-artifact") < order.index("actions/deploy-pages"))
    job = next(iter(workflow["jobs"].values()))
    assert job["permissions"]["pages"] == "write" and job["permissions"]["id-token"] == "write"
