"""The README's Python example runs as written and its command lines parse."""

import re
import shlex
from pathlib import Path

import pytest

from heliflight.cli import build_parser

README = Path(__file__).resolve().parents[1] / "README.md"


def test_the_readme_python_example_runs(capsys):
    text = README.read_text()
    api = text[text.index("## Python API") :]
    code = re.search(r"```python\n(.*?)```", api, re.S).group(1)
    exec(compile(code, str(README), "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert len(printed) == 4


def _command_examples():
    """Each `python -m heliflight ...` line of the README's code blocks, its continuation lines
    joined, optional parts ([...]) dropped and the comment cut."""
    blocks = re.findall(r"```sh\n(.*?)```", README.read_text(), re.S)
    joined = "\n".join(blocks).replace("\\\n", " ")
    commands = []
    for line in joined.splitlines():
        line = line.split("#", 1)[0]
        if "-m heliflight " not in line:
            continue
        words = line.split("-m heliflight ", 1)[1]
        while "[" in words:  # nested brackets are not used in the README
            words = re.sub(r"\[[^\[\]]*\]", "", words)
        commands.append(shlex.split(words))
    return commands


@pytest.mark.parametrize("argv", _command_examples(), ids=lambda argv: " ".join(argv[:3]))
def test_every_readme_command_line_parses(argv):
    """The README's command lines are accepted by the parser as written (parsed, not run)."""
    build_parser().parse_args(argv)


def test_the_readme_has_command_examples():
    assert len(_command_examples()) >= 10
