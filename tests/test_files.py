"""Safe output (verify.files): no output path follows a symbolic link or writes into a system directory,
and a refusal comes before the first byte is written.

Three kinds of test: the checks and writers themselves; every command that writes, run on paths with a
link at the top, at a component, and at each fixed sub-path, where the tree beside it must be left
exactly as it was; and a scan of ``verify/`` showing that no module but ``verify/files.py`` writes a
file by any other means.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path

import pytest

from verify import files
from verify.cli import main
from verify.files import OutputPathError

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "models" / "ex-linear-param.toml"


def snapshot(top: Path) -> dict[str, str]:
    """Every entry under ``top``: a link's target, a file's bytes, a directory's mark (links not followed)."""
    out = {}
    for root, dirs, names in os.walk(top):
        for name in dirs + names:
            p = Path(root) / name
            rel = p.relative_to(top).as_posix()
            if p.is_symlink():
                out[rel] = "-> " + os.readlink(p)
            elif p.is_dir():
                out[rel] = "dir"
            else:
                out[rel] = p.read_bytes().hex()
    return out


@pytest.fixture
def victim(tmp_path: Path) -> Path:
    """A directory a link points to: nothing may be written into it."""
    v = tmp_path / "victim"
    v.mkdir()
    (v / "precious").write_text("precious", encoding="utf-8")
    return v


# ------------------------------------------------------------------ the checks
@pytest.mark.parametrize("path", ["/", "/etc", "/etc/x", "/usr/share/x", "/proc/self", "/var/lib/x", "/run/x"])
def test_system_directories_are_refused(path: str) -> None:
    with pytest.raises(OutputPathError, match="root directory|system directory"):
        files.check_output_dir(path, "--out")
    with pytest.raises(OutputPathError, match="root directory|system directory|names a directory"):
        files.check_plot(path + "/p.png" if path != "/" else "/", "--plot")


def test_var_tmp_is_allowed_and_dotdot_into_etc_is_not(tmp_path: Path) -> None:
    assert files.check_output_dir("/var/tmp/massera-check-test-out", "--out")
    up = os.path.relpath("/etc/x.png", tmp_path)
    old = os.getcwd()
    os.chdir(tmp_path)
    try:
        with pytest.raises(OutputPathError, match="system directory /etc"):
            files.check_plot(up)
    finally:
        os.chdir(old)


def test_a_link_at_any_component_is_refused(tmp_path: Path, victim: Path) -> None:
    (tmp_path / "lnk").symlink_to(victim)
    for path in ("lnk", "lnk/sub", "lnk/sub/deeper"):
        with pytest.raises(OutputPathError, match="symbolic link"):
            files.check_output_dir(tmp_path / path, "--report")
        with pytest.raises(OutputPathError, match="symbolic link"):
            files.check_output_file(tmp_path / path / "x.png", "--plot")
    (tmp_path / "plot.png").symlink_to(victim / "precious")
    with pytest.raises(OutputPathError, match="plot.png is a symbolic link"):
        files.check_plot(tmp_path / "plot.png")
    (tmp_path / "stem.pdf").symlink_to(victim / "precious")  # a stem writes stem.png and stem.pdf
    with pytest.raises(OutputPathError, match="stem.pdf is a symbolic link"):
        files.check_plot(tmp_path / "stem")
    assert snapshot(victim) == {"precious": b"precious".hex()}


def test_a_dangling_link_is_refused_too(tmp_path: Path) -> None:
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    (tmp_path / "dangling.png").symlink_to(tmp_path / "nowhere.png")
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.check_output_dir(tmp_path / "dangling", "--out")
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.check_plot(tmp_path / "dangling.png")
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.write_bytes(tmp_path / "dangling.png", b"PNG")
    assert not (tmp_path / "nowhere").exists() and not (tmp_path / "nowhere.png").exists()


def test_kinds_are_checked(tmp_path: Path) -> None:
    (tmp_path / "a-file").write_text("x", encoding="utf-8")
    (tmp_path / "a-dir").mkdir()
    os.mkfifo(tmp_path / "fifo.png")
    with pytest.raises(OutputPathError, match="is a file, not a directory"):
        files.check_output_dir(tmp_path / "a-file", "--report")
    with pytest.raises(OutputPathError, match="names a directory"):
        files.check_plot(tmp_path / "a-dir")
    with pytest.raises(OutputPathError, match="names a directory"):
        files.check_plot(f"{tmp_path}/new/")
    with pytest.raises(OutputPathError, match="FIFO"):
        files.check_plot(tmp_path / "fifo.png")
    with pytest.raises(OutputPathError, match="not a directory"):
        files.check_plot(tmp_path / "a-file" / "x.png")
    with pytest.raises(OutputPathError, match="empty"):
        files.check_plot("")
    assert files.check_plot(tmp_path / "new" / "sweep") == (tmp_path / "new" / "sweep.png",
                                                            tmp_path / "new" / "sweep.pdf")
    assert not (tmp_path / "new").exists(), "a check creates nothing"


def test_check_tree_checks_the_fixed_names_inside(tmp_path: Path, victim: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    files.check_tree(out, "--out", dirs=("figures",), files=("REPORT.md", "figures/blueprint.pdf"))
    (out / "figures").mkdir()
    (out / "figures" / "blueprint.pdf").symlink_to(victim / "precious")
    with pytest.raises(OutputPathError, match="blueprint.pdf is a symbolic link"):
        files.check_tree(out, "--out", dirs=("figures",), files=("REPORT.md", "figures/blueprint.pdf"))


# ------------------------------------------------------------------ the writers
def test_write_bytes_never_writes_through_a_link(tmp_path: Path, victim: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / "model.json").symlink_to(victim / "precious")
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.write_file(out, "model.json", "{}")
    # a link planted at a directory component after the checks ran: the writer opens each component
    # without following links, so the write is refused, not sent into the link's target
    (out / "figures").symlink_to(victim)
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.write_bytes(out / "figures" / "x.png", b"PNG")
    with pytest.raises(OutputPathError, match="symbolic link"):
        files.make_dir(out / "figures" / "sub")
    with pytest.raises(OutputPathError, match="not a directory"):
        files.fresh_dir(out, "model.json")
    assert snapshot(victim) == {"precious": b"precious".hex()}
    assert sorted(p.name for p in out.iterdir()) == ["figures", "model.json"], "no temporary file is left"


def test_write_bytes_creates_and_replaces(tmp_path: Path) -> None:
    target = tmp_path / "a" / "b" / "c.txt"
    assert files.write_bytes(target, "one") == target
    files.write_bytes(target, b"two")
    assert target.read_bytes() == b"two"
    assert oct(target.stat().st_mode & 0o777) == oct(0o644)
    assert sorted(p.name for p in target.parent.iterdir()) == ["c.txt"]


def test_move_tree_replaces_a_planted_link_without_touching_its_target(tmp_path: Path, victim: Path) -> None:
    out = tmp_path / "out"
    (out / "figures").mkdir(parents=True)
    (out / "figures" / "crawler.png").symlink_to(victim / "precious")
    drawn = tmp_path / "private" / "figures"
    drawn.mkdir(parents=True)
    (drawn / "crawler.png").write_bytes(b"PNG")
    files.move_tree(drawn, out / "figures")
    assert snapshot(victim) == {"precious": b"precious".hex()}
    assert not (out / "figures" / "crawler.png").is_symlink()
    assert (out / "figures" / "crawler.png").read_bytes() == b"PNG"


def test_fresh_dir_replaces_a_stale_build_directory_and_refuses_a_link(tmp_path: Path, victim: Path) -> None:
    (tmp_path / "build" / "stale").mkdir(parents=True)
    build = files.fresh_dir(tmp_path, "build")
    assert list(build.iterdir()) == [] and oct(build.stat().st_mode & 0o777) == oct(0o700)
    (tmp_path / "linked").symlink_to(victim)
    with pytest.raises(OutputPathError, match="not a directory"):
        files.fresh_dir(tmp_path, "linked")
    assert snapshot(victim) == {"precious": b"precious".hex()}


# ------------------------------------------------------------------ every command that writes
def _plant(top: Path, rel: str, victim: Path) -> None:
    """A link at ``top/rel`` to the victim (a directory for a directory name, its file otherwise)."""
    (top / rel).parent.mkdir(parents=True, exist_ok=True)
    (top / rel).symlink_to(victim if "." not in Path(rel).name or rel.startswith(".") else victim / "precious")


REPORT_CASES = [
    # (argv before the directory, option, the sub-path where the link is planted)
    *[([], "--out", rel) for rel in ("", "figures", ".pdflatex-build", "REPORT.md", "claims.json", "report.tex",
                                    "blueprint.html", "figures/blueprint.pdf", "report.pdf")],
    *[(["model", "paper:ex-linear"], "--report", rel) for rel in ("", "figures", ".pdflatex-build", "REPORT.md",
                                                                  "model.json", "report.tex", "report.log")],
    (["demo", "competent"], "--out", ""),
    (["demo", "competent"], "--out", "demo-competent-gait.gif"),
]


@pytest.mark.parametrize(("argv", "option", "rel"), REPORT_CASES,
                         ids=[f"{' '.join(a) or 'verify'}:{o}:{r or 'top'}" for a, o, r in REPORT_CASES])
def test_a_link_in_an_output_directory_is_refused_before_anything_is_written(
        tmp_path: Path, victim: Path, capsys, argv: list[str], option: str, rel: str) -> None:
    out = tmp_path / "out"
    if rel:
        out.mkdir()
        _plant(out, rel, victim)
    else:
        out.symlink_to(victim)
    before = snapshot(tmp_path)
    assert main([*argv, option, str(out), "--quiet"] if not argv else [*argv, option, str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("verify: error:") and err.count("\n") == 1 and "symbolic link" in err, err
    assert snapshot(tmp_path) == before, "something was written"


@pytest.mark.parametrize("command", ["sweep", "continue"])
@pytest.mark.parametrize("case", ["link", "stem-link", "component", "system", "dotdot", "directory"])
def test_plot_paths_are_refused_before_the_work(tmp_path: Path, victim: Path, capsys, command: str,
                                                case: str) -> None:
    plot = {"link": tmp_path / "p.png", "stem-link": tmp_path / "p", "component": tmp_path / "lnk" / "p.png",
            "system": Path("/etc/massera-check.png"), "directory": tmp_path,
            "dotdot": Path(os.path.relpath("/etc/massera-check.png", Path.cwd()))}[case]
    if case == "link":
        plot.symlink_to(victim / "precious")
    elif case == "stem-link":
        (tmp_path / "p.png").symlink_to(victim / "precious")
    elif case == "component":
        (tmp_path / "lnk").symlink_to(victim)
    param = "A=1:2:2" if command == "sweep" else "A=1:2"
    before = snapshot(tmp_path)
    assert main([command, str(MODEL), "--param", param, "--plot", str(plot)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("verify: error: --plot") and err.count("\n") == 1, err
    assert {"link": "symbolic link", "stem-link": "symbolic link", "component": "symbolic link",
            "system": "system directory /etc", "dotdot": "system directory /etc",
            "directory": "names a directory"}[case] in err
    assert snapshot(tmp_path) == before
    assert not Path("/etc/massera-check.png").exists()


def test_an_empty_plot_name_is_a_usage_error(capsys) -> None:
    with pytest.raises(SystemExit) as info:
        main(["sweep", str(MODEL), "--param", "A=1:2:2", "--plot", ""])
    assert info.value.code == 2 and "the file name is empty" in capsys.readouterr().err


def test_a_plot_is_written_to_a_safe_path(tmp_path: Path, capsys) -> None:
    assert main(["sweep", str(MODEL), "--param", "A=1:2:2", "--plot", str(tmp_path / "plots" / "sweep")]) == 0
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["sweep.pdf", "sweep.png"]
    assert (tmp_path / "plots" / "sweep.png").read_bytes().startswith(b"\x89PNG")


# ------------------------------------------------------------------ one module writes
#: calls that create or replace files or directories, by attribute name
WRITING_ATTRIBUTES = {"write_text", "write_bytes", "mkdir", "makedirs", "touch", "symlink_to", "hardlink_to",
                      "replace", "rename", "copy", "copy2", "copyfile", "copytree", "move", "mkdtemp", "mkstemp",
                      "savefig", "save"}

#: of those, the ones that write only as shutil's (``array.copy()`` is not a file copy)
SHUTIL_ONLY = {"copy", "copy2", "copyfile", "copytree", "move"}


def writing_calls(source: str) -> list[tuple[int, str]]:
    """The lines of ``source`` that write a file other than through verify.files: a writing attribute
    call (``x.savefig(...)`` or ``x.save(...)`` only when not into the in-memory ``buf``), ``open`` in a
    writing mode, or ``os.open`` of anything but os.devnull. A bare-name call (``write_bytes(...)``
    imported from verify.files) is not one of them."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Call):
            continue
        fn = node.func
        if isinstance(fn, ast.Attribute) and fn.attr in WRITING_ATTRIBUTES:
            owner = fn.value.id if isinstance(fn.value, ast.Name) else ""
            into_memory = fn.attr in ("savefig", "save") and node.args and isinstance(node.args[0], ast.Name) \
                and node.args[0].id == "buf"
            if owner == "files" or into_memory or (fn.attr == "replace" and owner not in ("os", "shutil")) \
                    or (fn.attr in SHUTIL_ONLY and owner != "shutil"):
                continue  # files.write_bytes(...), fig.savefig(buf), str.replace(...), array.copy()
            found.append((node.lineno, fn.attr))
        elif isinstance(fn, ast.Name) and fn.id == "open":
            mode = node.args[1] if len(node.args) > 1 else next((k.value for k in node.keywords if k.arg == "mode"), None)
            if isinstance(mode, ast.Constant) and any(c in str(mode.value) for c in "wax+"):
                found.append((node.lineno, "open"))
        elif isinstance(fn, ast.Attribute) and fn.attr == "open" and isinstance(fn.value, ast.Name) \
                and fn.value.id == "os":
            first = node.args[0] if node.args else None
            if not (isinstance(first, ast.Attribute) and first.attr == "devnull"):
                found.append((node.lineno, "os.open"))
    return found


def test_only_verify_files_writes() -> None:
    offenders = {}
    for path in sorted((ROOT / "verify").rglob("*.py")):
        if path.name == "files.py" and path.parent.name == "verify":
            continue
        calls = writing_calls(path.read_text(encoding="utf-8"))
        if calls:
            offenders[path.relative_to(ROOT).as_posix()] = calls
    assert not offenders, f"modules writing files other than through verify.files: {offenders}"


@pytest.mark.parametrize("source", [
    "p.write_text('x')", "fig.savefig(path)", "img.save(stem)", "os.replace(a, b)", "open(p, 'w')",
    "open(p, mode='ab')", "os.open(p, os.O_CREAT)", "Path(p).mkdir(parents=True)", "shutil.copy(a, b)",
])
def test_the_scan_sees_a_write(source: str) -> None:
    assert writing_calls(source), source


@pytest.mark.parametrize("source", ["files.write_bytes(p, b)", "fig.savefig(buf, format='png')", "s.replace('a', 'b')",
                                    "np.asarray(a).copy()",
                                    "open(p)", "open(p, 'rb')", "os.open(os.devnull, os.O_WRONLY)", "write_bytes(p, b)"])
def test_the_scan_lets_safe_calls_pass(source: str) -> None:
    assert not writing_calls(source), source


def test_prune_dir_removes_only_stale_regular_files(tmp_path) -> None:
    from verify.files import prune_dir

    d = tmp_path / "witnesses"
    d.mkdir()
    for name in ("eq.a.json", "eq.b.json", "notes.txt"):
        (d / name).write_text("{}")
    (d / "sub.json").mkdir()
    outside = tmp_path / "outside.json"
    outside.write_text("keep me")
    (d / "link.json").symlink_to(outside)
    assert prune_dir(d, {"eq.a.json"}, ".json") == ["eq.b.json"]
    assert sorted(p.name for p in d.iterdir()) == ["eq.a.json", "link.json", "notes.txt", "sub.json"]
    assert outside.read_text() == "keep me"
