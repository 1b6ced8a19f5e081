"""The demo writes its report and plot; output files are written atomically."""

import pytest

from heliflight.files import atomic_write, atomic_write_text


@pytest.mark.slow
def test_demo_writes_report_and_plots_on_a_small_case(tmp_path):
    from heliflight.demo import run_demo

    paths = run_demo(tmp_path, "bo105", speeds=(0, 40, 80))
    report = (tmp_path / "report.md").read_text()
    assert "Bo105" in report and "Helisim" in report and "80 kt" in report
    for path in paths:
        assert path.is_file() and path.stat().st_size > 0
    for name in ("trim.png", "doublet.png", "bo105_eigenvalues.png"):
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG"


def test_an_interrupted_write_leaves_the_old_file_intact(tmp_path):
    path = atomic_write_text(tmp_path / "result.txt", "old")

    def crash(tmp):
        tmp.write_text("half-writ")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write(path, crash)
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["result.txt"]
