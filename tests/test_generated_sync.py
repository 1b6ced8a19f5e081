"""generated/ stays in sync with derivation/: deterministic regeneration, hand edits caught,
out-of-date code refused at import.

One regeneration per test run (the session fixture ``regenerated`` of tests/conftest.py, a
subprocess under hash seed 1): it is compared byte for byte with the committed files, which is the
guarantee of `make check-generated`, so `make test` does not run that check again. The tests of
the check command and the Makefile target reuse it instead of regenerating."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

import heliflight
import heliflight.generated
from derivation import generate
from derivation.generate import compare
from derivation.source_hash import code_digest, derivation_sha256
from heliflight._sync import GeneratedCodeOutOfDate, check_generated
from tests.conftest import DERIVES, derived_functions, emitted_functions

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
GENERATED_FILES = sorted(p.name for p in GENERATED.glob("*.py"))


@pytest.mark.slow
def test_regeneration_is_byte_identical_under_another_hash_seed(regenerated):
    """The committed files come from `make generate` (a random hash seed); the regeneration ran
    under hash seed 1. The diff (empty when in sync) says what to regenerate."""
    diff = compare(GENERATED, regenerated)
    assert diff == [], "generated/ differs from its derivation: run `make generate`\n" + "".join(
        diff[:200]
    )


def test_every_generated_file_carries_the_banner():
    digest = derivation_sha256(ROOT / "derivation")
    for name in GENERATED_FILES:
        text = (GENERATED / name).read_text()
        assert text.startswith("# ====")
        assert "GENERATED FILE: DO NOT EDIT" in text.splitlines()[1]
        assert f"# Derivation sources sha256: {digest}" in text
        assert f"# sympy {sympy.__version__}" in text


@DERIVES
def test_every_emitted_function_lists_its_operation_count():
    """And the emitted functions are the derived ones (tests/test_emitted_vs_sympy.py is
    parametrised by the emitted list)."""
    emitted = emitted_functions()
    derived = [(m, f.name) for m, functions in derived_functions().items() for f in functions]
    assert sorted(emitted) == sorted(derived)
    for name, functions in derived_functions().items():
        text = (GENERATED / f"{name}.py").read_text()
        for function in functions:
            assert f"    {function.name!r}: " in text
            assert f"def {function.name}(" in text


@pytest.mark.slow
@pytest.mark.parametrize("name", GENERATED_FILES)
def test_a_hand_edit_to_any_generated_file_shows_in_the_comparison(tmp_path, regenerated, name):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    assert compare(copy, regenerated) == []
    target = copy / name
    target.write_text(target.read_text().replace("\n\n", "\n\n# a hand edit\n", 1))
    assert "-# a hand edit\n" in compare(copy, regenerated)


@pytest.fixture
def rendered(regenerated, monkeypatch):
    """derivation.generate.render replaced by the session's regeneration (read back from disk),
    so that main() --check runs its own comparison without deriving again."""
    files = {p.name: p.read_text() for p in regenerated.glob("*.py")}
    monkeypatch.setattr(generate, "render", lambda *args: dict(files))
    return files


@pytest.mark.slow
def test_the_check_command_fails_on_a_hand_edit_and_shows_the_diff(tmp_path, rendered, capsys):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    assert generate.main(["--check", "--out", str(copy)]) == 0
    assert "in sync" in capsys.readouterr().out
    target = copy / "axes.py"
    target.write_text(target.read_text().replace("\n\n", "\n\n# a hand edit\n", 1))
    assert generate.main(["--check", "--out", str(copy)]) == 1
    out = capsys.readouterr().out
    assert "-# a hand edit" in out and "make generate" in out
    assert target.read_text().count("# a hand edit") == 1  # --check never writes


@pytest.mark.slow
def test_the_generate_command_rewrites_a_hand_edit_and_removes_stray_files(tmp_path, rendered):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    (copy / "axes.py").write_text("# a hand edit\n")
    (copy / "stray.py").write_text("x = 1\n")
    assert generate.main(["--out", str(copy)]) == 0
    assert compare(copy, GENERATED) == []


@pytest.mark.slow
def test_a_missing_or_extra_generated_file_fails_the_comparison(tmp_path, regenerated):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    (copy / "stray.py").write_text("x = 1\n")
    assert "-x = 1\n" in compare(copy, regenerated)
    (copy / "stray.py").unlink()
    (copy / "axes.py").unlink()
    assert any(line.startswith("+++ regenerated/axes.py") for line in compare(copy, regenerated))


def _project_copy(tmp_path):
    copy = tmp_path / "project"
    copy.mkdir()
    for name in ("derivation", "generated"):
        shutil.copytree(ROOT / name, copy / name, ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("Makefile", "pyproject.toml"):
        shutil.copy2(ROOT / name, copy / name)
    # The project's environment, seen through links, with a set-up stamp newer than the copy.
    venv = copy / ".venv"
    venv.mkdir()
    for entry in (ROOT / ".venv").iterdir():
        if entry.name != ".installed":
            (venv / entry.name).symlink_to(entry)
    (venv / ".installed").touch()
    return copy


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
def test_make_check_generated_runs_the_check_command():
    """The target runs the command whose behaviour the tests above check (a dry run: no second
    regeneration)."""
    result = subprocess.run(
        ["make", "-n", "-s", "-C", str(ROOT), "check-generated"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 0, result.stderr
    commands = [line for line in result.stdout.splitlines() if "derivation.generate" in line]
    assert commands == [".venv/bin/python -m derivation.generate --check"]


def test_runtime_refuses_code_generated_from_other_sources(tmp_path):
    copy = _project_copy(tmp_path)
    check_generated(copy / "generated")  # in sync: no error
    source = copy / "derivation" / "axes.py"
    text = source.read_text()
    source.write_text(text + "\nAN_EDIT_TO_THE_DERIVATION = 1\n")
    with pytest.raises(GeneratedCodeOutOfDate, match="make generate"):
        check_generated(copy / "generated")
    source.write_text(text)
    check_generated(copy / "generated")  # the edit undone: in sync again


def test_comments_and_docstrings_do_not_change_the_source_hash(tmp_path):
    copy = _project_copy(tmp_path)
    before = derivation_sha256(copy / "derivation")
    source = copy / "derivation" / "axes.py"
    text = source.read_text()
    assert text.startswith('"""')
    edited = text.replace('"""', '"""A docstring typo. ', 1).replace("\n\n", "\n\n# a comment\n", 1)
    source.write_text(edited + "\n# a last comment\n")
    assert derivation_sha256(copy / "derivation") == before
    check_generated(copy / "generated")  # still in sync


def test_the_code_digest_sees_code_and_literals_but_not_comments_or_docstrings():
    base = code_digest(
        '"""Module."""\nx = 1  # one\n\n\ndef f(a):\n    """Doc."""\n    return "s"\n'
    )
    same = code_digest('"""Other."""\n# comment\nx = 1\n\ndef f(a):\n    return "s"\n')
    assert base == same
    for changed in (
        'x = 2\n\ndef f(a):\n    return "s"\n',
        'x = 1\n\ndef f(b):\n    return "s"\n',
        'x = 1\n\ndef f(a):\n    return "t"\n',
        'x = 1\n\ndef f(a):\n    return "s"\n"a string after code is code"\n',
    ):
        assert code_digest(changed) != base, changed


def test_the_digest_memo_never_changes_the_hash(tmp_path):
    """The runtime looks each file's code digest up by its bytes: with or without the memo, and
    after an edit, the hash is the one computed from scratch."""
    copy = _project_copy(tmp_path) / "derivation"
    fresh = derivation_sha256(copy, memo=False)
    assert derivation_sha256(copy) == fresh  # writes the memo
    assert derivation_sha256(copy) == fresh  # reads it
    source = copy / "axes.py"
    source.write_text(source.read_text() + "\nAN_EDIT = 1\n")
    assert derivation_sha256(copy) == derivation_sha256(copy, memo=False) != fresh


def test_runtime_skips_the_check_without_derivation_sources(tmp_path):
    copy = tmp_path / "site-packages" / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    check_generated(copy)  # an installed wheel has no derivation/ beside generated/


def test_the_numba_cache_is_keyed_by_the_runtime_and_generated_sources(tmp_path, monkeypatch):
    """A runtime loop inlines emitted functions; numba would not notice their change, so the
    cache folder must change with any source (heliflight._cache). Independent of the caller's
    NUMBA_CACHE_DIR and XDG_CACHE_HOME."""
    from numba.core import config

    from heliflight._cache import source_digest, use_keyed_cache

    runtime, emitted = tmp_path / "heliflight", tmp_path / "generated"
    runtime.mkdir()
    emitted.mkdir()
    (runtime / "loop.py").write_text("x = 1\n")
    (emitted / "rhs.py").write_text("y = 2\n")
    before = source_digest(runtime, emitted)
    (emitted / "rhs.py").write_text("y = 3\n")
    assert source_digest(runtime, emitted) != before

    monkeypatch.setattr(config, "CACHE_DIR", config.CACHE_DIR)  # restored afterwards
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    folder = use_keyed_cache(runtime, emitted)
    assert folder == tmp_path / "cache" / "heliflight" / "numba" / source_digest(runtime, emitted)
    assert folder.is_dir() and config.CACHE_DIR == str(folder)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    assert use_keyed_cache(runtime, emitted) is None  # the user's choice is left alone
    assert config.CACHE_DIR == str(folder)


@pytest.mark.slow
def test_importing_heliflight_points_numba_at_the_keyed_cache(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path)
    code = "import heliflight; from numba.core import config; print(config.CACHE_DIR)"
    result = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 0, result.stderr
    from heliflight._cache import source_digest

    digest = source_digest(
        Path(heliflight.__file__).parent, Path(heliflight.generated.__file__).parent
    )
    assert result.stdout.strip() == str(tmp_path / "heliflight" / "numba" / digest)


@pytest.mark.slow
def test_importing_heliflight_leaves_numba_unimported_and_keys_a_child_afresh(tmp_path):
    """`heliflight --help` and bad input need no numba (0.4-0.8 s): the keyed folder reaches numba
    through NUMBA_CACHE_DIR when it is imported later; a child process given the folder its
    parent's heliflight set (marked) recomputes its own key instead of taking it as the user's."""
    from heliflight._cache import MARK, source_digest

    inherited = str(tmp_path / "parents_folder")
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path), "NUMBA_CACHE_DIR": inherited}
    env[MARK] = inherited
    code = (
        "import sys, heliflight; print('numba' in sys.modules); "
        "from numba.core import config; print(config.CACHE_DIR)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 0, result.stderr
    digest = source_digest(
        Path(heliflight.__file__).parent, Path(heliflight.generated.__file__).parent
    )
    expected = str(tmp_path / "heliflight" / "numba" / digest)
    assert result.stdout.split() == ["False", expected]


@pytest.mark.slow
@pytest.mark.parametrize("python", ["python3.11", "python3.12", "python3.13"])
def test_the_source_hash_is_the_same_under_every_supported_python(python):
    """ast.dump's output differs between 3.11, 3.12 and 3.13; the hash's canonical form must not
    (the runtime may run under another Python than the one that generated)."""
    code = (
        "import importlib.util, sys; "
        "spec = importlib.util.spec_from_file_location('h', sys.argv[1]); "
        "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m); "
        "print(m.derivation_sha256(sys.argv[2], memo=False))"
    )
    executable = shutil.which(python)
    if executable is None:
        pytest.skip(f"{python} not installed")
    derivation = ROOT / "derivation"
    result = subprocess.run(
        [executable, "-c", code, str(derivation / "source_hash.py"), str(derivation)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    if result.returncode != 0:
        pytest.skip(f"{python} does not run here: {result.stderr.strip()[-200:]}")
    assert result.stdout.strip() == derivation_sha256(derivation, memo=False)


@pytest.mark.slow
def test_a_run_from_the_cache_gives_the_bytes_of_a_run_from_scratch(
    tmp_path, regenerated, monkeypatch
):
    """The session's regeneration derived every module into an empty cache; a check read back
    from that cache (no module derived: derive refuses) compares equal with the committed files,
    the source hash filled in; a cached entry edited by hand shows in the diff."""
    cache = tmp_path / "cache"
    shutil.copytree(regenerated.parent / "cache", cache)
    entries = sorted(p.name for p in cache.glob("*.py"))
    assert len(entries) == len(GENERATED_FILES) - 1  # all but __init__.py, which is not cached
    monkeypatch.setattr(generate, "_render_one", lambda *a: pytest.fail(f"derived {a[0]}"))
    files = generate.render(cache)
    assert files == {p.name: p.read_text() for p in regenerated.glob("*.py")}
    entry = next(cache.glob("axes-*.py"))
    entry.write_text(entry.read_text().replace("\n\n", "\n\n# a stale entry\n", 1))
    assert generate.render(cache)["axes.py"].count("# a stale entry") == 1


@pytest.mark.slow
def test_the_regeneration_saves_each_module_s_derivation_as_derived(regenerated):
    """The regeneration (tests/generate_saving.py around derivation.generate's main) left every
    emitted module's functions() pickled beside it, which tests/test_emitted_vs_sympy.py reads
    under `make test` instead of deriving again; read back, the quick modules' equal a fresh
    derivation here (names, arguments, stages and outputs: sympy's structural equality)."""
    import importlib
    import pickle

    folder = regenerated.parent / "functions"
    assert sorted(p.stem for p in folder.glob("*.pickle")) == sorted(generate.MODULES)
    for name in ("axes", "atmosphere", "controls", "quaternion", "fuselage", "empennage"):
        saved = pickle.loads((folder / f"{name}.pickle").read_bytes())
        fresh = importlib.import_module("derivation." + name).functions()
        assert saved == tuple(fresh), name


def _derivation_copy(tmp_path):
    copy = tmp_path / "derivation"
    shutil.copytree(ROOT / "derivation", copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


def test_the_cache_key_follows_every_import_and_every_byte(tmp_path):
    """A file's key changes with any byte (a comment too) of any derivation module it imports,
    directly or not, and with the generator; not with a module it does not import."""
    from derivation.cache import TextCache, imported_modules

    assert imported_modules(
        "import derivation.a\nfrom derivation import b, c as d\nfrom derivation.e import f\n"
        "from . import g\nfrom .h import i\nimport sympy\n\n"
        "def k():\n    from derivation import m\n"
    ) == {"a", "b", "c", "e", "g", "h", "m"}
    copy = _derivation_copy(tmp_path)
    keys = lambda: {  # noqa: E731
        name: TextCache(tmp_path / "c", copy, "derivation/generate.py").key(writers)
        for name, writers in generate.WRITERS.items()
    }
    before = keys()
    cache = TextCache(tmp_path / "c", copy, "derivation/generate.py")
    # Files made from the same sources share a key (blade_element.py and aircraft.py import each
    # other); their cache entries are still distinct, being named by the file.
    paths = {cache._path(f, writers) for f, writers in generate.WRITERS.items()}
    assert len(paths) == len(generate.WRITERS)
    assert "axes" in cache.sources(("rotor", "emit")) and "rotor" in cache.sources(("aircraft",))
    assert "aircraft" not in cache.sources(("rotor", "emit"))
    for name, expect_changed in (("axes", "rotor.py"), ("turbulence", "turbulence.py")):
        source = copy / f"{name}.py"
        text = source.read_text()
        source.write_text(text + "\n# a comment\n")
        after = keys()
        changed = {f for f in before if after[f] != before[f]}
        assert expect_changed in changed
        for f, writers in generate.WRITERS.items():
            assert (f in changed) == (name in cache.sources(writers)), (name, f)
        source.write_text(text)
    assert keys() == before
    (copy / "generate.py").write_text((copy / "generate.py").read_text() + "\n# edit\n")
    assert all(k != before[f] for f, k in keys().items())
