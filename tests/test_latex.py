"""derivation/latex.py: the LaTeX document of the derived equations (Padfield Appendix 3A)."""

import re
import shutil
import subprocess

import pytest

from derivation import latex

SECTIONS = (
    "3A.1 Inertial motion of the aircraft",
    "3A.2 Orientation: Euler angles",
    "3A.3 Gravity components",
    "3A.4 Blade element velocity and acceleration",
    "3A.5 Hub, hub-wind, no-feathering and tip-path planes",
)


@pytest.fixture(scope="module")
def tex_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("latex") / "heliflight_equations.tex"
    assert latex.main(["--out", str(out)]) == 0
    return out


def test_sections_tags_and_notation(tex_file):
    text = tex_file.read_text()
    for title in SECTIONS:
        assert f"\\section{{{title}}}" in text
    for sub in "12345":
        assert f"\\tag{{Padfield Sec. 3A.{sub}}}" in text
    # Every display carries a tag; no cse temporaries, no leftover placeholders or raw names.
    assert text.count("\\begin{equation*}") == text.count("\\tag{") > 20
    assert not re.search(r"tmp|\bx\d+\b|(?<!\\)_d?dot|^@", text, flags=re.M)
    for book in (
        r"\dot{u}",
        r"\ddot{\beta}",
        r"\dot{\Phi}",
        r"\dot{x}_{E}",
        r"I_{xz}",
        r"s_{\Omega}",
        r"\beta_{1c,\mathrm{NFP}} &= \beta_{1c} + \theta_{1s}",
        r"\beta_{1s,\mathrm{NFP}} &= \beta_{1s} - \theta_{1c}",
        r"\dot{u} &= - \left(q w - r v\right)",
    ):
        assert book in text
    assert "Conventions" in text and "anticlockwise" in text and "mirror image" in text


@pytest.mark.slow
def test_output_is_deterministic(tex_file):
    assert latex.document() == tex_file.read_text()


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex not installed")
def test_pdflatex_compiles(tex_file):
    run = ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", tex_file.name]
    result = subprocess.run(run, cwd=tex_file.parent, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout[-3000:]
    assert tex_file.with_suffix(".pdf").exists()
    assert "Overfull" not in tex_file.with_suffix(".log").read_text()
