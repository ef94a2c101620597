"""numba compilation of the kernels of :mod:`sloshrom.full`: :func:`jit`, with an on-disk cache keyed by
every kernel source.

numba's on-disk cache checks only the source file of the cached function itself, not the functions compiled
into it: a cached ``simulation._rk4`` would keep running an old :func:`~sloshrom.full.rk4.rk4_step` after
:mod:`sloshrom.full.rk4`, or the accelerations in the model layer, changed. :func:`jit` therefore keeps the
cache in a folder named by :data:`KERNEL_SOURCES_KEY`, a hash of every source that can be compiled into a
kernel, so that any change to them compiles every kernel anew.

Opt-in record of the compilations (for ``benchmarks/build.py``): with ``SLOSHROM_JIT_EVENTS`` (:data:`EVENTS_ENV`)
set to a folder, every process that imports this module writes a JSON-lines file there (:func:`record_compilations`):
each compilation of a kernel (numba's ``numba:compile`` event: kernel, signature, seconds) and each load of one
from the on-disk cache (a ``numba:compiler_lock`` section in which the kernel's cache hits grew), through numba's
public event API :mod:`numba.core.event` and the dispatchers' ``stats``. Without the variable nothing is recorded.
"""

from __future__ import annotations

import atexit
import collections
import contextlib
import hashlib
import json
import os
import sys
import threading
import time
from pathlib import Path

import numba
import numba.core.event

from ..model import equations_of_motion

__all__ = [
    "jit",
    "kernel_sources",
    "sources_key",
    "cache_root",
    "record_compilations",
    "KERNEL_SOURCES_KEY",
    "USER_CACHE",
    "KERNELS",
    "EVENTS_ENV",
    "kernel_clock",
    "kernel_seconds",
]


def kernel_sources() -> list[Path]:
    """The source files whose code can be compiled into a kernel of :mod:`sloshrom.full`: every module of
    the subpackage and the model's equations of motion (5)."""
    return sorted(Path(__file__).parent.glob("*.py")) + [Path(equations_of_motion.__file__)]


def sources_key(paths) -> str:
    """A short hash of the contents of ``paths`` (in order)."""
    h = hashlib.sha256()
    for f in paths:
        h.update(Path(f).name.encode() + b"\0" + Path(f).read_bytes() + b"\0")
    return h.hexdigest()[:16]


#: the hash of :func:`kernel_sources` at import: the name of this version's kernel cache folder
KERNEL_SOURCES_KEY = sources_key(kernel_sources())


def _prefer_512_bit_vectors() -> None:
    """Let LLVM vectorize with 512-bit registers where the CPU has AVX-512: its default tuning for these CPUs
    ("prefer-256-bit") halves the lanes per instruction of the ensemble kernel (``regimes._ensemble``); 512
    measured 1.3x faster (benchmarks/regimes.py). The same IEEE operations in the same order (no FMA
    contraction): the results are the same bits. Only when neither the user (``NUMBA_CPU_FEATURES``) nor
    numba's own start-up has fixed the features: numba reads them when it first compiles or loads a kernel,
    so a process that used numba before importing this module keeps its setting (and is just as correct)."""
    if numba.config.CPU_FEATURES is not None or os.environ.get("NUMBA_CPU_FEATURES"):
        return
    import llvmlite.binding as ll

    ll.initialize_native_target()
    features = ll.get_host_cpu_features()
    if features.get("avx512f"):
        numba.config.CPU_FEATURES = features.flatten() + ",-prefer-256-bit"


_prefer_512_bit_vectors()


#: where the kernels' on-disk cache goes when numba is not told (NUMBA_CACHE_DIR): the user's cache folder, never
#: beside the sources (an installed package's folder may be read-only or shared; the workflow sets NUMBA_CACHE_DIR
#: to the checkout's .snakemake/numba, sloshrom.pipeline.commands.library_env)
USER_CACHE = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "sloshrom" / "numba"


def cache_root() -> Path:
    """The folder of the kernels' on-disk caches: NUMBA_CACHE_DIR (numba's setting) if set, else :data:`USER_CACHE`;
    each version of the kernel sources caches in its own subfolder, :data:`KERNEL_SOURCES_KEY`."""
    return Path(numba.config.CACHE_DIR) if numba.config.CACHE_DIR else USER_CACHE


#: every dispatcher made by :func:`jit`, in order (their ``stats`` give the cache hits and misses per signature)
KERNELS: list = []


def jit(**options):
    """``numba.njit(cache=True, **options)`` with the on-disk cache in ``cache_root()/<KERNEL_SOURCES_KEY>``
    (see the module docstring): a kernel is never loaded from a cache made by other kernel sources, and no
    cache file is written beside the sources."""

    def decorate(func):
        saved = numba.config.CACHE_DIR
        # numba picks the cache folder when the dispatcher is made, from config.CACHE_DIR
        numba.config.CACHE_DIR = str(cache_root() / KERNEL_SOURCES_KEY)
        try:
            kernel = numba.njit(cache=True, **options)(func)
        finally:
            numba.config.CACHE_DIR = saved
        KERNELS.append(kernel)
        return kernel

    return decorate


#: wall seconds of this process inside the integration kernels, per kernel (:func:`kernel_clock`)
_KERNEL_SECONDS: collections.Counter = collections.Counter()


@contextlib.contextmanager
def kernel_clock(name: str):
    """Add the wall time of the block to kernel ``name``'s total (:func:`kernel_seconds`). Around each Python call
    of an integration kernel; a first call's compilation or cache load is inside it (the compile record has it)."""
    t0 = time.perf_counter()
    try:
        yield
    finally:
        _KERNEL_SECONDS[name] += time.perf_counter() - t0


def kernel_seconds() -> dict[str, float]:
    """{kernel: wall seconds} of this process inside :func:`kernel_clock` blocks so far, by name."""
    return dict(sorted(_KERNEL_SECONDS.items()))


#: the environment variable naming the folder of the compilation records (:func:`record_compilations`)
EVENTS_ENV = "SLOSHROM_JIT_EVENTS"


def _kernel_name(dispatcher) -> str:
    func = dispatcher.py_func
    return f"{func.__module__}.{func.__qualname__}"


def _signature(args) -> str:
    return "(" + ", ".join(str(a) for a in args) + ")"


def _parent_command() -> list[str]:
    """The parent process's command line (Linux /proc; empty elsewhere): a notebook kernel's parent is the
    papermill job that names the notebook."""
    try:
        raw = Path(f"/proc/{os.getppid()}/cmdline").read_bytes()
    except OSError:
        return []
    return [a.decode(errors="replace") for a in raw.split(b"\0") if a]


class _CompilationRecorder(numba.core.event.Listener):
    """Listener of ``numba:compile`` and ``numba:compiler_lock`` that writes one JSON line per compilation
    (``{"event": "compile", "kernel", "signature", "seconds", "self_seconds", "nested"}``: ``self_seconds``
    without the kernels compiled inside it, ``nested`` when it was compiled inside another's compilation) and
    per cache load (``{"event": "load", "kernel", "signature", "seconds"}``: the compiler-lock section in which
    :data:`KERNELS`' cache hits grew), after a ``start`` line naming the process, and an ``exit`` line with the
    process's seconds inside numba's compiler lock and inside the integration kernels (:func:`kernel_seconds`)."""

    def __init__(self, path: Path):
        self.path = path
        self.local = threading.local()
        self.write_lock = threading.Lock()
        self.lock_seconds = 0.0
        self.t0 = time.time()
        self.write(
            event="start",
            pid=os.getpid(),
            argv=sys.argv,
            parent=_parent_command(),
            cwd=os.getcwd(),
            time=self.t0,
        )

    def write(self, **record) -> None:
        with self.write_lock, open(self.path, "a") as f:
            f.write(json.dumps(record) + "\n")

    def state(self):
        st = self.local
        if not hasattr(st, "compiles"):
            st.compiles, st.locks = [], []
        return st

    @staticmethod
    def hits() -> collections.Counter:
        out = collections.Counter()
        for k in KERNELS:
            for sig, n in k.stats.cache_hits.items():
                out[(_kernel_name(k), _signature(sig))] += n
        return out

    def on_start(self, event) -> None:
        st = self.state()
        if event.kind == "numba:compile":
            st.compiles.append([time.perf_counter(), 0.0])
        else:
            st.locks.append([time.perf_counter(), self.hits(), collections.Counter()])

    def on_end(self, event) -> None:
        st = self.state()
        now = time.perf_counter()
        if event.kind == "numba:compile":
            if not st.compiles:
                return
            t0, inner = st.compiles.pop()
            seconds = now - t0
            if st.compiles:
                st.compiles[-1][1] += seconds
            self.write(
                event="compile",
                kernel=_kernel_name(event.data["dispatcher"]),
                signature=_signature(event.data["args"]),
                seconds=seconds,
                self_seconds=seconds - inner,
                nested=bool(st.compiles),
                failed=event.is_failed,
            )
            return
        if not st.locks:
            return
        t0, before, claimed = st.locks.pop()
        if not st.locks:
            self.lock_seconds += now - t0
        new = self.hits() - before
        if st.locks:
            st.locks[-1][2].update(new)
        for (kernel, signature), n in (new - claimed).items():
            for _ in range(n):
                self.write(event="load", kernel=kernel, signature=signature, seconds=now - t0)

    def close(self) -> None:
        self.write(
            event="exit", lock_seconds=self.lock_seconds, seconds=time.time() - self.t0, kernels=kernel_seconds()
        )


def record_compilations(folder) -> Path:
    """Record this process's kernel compilations and cache loads as JSON lines in a new file in ``folder``
    (:class:`_CompilationRecorder`; the file is completed at exit); returns its path. Called at import when
    :data:`EVENTS_ENV` names a folder."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    recorder = _CompilationRecorder(folder / f"{os.getpid()}-{time.time_ns()}.jsonl")
    numba.core.event.register("numba:compile", recorder)
    numba.core.event.register("numba:compiler_lock", recorder)
    atexit.register(recorder.close)
    return recorder.path


if os.environ.get(EVENTS_ENV):
    record_compilations(os.environ[EVENTS_ENV])
