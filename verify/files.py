"""Safe output: every file ``verify`` writes (reports, figures, plots, the PDF's build directory) goes
through this module, which never follows a symbolic link and never writes into a system directory.

Two steps, so that a refusal comes before the first byte is written:

* **check** (:func:`check_output_dir`, :func:`check_output_file`, :func:`check_tree`): the path as
  given must not be empty, ``/`` or inside a system directory (as given and as resolved), no existing
  component of it may be a symbolic link, and what exists must be of the right kind (a directory, a
  regular file). The CLI checks every path a command will write, and the fixed names inside an
  output directory, before any work.
* **write** (:func:`make_dir`, :func:`write_file`, :func:`write_bytes`, :func:`move_tree`): directories
  are opened one component at a time with ``O_NOFOLLOW`` (a link planted after the check is still
  refused), each file is written to a fresh temporary name in its directory and renamed over the target
  with :func:`os.replace`, which replaces, never follows, a link at the target.

A leaf module: it imports nothing of the project but the error tree.
"""

from __future__ import annotations

import errno
import os
import secrets
import shutil
import stat
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from proofs_check.errors import MasseraCheckError

#: directories no output is ever written into (a typo such as ``--report /`` or ``--plot /etc/x.png``
#: must not scatter files there); /var/tmp is the one writable place under /var
SYSTEM_DIRS = ("/etc", "/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/boot", "/dev", "/proc", "/sys",
               "/var", "/run")
ALLOWED_UNDER_SYSTEM = ("/var/tmp",)
#: the file endings a plot may have; a bare stem writes both
PLOT_SUFFIXES = (".png", ".pdf")

_DIR_FLAGS = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0)
_LINK_FIX = "remove the link, or give the path it points to"


class OutputPathError(MasseraCheckError):
    """An output path (--out, --report, --plot) or a file inside it cannot be written safely."""

    fix = "give a path of your own without links, e.g. --report reports/my-model"


def _inside(path: str, top: str) -> bool:
    return path == top or path.startswith(top.rstrip("/") + "/")


def _fix(option: str) -> str:
    """The fix a refusal names: a path of the user's own, in the form the option takes."""
    example = {"--plot": "--plot plots/sweep.png", "--out": "--out reports"}.get(option, f"{option} reports/my-model")
    return f"give a path of your own without links, e.g. {example}"


def _refuse(message: str, option: str, fix: str | None = None) -> OutputPathError:
    return OutputPathError(message, fix=fix or _fix(option))


def _refuse_system(text: str, option: str, shown: str, *, resolved: bool) -> None:
    """Refuse ``/`` and the system directories, for the path as given (made absolute) or, with
    ``resolved``, with its links followed (``/bin`` is a link to /usr/bin)."""
    for candidate in (os.path.realpath(text) if resolved else os.path.abspath(text),):
        if candidate == "/":
            raise _refuse(f"{option} {shown}: refusing to write into the root directory /", option)
        for top in SYSTEM_DIRS:
            if _inside(candidate, top) and not any(_inside(candidate, ok) for ok in ALLOWED_UNDER_SYSTEM):
                raise _refuse(f"{option} {shown}: refusing to write into the system directory {top}", option)


def _prefixes(path: Path) -> Iterator[Path]:
    """The path's components as typed, shortest first: ``a/b/c`` -> a, a/b, a/b/c (absolute: from
    below /). The current directory of a relative path is the user's own, not a component."""
    parts = path.parts
    start = 1 if path.is_absolute() else 0
    for i in range(start, len(parts)):
        yield Path(*parts[: i + 1])


def _refuse_links(path: Path, option: str, shown: str) -> None:
    """No existing component of ``path`` may be a symbolic link; the first missing one ends the walk."""
    for prefix in _prefixes(path):
        if prefix.name == "..":
            continue  # '..' is never a link itself; where it leads is judged by the system-directory rule
        try:
            st = os.lstat(prefix)
        except FileNotFoundError:
            return
        except OSError as exc:
            raise _refuse(f"{option} {shown}: cannot use {prefix} ({exc.strerror or exc})", option) from None
        if stat.S_ISLNK(st.st_mode):
            raise _refuse(f"{option} {shown}: {prefix} is a symbolic link: refusing to write through it", option,
                          _LINK_FIX)
        if prefix != path and not stat.S_ISDIR(st.st_mode):
            raise _refuse(f"{option} {shown}: {prefix} exists and is not a directory", option)


def _kind(mode: int) -> str:
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISREG(mode):
        return "a file"
    if stat.S_ISDIR(mode):
        return "a directory"
    return "not a regular file"


def check_output_dir(path: Path | str, option: str, *, shown: str | None = None) -> Path:
    """Refuse an output directory that is empty, ``/``, in a system directory, reached through a
    symbolic link, or an existing non-directory. Creates nothing; returns the path. ``shown``: the
    path the user typed, when ``path`` is derived from it (a file's directory, a fixed sub-path)."""
    text = os.fspath(path)
    shown = text if shown is None else shown
    if not str(text).strip():
        raise _refuse(f"{option}: the directory name is empty", option)
    _refuse_system(text, option, shown, resolved=False)
    _refuse_links(Path(text), option, shown)
    _refuse_system(text, option, shown, resolved=True)
    try:
        st = os.stat(text)
    except FileNotFoundError:
        return Path(path)
    except OSError as exc:
        raise _refuse(f"cannot use '{shown}' ({option}): {exc.strerror or exc}", option) from None
    if not stat.S_ISDIR(st.st_mode):
        raise _refuse(f"{option} {shown}: {text} exists and is {_kind(st.st_mode)}, not a directory"
                      if shown != text else f"{option} {text}: exists and is {_kind(st.st_mode)}, not a directory",
                      option)
    return Path(path)


def check_output_file(path: Path | str, option: str, *, shown: str | None = None) -> Path:
    """Refuse an output file that is empty, names a directory, is a symbolic link or an existing
    non-regular file, or lies in a directory :func:`check_output_dir` refuses. Returns the path."""
    text = os.fspath(path)
    shown = text if shown is None else shown
    if not str(text).strip():
        raise _refuse(f"{option}: the file name is empty", option)
    if text.endswith("/") or Path(text).name in ("", ".", ".."):
        raise _refuse(f"{option} {shown}: names a directory, not a file", option)
    target = Path(text)
    _refuse_system(text, option, shown, resolved=False)
    _refuse_links(target, option, shown)
    _refuse_system(text, option, shown, resolved=True)
    check_output_dir(target.parent, option, shown=shown)
    try:
        st = os.lstat(target)
    except FileNotFoundError:
        return target
    if not stat.S_ISREG(st.st_mode):
        raise _refuse(f"{option} {shown}: {text} exists and is {_kind(st.st_mode)}, not a regular file"
                      if shown != text else f"{option} {text}: exists and is {_kind(st.st_mode)}, not a regular file",
                      option)
    return target


def plot_paths(path: Path | str) -> tuple[Path, ...]:
    """The files ``--plot PATH`` writes: PATH itself for a .png or .pdf, else PATH.png and PATH.pdf."""
    path = Path(path)
    if path.suffix.lower() in PLOT_SUFFIXES:
        return (path,)
    return tuple(path.with_name(path.name + ext) for ext in PLOT_SUFFIXES)


def check_plot(path: Path | str, option: str = "--plot") -> tuple[Path, ...]:
    """Check every file ``--plot PATH`` will write (:func:`plot_paths`) before any work; returns them."""
    text = os.fspath(path)
    if not text.strip():
        raise _refuse(f"{option}: the file name is empty", option)
    if text.endswith("/") or os.path.isdir(text):
        raise _refuse(f"{option} {text}: names a directory, not a file", option)
    return tuple(check_output_file(p, option, shown=text) for p in plot_paths(text))


def check_tree(top: Path | str, option: str, *, dirs: Iterable[str] = (), files: Iterable[str] = ()) -> Path:
    """Check an output directory and the fixed names a command writes inside it: each of ``dirs``
    (relative paths) must be absent or a real directory, each of ``files`` absent or a regular file,
    none of them a link. Run before any work, so nothing is written when one is refused."""
    top = check_output_dir(top, option)
    for rel in dirs:
        check_output_dir(top / rel, option, shown=os.fspath(top))
    for rel in files:
        check_output_file(top / rel, option, shown=os.fspath(top))
    return top


# ------------------------------------------------------------------------------------------- writing
def _open_dir(path: Path, *, create: bool) -> int:
    """A descriptor of directory ``path``, opened one component at a time without following a link
    (created with ``create``); the caller closes it."""
    path = Path(path)
    fd = os.open("/" if path.is_absolute() else ".", _DIR_FLAGS)
    try:
        for part in path.parts[1:] if path.is_absolute() else path.parts:
            try:
                nxt = os.open(part, _DIR_FLAGS, dir_fd=fd)
            except FileNotFoundError:
                if not create:
                    raise
                try:
                    os.mkdir(part, 0o755, dir_fd=fd)
                except FileExistsError:
                    pass  # made meanwhile: opened (and judged) below
                nxt = os.open(part, _DIR_FLAGS, dir_fd=fd)
            except OSError as exc:
                if exc.errno in (errno.ELOOP, errno.ENOTDIR):
                    what = ("is a symbolic link: refusing to write through it"
                            if _is_link(part, fd) else "exists and is not a directory")
                    raise OutputPathError(f"{path}: the component {part!r} {what}", fix=_LINK_FIX) from None
                raise
            os.close(fd)
            fd = nxt
    except BaseException:
        os.close(fd)
        raise
    return fd


def _is_link(name: str, dir_fd: int) -> bool:
    try:
        return stat.S_ISLNK(os.stat(name, dir_fd=dir_fd, follow_symlinks=False).st_mode)
    except OSError:
        return False


def make_dir(path: Path | str) -> Path:
    """``mkdir -p path``, refusing a symbolic link or a non-directory at any component."""
    os.close(_open_dir(Path(path), create=True))
    return Path(path)


def _write_at(dir_fd: int, name: str, payload: bytes, shown: Path) -> None:
    try:
        st = os.stat(name, dir_fd=dir_fd, follow_symlinks=False)
    except FileNotFoundError:
        st = None
    if st is not None and stat.S_ISLNK(st.st_mode):
        raise OutputPathError(f"{shown} is a symbolic link: refusing to write through it", fix=_LINK_FIX)
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise OutputPathError(f"{shown} is a directory: cannot write the file {name} there")
    tmp = f".{name}.{secrets.token_hex(6)}.tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0), 0o600,
                 dir_fd=dir_fd)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(payload)
            os.fchmod(fh.fileno(), 0o644)
        os.replace(tmp, name, src_dir_fd=dir_fd, dst_dir_fd=dir_fd)
    except BaseException:
        try:
            os.unlink(tmp, dir_fd=dir_fd)
        except FileNotFoundError:
            pass
        raise


def write_bytes(path: Path | str, data: str | bytes) -> Path:
    """Create or replace the file ``path`` with ``data`` (text as UTF-8), its directory made as by
    :func:`make_dir`; a link at the target is refused, one at any directory component too."""
    path = Path(path)
    assert path.name not in ("", ".", ".."), path
    payload = data.encode("utf-8") if isinstance(data, str) else data
    fd = _open_dir(path.parent, create=True)
    try:
        _write_at(fd, path.name, payload, path)
    finally:
        os.close(fd)
    return path


def write_file(directory: Path | str, name: str, data: str | bytes) -> Path:
    """Create or replace ``directory/name`` (``name`` one path component: nothing is written outside
    ``directory``); see :func:`write_bytes`."""
    assert name and "/" not in name and name not in (".", ".."), name
    return write_bytes(Path(directory) / name, data)


def move_file(src: Path | str, directory: Path | str, name: str | None = None) -> Path:
    """Rename the file ``src`` (in a private directory) to ``directory/name`` (default: its own name),
    replacing, never following, a link that stands at the target; ``directory`` is opened as by
    :func:`make_dir`."""
    name = Path(src).name if name is None else name
    assert name and "/" not in name and name not in (".", ".."), name
    fd = _open_dir(Path(directory), create=True)
    try:
        os.replace(src, name, dst_dir_fd=fd)
    finally:
        os.close(fd)
    return Path(directory) / name


def move_tree(src: Path, dst: Path) -> None:
    """Move the files drawn into the private ``src`` into ``dst`` (same layout). Directories of
    ``dst`` are opened without following a link; each file is renamed over its target, so a link
    planted at a file's name is replaced, its target untouched."""
    for root, _dirs, names in os.walk(src):
        rel = Path(root).relative_to(src)
        fd = _open_dir(Path(dst) / rel, create=True)
        try:
            for name in names:
                os.replace(Path(root) / name, name, dst_dir_fd=fd)
        finally:
            os.close(fd)


def prune_dir(directory: Path | str, keep: set[str], suffix: str) -> list[str]:
    """Remove the regular files of ``directory`` whose names end in ``suffix`` and are not in ``keep`` (the
    files a run no longer writes, e.g. the witnesses of a claim that has none now); returns their names.
    The directory is opened without following a link, and a link or a directory among its entries is
    left alone."""
    fd = _open_dir(Path(directory), create=True)
    removed = []
    try:
        for name in sorted(os.listdir(fd)):
            if not name.endswith(suffix) or name in keep:
                continue
            st = os.stat(name, dir_fd=fd, follow_symlinks=False)
            if stat.S_ISREG(st.st_mode):
                os.unlink(name, dir_fd=fd)
                removed.append(name)
    finally:
        os.close(fd)
    return removed


def fresh_dir(parent: Path | str, name: str) -> Path:
    """``parent/name`` as a new empty directory of mode 0700 (one left by an interrupted run is
    removed first; :func:`shutil.rmtree` never follows a link out of it); a link or a file there is
    refused. For a tool's build directory whose name must be fixed (pdfTeX hashes the output path)."""
    assert name and "/" not in name and name not in (".", ".."), name
    fd = _open_dir(Path(parent), create=True)
    try:
        try:
            st = os.stat(name, dir_fd=fd, follow_symlinks=False)
        except FileNotFoundError:
            st = None
        if st is not None and not stat.S_ISDIR(st.st_mode):
            raise OutputPathError(f"{Path(parent) / name} exists and is not a directory: refusing to use it",
                                  fix="remove it")
        if st is not None:
            shutil.rmtree(name, dir_fd=fd)
        os.mkdir(name, 0o700, dir_fd=fd)
    finally:
        os.close(fd)
    return Path(parent) / name


@contextmanager
def private_dir(parent: Path | str) -> Iterator[Path]:
    """A fresh directory (mode 0700, unpredictable name) inside ``parent``, removed afterwards: figures
    are drawn there, where nobody can have planted a link, and then moved into place (:func:`move_tree`)."""
    make_dir(parent)
    path = Path(tempfile.mkdtemp(dir=parent, prefix=".verify-"))
    try:
        yield path
    finally:
        shutil.rmtree(path, ignore_errors=True)
