"""Atomic file output: a file is either absent, the old version, or complete.

``check_output_file`` and ``check_output_dir`` are called before any computation, so that a bad
output path fails in one line before the work is done; ``safe_name`` makes file names from
aircraft names that can never leave the output folder.
"""

import os
import re
import signal
import tempfile
import threading
from contextlib import contextmanager
from pathlib import Path

from heliflight.errors import InputError, Interrupted


def _raise_interrupted(signum, frame):
    raise Interrupted(signum)


@contextmanager
def _terminate_as_interrupt():
    """While inside, SIGTERM raises Interrupted (like SIGINT raises KeyboardInterrupt), so that
    the cleanup below runs and no ``.part`` file is left behind."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_interrupted)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True
    return True


def remove_stale_parts(path) -> list[Path]:
    """Remove the ``.part`` files of ``path`` left by a writer that no longer runs (SIGKILL,
    power loss): their names carry the writer's process id. Returns those removed."""
    path = Path(path)
    removed = []
    pattern = re.compile(re.escape("." + path.name + ".") + r"(\d+)\.[^/]*\.part")
    try:
        candidates = list(path.parent.glob("." + glob_escape(path.name) + ".*.part"))
    except OSError:
        return removed
    for candidate in candidates:
        match = pattern.fullmatch(candidate.name)
        if match and int(match[1]) != os.getpid() and not _pid_alive(int(match[1])):
            try:
                candidate.unlink()
                removed.append(candidate)
            except OSError:
                pass
    return removed


def glob_escape(text: str) -> str:
    return re.sub(r"([*?\[])", r"[\1]", text)


def _umask() -> int:
    """The process's umask, read without changing it where Linux shows it (setting it to read it
    would race with other threads creating files)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write(path, write) -> Path:
    """Call ``write(tmp_path)`` to produce the file beside ``path``, then rename it into place.
    On any exception, SIGINT or SIGTERM the temporary ``.part`` file is removed; one left by a
    killed writer (SIGKILL) is removed by the next write of the same file. The file gets the
    permissions of a file the user creates (0666 less the umask), not mkstemp's private 0600."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_parts(path)
    with _terminate_as_interrupt():
        prefix = f".{path.name}.{os.getpid()}."
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=prefix, suffix=".part")
        os.close(fd)
        try:
            write(Path(tmp))
            os.chmod(tmp, 0o666 & ~_umask())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    return path


def atomic_write_text(path, text: str) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_text(text))


def safe_name(name: str) -> str:
    """A file-name stem from an aircraft name: letters, digits, '_', '-' and '.' only, no
    leading dot, lower case ("../../escaped/evil" -> "escaped_evil"); never empty."""
    stem = re.sub(r"[^a-z0-9_.-]+", "_", str(name).lower())
    stem = re.sub(r"\.{2,}", "_", stem).strip("._-")
    return stem[:100] or "aircraft"


def inside(folder, file_name: str) -> Path:
    """``folder / file_name``, refusing any name that would resolve outside ``folder``."""
    folder = Path(folder)
    path = folder / file_name
    if Path(file_name).name != file_name or path.resolve().parent != folder.resolve():
        raise InputError(f"output file name {file_name!r}: expected a plain name inside {folder}")
    return path


def _writable_dir(folder: Path, option: str) -> None:
    """Create ``folder`` (and its parents) if needed and check it is a writable directory."""
    if folder.exists() and not folder.is_dir():
        raise InputError(f"{option}: {folder} exists and is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(
            f"{option}: cannot create the folder {folder}: {error.strerror or error}"
        ) from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"{option}: the folder {folder} is not writable")


def check_output_dir(folder, option="--out") -> Path:
    """Check (before any computation) that files can be written into ``folder``."""
    folder = Path(folder)
    _writable_dir(folder, option)
    return folder


def check_output_file(path, option="--out") -> Path:
    """Check (before any computation) that ``path`` can be written: not a folder, its parent a
    writable folder (created if missing), and an existing file replaceable."""
    path = Path(path)
    if path.name in ("", ".", ".."):
        raise InputError(f"{option}: got {str(path)!r}, expected a file name")
    if path.is_dir():
        raise InputError(f"{option}: {path} is a folder, expected a file name")
    _writable_dir(path.parent, option)
    return path
