"""Run LAMMPS with the axisph plugin: the ``lmp`` executable as a subprocess
(:func:`run_lammps`), or a ``lammps.lammps`` instance in this process (:func:`launch`).

This module imports only the standard library: the ``lammps.plugins`` entry point
(:func:`plugin_dir`) imports the package whenever ``lmp`` or ``import lammps`` starts.
"""

from __future__ import annotations

import contextlib
import ctypes
import datetime
import importlib.metadata
import importlib.util
import io
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable, NamedTuple, TextIO, Union

from ._elf import ElfError, SharedObject

if TYPE_CHECKING:
    import lammps

PathLike = Union[str, os.PathLike]

PLUGIN_NAME = "axisphplugin.so"
STYLES = (("pair", "axisph"), ("fix", "axisph"))
VERSION_SYMBOL = "axisph_lammps_version"
LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


class AxisphLoadError(RuntimeError):
    """The plugin could not be found, is incompatible, or registered no styles."""


def plugin_dir() -> str:
    """Directory that holds the plugin library (the ``lammps.plugins`` entry point)."""
    return str(Path(__file__).resolve().parent)


def plugin_path() -> Path:
    """Path of the plugin library; ``AXISPH_PLUGIN`` overrides the installed one."""
    override = os.environ.get("AXISPH_PLUGIN")
    return Path(override) if override else Path(plugin_dir()) / PLUGIN_NAME


class Loop(NamedTuple):
    """One ``Loop time of ...`` line of LAMMPS: a ``run`` or ``minimize``."""

    seconds: float
    procs: int
    steps: int
    atoms: int


def parse_loops(output: str) -> list[Loop]:
    """Every ``Loop time of`` line of a LAMMPS output or log, in order."""
    return [Loop(float(s), int(p), int(n), int(a)) for s, p, n, a in LOOP.findall(output)]


@dataclass
class RunResult:
    """Outcome of one LAMMPS run.

    Attributes
    ----------
    returncode
        Exit status of ``lmp`` (or ``mpirun``).
    output
        Everything LAMMPS printed (stdout and stderr).
    wall
        Wall time of the run in seconds.
    loop_time
        The sum of the ``Loop time of`` values: the time LAMMPS spent in its runs.
    """

    returncode: int
    output: str
    wall: float
    loop_time: float

    @property
    def error(self) -> str | None:
        """The first ``ERROR`` line LAMMPS printed, or None."""
        for line in self.output.splitlines():
            if "ERROR" in line:
                return line.strip()
        return None

    @property
    def ok(self) -> bool:
        """True if LAMMPS exited with status 0 and printed no ``ERROR`` line."""
        return self.returncode == 0 and self.error is None

    @property
    def loops(self) -> list[Loop]:
        """The ``Loop time of`` lines of the run, in order."""
        return parse_loops(self.output)


def lmp_executable() -> str:
    """The wheel's ``lmp`` launcher (it sets the plugin and MPI library paths)."""
    exe = shutil.which("lmp")
    if exe is None:
        raise FileNotFoundError("lmp not found on PATH: pip install 'lammps[mpi]'")
    return exe


def lammps_binary() -> Path:
    """The LAMMPS executable inside the wheel (``site-packages/lammps/lmp``), which does not
    read entry points; found without importing ``lammps``."""
    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError("the lammps package is not installed: pip install 'lammps[mpi]'")
    exe = Path(next(iter(spec.submodule_search_locations))) / "lmp"
    if not exe.is_file():
        raise FileNotFoundError(f"no LAMMPS executable in the lammps package: {exe}")
    return exe


def mpi_library_dir() -> Path | None:
    """Directory of the ``mpich`` wheel's ``libmpi.so``, or None without that wheel."""
    try:
        files = importlib.metadata.files("mpich") or []
    except importlib.metadata.PackageNotFoundError:
        return None
    for f in files:
        if f.name.startswith("libmpi.so"):
            return Path(os.path.normpath(f.locate())).parent
    return None


def plugin_environment(plugin: PathLike) -> dict[str, str]:
    """Environment for :func:`lammps_binary` with only the plugin in directory ``plugin``.

    ``LAMMPS_PLUGIN_PATH`` is that directory alone; the MPICH library directory is
    appended to ``LD_LIBRARY_PATH`` (the wheel's ``lmp`` launcher does both itself,
    with the installed plugin).
    """
    folder = Path(plugin)
    if folder.is_file():
        folder = folder.parent
    if not (folder / PLUGIN_NAME).is_file():
        raise FileNotFoundError(f"no {PLUGIN_NAME} in {folder}")
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(folder.resolve()))
    mpi = mpi_library_dir()
    if mpi is not None:
        env["LD_LIBRARY_PATH"] = ":".join(filter(None, [env.get("LD_LIBRARY_PATH", ""),
                                                        str(mpi)]))
    return env


@contextlib.contextmanager
def _private_copy(deck: Path, where: Path) -> Iterator[Path]:
    """A copy of ``deck`` in folder ``where``: LAMMPS reads its input while it runs, so that
    editing the deck meanwhile cannot change a run in progress."""
    with tempfile.NamedTemporaryFile("w", prefix=f".{deck.name}.", dir=where,
                                     delete=False) as copy:
        copy.write(deck.read_text())
    try:
        yield Path(copy.name)
    finally:
        os.unlink(copy.name)


@contextlib.contextmanager
def _open_log(log: PathLike | TextIO | None) -> Iterator[TextIO | None]:
    if log is None or isinstance(log, io.IOBase):
        yield log
    else:
        with open(log, "w") as fh:
            yield fh


def _kill(proc: subprocess.Popen, expired: threading.Event | None = None) -> None:
    """Kill the process group of ``proc`` (mpirun and its ranks)."""
    if expired is not None:
        expired.set()
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)


def run_lammps(
    deck: PathLike,
    variables: dict[str, object] | None = None,
    nprocs: int = 1,
    cwd: PathLike | None = None,
    extra_args: Sequence[str] = (),
    timeout: float | None = 3600.0,
    log: PathLike | TextIO | None = None,
    on_line: Callable[[str], None] | None = None,
    plugin: PathLike | None = None,
    wrapper: Sequence[str] = (),
) -> RunResult:
    """Run ``lmp -in deck -var name value ...``, serially or under ``mpirun -np``.

    The output is read line by line while LAMMPS runs.

    Parameters
    ----------
    deck
        Input script; relative paths are taken from ``cwd``. A private copy of it is run.
    variables
        Index-style variables passed with ``-var``.
    nprocs
        Number of MPI ranks (MPICH ``mpirun`` from the ``mpich`` wheel).
    cwd
        Working directory of the run (default: the current one).
    extra_args
        More command-line arguments of LAMMPS.
    timeout
        Seconds after which the run is killed and ``subprocess.TimeoutExpired`` raised;
        None waits for ever.
    log
        File (a path, relative to the current directory and truncated, or an open text
        stream) that receives every line of the output as it arrives, flushed line by line.
    on_line
        Called with every line of the output (newline included) as it arrives.
    plugin
        Directory of a build of the plugin (or its ``axisphplugin.so``): run the wheel's
        LAMMPS binary with only that plugin on ``LAMMPS_PLUGIN_PATH`` instead of the
        installed one (default: the environment variable ``AXISPH_PLUGIN``, if set).
    wrapper
        Command put in front of LAMMPS on every rank (``perf record ...``,
        ``/usr/bin/time -v``).

    Returns
    -------
    RunResult
        Return code, combined output, wall time and the summed LAMMPS loop time.
    """
    cmd, env = _command(nprocs, plugin, wrapper)
    workdir = Path(cwd or ".").resolve()
    with _private_copy(workdir / deck, workdir) as copy, _open_log(log) as sink:
        cmd += ["-nocite", "-log", "none", "-in", copy.name]
        for name, value in (variables or {}).items():
            cmd += ["-var", name, str(value)]
        cmd += list(extra_args)
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True,
                                bufsize=1, env=env, start_new_session=True)
        output, expired = _stream(proc, timeout, sink, on_line)
        wall = time.perf_counter() - start
    if expired:
        raise subprocess.TimeoutExpired(cmd, timeout, output=output)
    return RunResult(proc.returncode, output, wall,
                     sum(loop.seconds for loop in parse_loops(output)))


def _command(nprocs: int, plugin: PathLike | None,
             wrapper: Sequence[str]) -> tuple[list[str], dict[str, str]]:
    """The command that starts LAMMPS (without its arguments) and its environment."""
    cmd: list[str] = []
    plugin = plugin if plugin is not None else os.environ.get("AXISPH_PLUGIN")
    if nprocs > 1:
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            raise FileNotFoundError("mpirun not found on PATH: pip install 'lammps[mpi]'")
        cmd += [mpirun, "-np", str(nprocs)]
    if plugin is None:
        env = dict(os.environ)
        exe = lmp_executable()
    else:
        env = plugin_environment(plugin)
        exe = str(lammps_binary())
    env["OMP_NUM_THREADS"] = "1"
    # LAMMPS writes to a pipe in blocks: line buffering where stdbuf is there
    stdbuf = shutil.which("stdbuf")
    cmd += [*wrapper, *([stdbuf, "-oL", "-eL"] if stdbuf else []), exe]
    return cmd, env


def _stream(proc: subprocess.Popen, timeout: float | None, sink: TextIO | None,
            on_line: Callable[[str], None] | None) -> tuple[str, bool]:
    """Read the output of ``proc`` line by line until it ends or ``timeout`` passes.

    Returns the output and whether the timeout killed the process.
    """
    expired = threading.Event()
    timer = threading.Timer(timeout, _kill, (proc, expired)) if timeout is not None else None
    lines: list[str] = []
    try:
        if timer is not None:
            timer.start()
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line)
            if sink is not None:
                sink.write(line)
                sink.flush()
            if on_line is not None:
                on_line(line)
        proc.wait()
    finally:
        if timer is not None:
            timer.cancel()
        if proc.poll() is None:
            _kill(proc)
            proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()
    return "".join(lines), expired.is_set()


class Progress:
    """Reads a run's output lines as they arrive (``run_lammps(..., on_line=...)``) and
    passes ``sink`` a line of simulated time, share of ``target`` and the time left, at
    most every ``every`` seconds. The count starts at the line that begins with ``start``
    (the deck's print at first contact), or at once if ``start`` is None (a resumed run);
    the time is the thermo column ``Time``, and the time left is extrapolated from the
    simulated time run since the count started."""

    def __init__(self, target: float, sink: Callable[[str], None] | None,
                 start: str | None = None, every: float = 5.0) -> None:
        self.target, self.sink, self.marker, self.every = target, sink, start, every
        self.started = start is None
        self.clock0 = time.perf_counter() if self.started else None
        self.t0: float | None = None
        self.column: int | None = None
        self.last: float | None = None

    def __call__(self, line: str) -> None:
        if self.sink is None:
            return
        words = line.split()
        if self.marker is not None and line.startswith(self.marker):
            self.started, self.clock0, self.t0 = True, time.perf_counter(), None
            self.sink("first contact: clock reset to 0")
            return
        if words[:1] == ["Step"] and "Time" in words:
            self.column = words.index("Time")
            return
        if not (self.started and self.column is not None and len(words) > self.column
                and _is_number(words[0]) and _is_number(words[self.column])):
            return
        t, now = float(words[self.column]), time.perf_counter()
        if self.t0 is None:
            self.t0 = t
        if self.last is not None and now - self.last < self.every:
            return
        self.last = now
        elapsed, done = now - self.clock0, t - self.t0
        share = t / self.target
        left = (f", about {elapsed * (self.target - t) / done:.0f} s left"
                if done > 0.0 and t < self.target else "")
        self.sink(f"t = {duration(t)} of {duration(self.target)} ({100 * share:.1f} %), "
                  f"{elapsed:.0f} s so far{left}")


def duration(t: float) -> str:
    """A simulated time in ns below 10 us, in us above."""
    return f"{t * 1e9:.4g} ns" if t < 1e-5 else f"{t * 1e6:.4g} us"


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def _load_mpi() -> None:
    """Make the MPICH wheel's libmpi visible before liblammps is opened."""
    folder = mpi_library_dir()
    if folder is not None and (folder / "libmpi.so.12").is_file():
        ctypes.CDLL(str(folder / "libmpi.so.12"), mode=ctypes.RTLD_GLOBAL)


def _version_date(version_string: str) -> int:
    """``"22 Jul 2025"`` -> ``20250722``, the form ``lammps.version()`` returns."""
    date = datetime.datetime.strptime(version_string.strip(), "%d %b %Y")
    return int(date.strftime("%Y%m%d"))


def compiled_version(path: PathLike) -> str | None:
    """The LAMMPS release an axisph plugin library was compiled for, read from the file.

    The library is not loaded: its code would run on loading, and a library that is
    not an axisph plugin (a copy of liblammps, say) could corrupt this process.

    Returns
    -------
    str or None
        The version string (``"22 Jul 2025"``), or None where the file has the
        plugin's version function but its value cannot be read without running it
        (the plugin then refuses to register into another release by itself).

    Raises
    ------
    AxisphLoadError
        If the file is not an ELF shared object or has no ``axisph_lammps_version``.
    """
    try:
        with SharedObject(path) as lib:
            if lib.function(VERSION_SYMBOL) is None:
                raise AxisphLoadError(f"{path} is not an axisph plugin library "
                                      f"(no function {VERSION_SYMBOL})")
            return lib.returned_string(VERSION_SYMBOL)
    except ElfError as exc:
        raise AxisphLoadError(f"{path} is not a plugin library ({exc})") from exc
    except OSError as exc:
        raise AxisphLoadError(f"cannot read {path}: {exc}") from exc


def _is_loaded(path: Path) -> bool:
    """Whether the shared object at ``path`` is already loaded in this process."""
    try:
        ctypes.CDLL(str(path), mode=os.RTLD_NOLOAD)
    except OSError:
        return False
    return True


# the plugin libraries launch() has loaded into this process
_LAUNCHED: list[Path] = []


def _other_libraries(lib: Path) -> list[Path]:
    """The axisph libraries other than ``lib`` that this process may hold or a new LAMMPS
    instance could load: those in the directories of ``LAMMPS_PLUGIN_PATH``, the installed
    one, ``AXISPH_PLUGIN`` and those :func:`launch` loaded."""
    folders = [Path(d) for d in os.environ.get("LAMMPS_PLUGIN_PATH", "").split(":") if d]
    found = [f / PLUGIN_NAME for f in folders] + [Path(plugin_dir()) / PLUGIN_NAME,
                                                  plugin_path(), *_LAUNCHED]
    out: list[Path] = []
    for path in found:
        if path.is_file() and path.resolve() != lib and path.resolve() not in out:
            out.append(path.resolve())
    return out


@contextlib.contextmanager
def _autoload_only(lib: Path) -> Iterator[None]:
    """Keep other axisph libraries out of the autoload of a new LAMMPS instance.

    ``import lammps`` puts the installed plugin's directory on ``LAMMPS_PLUGIN_PATH``;
    while a LAMMPS instance is created for another library ``lib``, the directories
    that hold a different ``axisphplugin.so`` are left off it.
    """
    old = os.environ.get("LAMMPS_PLUGIN_PATH")
    if old is None:
        yield
        return
    others = _other_libraries(lib)
    kept = [d for d in old.split(":")
            if not (Path(d, PLUGIN_NAME).is_file() and Path(d, PLUGIN_NAME).resolve() in others)]
    os.environ["LAMMPS_PLUGIN_PATH"] = ":".join(kept)
    try:
        yield
    finally:
        os.environ["LAMMPS_PLUGIN_PATH"] = old


def _registered(lmp: lammps.lammps) -> bool:
    return all(lmp.has_style(kind, name) for kind, name in STYLES)


def _check_release(lib: Path, compiled: str | None, version: int) -> None:
    """Refuse a library compiled for another LAMMPS release than ``version`` (a date)."""
    if compiled is not None and _version_date(compiled) != version:
        raise AxisphLoadError(
            f"{lib} was compiled for LAMMPS {compiled}, but this LAMMPS is version "
            f"{version}; rebuild axisph against it (pip install --force-reinstall .)")


def _load_into(lmp: lammps.lammps, lib: Path, compiled: str | None) -> None:
    """Check the release ``lib`` was compiled for and register its styles in ``lmp``."""
    _check_release(lib, compiled, lmp.version())
    if not _registered(lmp):
        lmp.command(f"plugin load {lib}")
    elif not _is_loaded(lib):
        raise AxisphLoadError(f"the axisph styles of this process come from another library "
                              f"than {lib}: load it in a new process")
    missing = [f"{kind} {name}" for kind, name in STYLES if not lmp.has_style(kind, name)]
    if missing:
        raise AxisphLoadError(f"loading {lib} did not register: {', '.join(missing)}")


def launch(
    cmdargs: Iterable[str] | None = None,
    comm: object | None = None,
    path: PathLike | None = None,
) -> lammps.lammps:
    """Create a ``lammps.lammps`` instance with the axisph styles loaded.

    ``import lammps`` reads the ``lammps.plugins`` entry points, so a new instance
    loads the installed plugin by itself; the library is loaded here only if its
    styles are not registered yet. Before that, the MPICH library is made visible
    (without it ``lammps.lammps()`` cannot start) and the library file is checked
    without loading it.

    Parameters
    ----------
    cmdargs
        LAMMPS command-line arguments; default ``["-nocite", "-log", "none"]``.
    comm
        Optional mpi4py communicator passed on to ``lammps.lammps``.
    path
        Plugin library to load instead of :func:`plugin_path`.

    Raises
    ------
    AxisphLoadError
        If the library is missing, is not an axisph plugin library, was compiled for
        another LAMMPS release, or loading it did not register the pair and fix styles.
    """
    lib = Path(path) if path is not None else plugin_path()
    if not lib.is_file():
        raise AxisphLoadError(f"axisph plugin library not found: {lib}")
    lib = lib.resolve()
    compiled = compiled_version(lib)
    _load_mpi()
    import lammps

    if getattr(lammps, "__version__", 0):
        _check_release(lib, compiled, lammps.__version__)
    # plugins stay loaded for every later instance: a second axisph library in the same
    # process would share symbol names with the first
    loaded = [other for other in _other_libraries(lib) if _is_loaded(other)]
    if loaded:
        raise AxisphLoadError(f"another axisph plugin library, {loaded[0]}, is loaded in this "
                              f"process: load {lib} in a new process")
    args = list(cmdargs) if cmdargs is not None else ["-nocite", "-log", "none"]
    with _autoload_only(lib):
        lmp = (lammps.lammps(cmdargs=args, comm=comm) if comm is not None
               else lammps.lammps(cmdargs=args))
    try:
        _load_into(lmp, lib, compiled)
    except BaseException:
        lmp.close()
        raise
    if lib not in _LAUNCHED:
        _LAUNCHED.append(lib)
    return lmp
