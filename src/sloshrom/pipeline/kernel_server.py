"""Notebook jobs and their kernels forked from a process that has already imported what the notebooks import.

    python -m sloshrom.pipeline.kernel_server --start [--watch PID]   (Snakemake's onstart: in the background)
    python -m sloshrom.pipeline.kernel_server [--idle S] [--watch PID] (the server itself, in the foreground)
    python -m sloshrom.pipeline.kernel_server --fingerprint    (what a job must match to be served)

Every figure is its own papermill job with a fresh kernel, so that a changed config section reruns that
figure alone. A fresh job and kernel pay two interpreter starts and the imports of papermill, IPython,
ipykernel, numpy, matplotlib, pandas, scipy, numba and sloshrom before the notebook's first line: about 2 s
of the 3-6 s of a figure job (``benchmarks/forked_kernel.py``). Here a notebook job
(:mod:`sloshrom.pipeline.notebook` ``--fork-kernel``) asks a *kernel server* instead: the server has
imported all that once; the job runs in a child forked from it (:func:`run_job`: the client passes its
stdio, working directory and environment, relays signals and returns the child's exit status), and the
kernel that job's papermill starts is another child (:class:`ForkingKernelManager`, :func:`request_kernel`)
that becomes the kernel by ``ipykernel_launcher``'s own steps. The kernel is the same program with the
same arguments, ``sys.path``, working directory, environment, umask, signal handlers and matplotlib
settings as a fresh one; it starts with those modules imported (with the variables their imports set, as in
a fresh kernel, and ``MPLBACKEND`` set before matplotlib's import, as ipykernel sets it), matplotlib's text
machinery warmed (:data:`WARM`), numba's CPU target initialized (:data:`NUMBA_TARGET`), the server's objects
frozen out of the cyclic garbage collector's work (``gc.freeze``), and the job side's modules (papermill,
nbclient, requests) imported too. Their only global trace is in the warnings filters: four for urllib3's
and requests' own warning classes, and one for sympy's (preloaded for the notebooks that import
:mod:`sloshrom.derivation`); tests/pipeline/test_kernel_server.py compares a forked kernel with a fresh one
on all of this.

Same answers: a job is served only by a server whose state a fresh process would have had, i.e. whose
:func:`fingerprint` (interpreter, ``sys.path``, working directory, environment, user, the sloshrom
sources and the ``sys.path`` folders) equals the job's. The server's name (an abstract Unix socket) is a
hash of that fingerprint, so a job whose inputs differ in any of these finds no server of its name, and
starts its own kernel as before; an edited source file makes another fingerprint, and the stale server,
unused, ends after ``--idle`` seconds. Where no server answers, where the kernel command is not this
interpreter's ``-m ipykernel_launcher``, or where ``SLOSHROM_KERNEL_SERVER=off``, the job runs and starts
its kernel as jupyter_client always does; the notebook is executed the same either way, and only its speed
differs. Each job's log says which.

Lifetime and faults: only ``--start`` starts a server (the workflow's ``onstart`` does, for notebook jobs run
on this machine, in the environment Snakemake gives such a job); a job never does, so a job on a cluster
node, or run by hand, pays for no server it may not use. The server runs in its own session with no
terminal and no inherited files, writes nothing, accepts only its own user (``SO_PEERCRED``, checked on both
sides), and ends when it has had no child for ``--idle`` seconds and the processes it watches (``--watch``:
the Snakemake run that started it, or found it running) have ended: a build whose regime stage holds the
cores for minutes between two notebook jobs keeps its server. Requests that come while it imports wait
for it (at most :data:`REPLY_SECONDS`). Each child runs in its own session, as a Popen-started kernel does.
A requester that dies, however it dies, closes its connection, and the server then kills that child (its
process group): a dead job takes its job child with it, a dead job child its kernel. A child whose server
dies lives on; its requester then sees the status lost, and a job stops its job child and fails.
"""

from __future__ import annotations

import argparse
import array
import atexit
import gc
import hashlib
import json
import os
import select
import signal
import socket
import struct
import sys
import time
from pathlib import Path

__all__ = ["PRELOAD", "WARM", "NUMBA_TARGET", "FIRST", "IDLE_SECONDS", "REPLY_SECONDS", "VOLATILE_ENV", "RELAYED",
           "SWITCH", "enabled", "fingerprint", "server_address", "ForkedChild", "server_status", "watch",
           "request_kernel", "run_job", "start_server", "ForkingKernelManager", "ReadyKernelClient", "serve", "main"]

#: imported by the server before it forks kernels (besides the sloshrom modules the notebooks import): what a
#: figure notebook's kernel imports, from IPython's start to the notebook's own first cells. Not
#: ``ipykernel.kernelapp``, whose class reads the kernel's own ``JPY_PARENT_PID`` when it is imported: the
#: kernel imports it (the server forks no kernel once a preloaded module has imported it)
PRELOAD = ("IPython", "ipykernel.ipkernel", "ipykernel.debugger", "matplotlib_inline.backend_inline",
           "papermill", "nbformat", "nbclient", "jupyter_client.manager", "numpy",
           "matplotlib", "matplotlib.figure", "matplotlib.backends.backend_agg", "matplotlib.backends.backend_pdf",
           "pandas", "scipy.optimize", "scipy.integrate", "scipy.interpolate", "numba", "sloshrom")

#: the last preload step, after the modules: matplotlib's text machinery warmed (:func:`_warm_text`)
WARM = "<matplotlib text, warmed>"

#: a preload step after the modules: numba's CPU target made ready (:func:`_warm_numba`)
NUMBA_TARGET = "<numba's CPU target, initialized>"

#: how many of the modules to preload (:data:`PRELOAD` first) the server imports before it answers
FIRST = 6

#: seconds without a child (kernel or job) after which the server ends
IDLE_SECONDS = 60.0

#: seconds a job waits for the server's answer (a server that is still importing answers when it is done, in
#: about 2 s) before it starts its own kernel
REPLY_SECONDS = 30.0

#: environment variables that differ between jobs of one build and that no preloaded module reads: left out
#: of the fingerprint (the kernel is given the job's own value of every variable all the same)
VOLATILE_ENV = ("_", "OLDPWD", "PWD", "SHLVL")

_START_PATH = None  # in a server and its children: sys.path before the preload (which may add to it)
_PRELOAD_ENV: dict = {}  # the variables the preload's imports set (debugpy's PYDEVD_USE_FRAME_EVAL ...)
_PREFIX = "JPY_"  # set by jupyter_client for each kernel (also given to the kernel as the job's values)
_HEADER = struct.Struct("!I")


def fingerprint(env=None) -> dict:
    """What a fresh kernel started by this process would find before its first import:
    - the interpreter, ``sys.path``, the user;
    - the environment ``env`` (default this process's), less :data:`VOLATILE_ENV` and jupyter_client's
      ``JPY_*``;
    - the working directory and its inode (a checkout made again at the same path is another checkout);
    - the modification time, size and inode of every sloshrom source file (a file copied with its times is
      another file);
    - the modification time of every ``sys.path`` folder (``pip install`` changes ``site-packages``), but the
      working directory's, which the workflow writes to: the names of its ``*.py`` modules count instead.
    Two processes with equal fingerprints import the same modules from the same files with the same
    settings."""
    import sloshrom

    package = Path(sloshrom.__file__).resolve().parent
    sources = []
    for f in sorted(package.rglob("*.py")):
        st = f.stat()
        sources.append((f.relative_to(package).as_posix(), st.st_mtime_ns, st.st_size, st.st_ino))
    cwd = os.getcwd()
    path = list(sys.path if _START_PATH is None else _START_PATH)
    folders = []
    for p in path:
        if os.path.abspath(p or ".") == cwd:  # written to by the workflow itself: its modules by name
            folders.append((p, sorted(f.name for f in Path(cwd).glob("*.py"))))
            continue
        try:
            folders.append((p, os.stat(p or ".").st_mtime_ns))
        except OSError:
            folders.append((p, None))
    env = os.environ if env is None else env
    env = {k: v for k, v in env.items() if k not in VOLATILE_ENV and not k.startswith(_PREFIX)}
    here = os.stat(cwd)
    return {"executable": sys.executable, "path": path, "cwd": cwd, "cwd_id": (here.st_dev, here.st_ino),
            "uid": os.getuid(),
            "env": dict(sorted(env.items())), "package": str(package), "sources": sources, "folders": folders}


def server_address(print_: dict) -> str:
    """The abstract Unix socket name of the server for fingerprint ``print_`` (no file is made)."""
    digest = hashlib.sha256(json.dumps(print_, sort_keys=True).encode()).hexdigest()[:32]
    return f"\0sloshrom-kernels-{digest}"


def _send(sock: socket.socket, message: dict, fds=()) -> None:
    data = json.dumps(message).encode()
    sock.sendmsg([_HEADER.pack(len(data)) + data],
                 [(socket.SOL_SOCKET, socket.SCM_RIGHTS, array.array("i", fds))] if fds else [])


def _receive(sock: socket.socket, with_fds: int = 0):
    """(message, fds) from ``sock``; (None, []) at the end of the connection."""
    msg, ancdata, _, _ = sock.recvmsg(_HEADER.size, socket.CMSG_SPACE(with_fds * 4) if with_fds else 0)
    fds = []
    for level, kind, data in ancdata:
        if level == socket.SOL_SOCKET and kind == socket.SCM_RIGHTS:
            fds += list(array.array("i", data[:len(data) - len(data) % 4]))
    if len(msg) < _HEADER.size:
        for fd in fds:
            os.close(fd)
        return None, []
    (n,) = _HEADER.unpack(msg)
    data = b""
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            return None, fds
        data += chunk
    return json.loads(data), fds


class ForkedChild:
    """A child the server forked for this process (a kernel or a job), as jupyter_client's provisioner uses a
    ``Popen``: ``pid``, ``poll()``, ``wait()``, ``send_signal()``, ``terminate()``, ``kill()``,
    ``returncode``. It is the server's child, not this process's: its exit status comes over the connection,
    which is kept open while the child lives (closing it makes the server kill the child). Should the server
    end first, ``lost`` is set and the child is polled by its pid (an orphaned kernel ends itself:
    ipykernel's parent poller)."""

    stdin = stdout = stderr = None

    def __init__(self, sock: socket.socket, pid: int):
        self.sock, self.pid, self.returncode, self.lost = sock, pid, None, False

    def _read(self, timeout) -> None:
        if self.returncode is not None:
            return
        if self.sock is None:  # the server ended before the kernel
            if not self._alive():
                self.returncode = -signal.SIGKILL
            elif timeout:
                time.sleep(min(timeout, 0.05))
            return
        if not select.select([self.sock], [], [], timeout)[0]:
            return
        message, _ = _receive(self.sock)
        self.sock.close()
        self.sock = None
        if message is not None:
            self.returncode = int(message["status"])
        else:
            self.lost = True  # its status is lost with the server
            if not self._alive():
                self.returncode = -signal.SIGKILL

    def _alive(self) -> bool:
        try:
            os.kill(self.pid, 0)
        except ProcessLookupError:
            return False
        except PermissionError:
            return True
        return True

    def poll(self):
        self._read(0)
        return self.returncode

    def wait(self, timeout=None):
        deadline = None if timeout is None else time.monotonic() + timeout
        while self.returncode is None:
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                import subprocess

                raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout)
            self._read(1.0 if left is None else min(left, 1.0))
        return self.returncode

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            try:
                os.kill(self.pid, signum)
            except ProcessLookupError:
                pass

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


def _connect(print_: dict):
    """A connection to the server of fingerprint ``print_``; None where none of this user answers."""
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(server_address(print_))
    except OSError:
        sock.close()
        return None
    # an abstract name can be taken by anyone: only a server of this user gets the job's environment
    _, uid, _ = _peer(sock)
    if uid != os.getuid():
        sock.close()
        return None
    return sock


def _peer(sock: socket.socket) -> tuple[int, int, int]:
    """(pid, uid, gid) of the process at the other end of Unix socket ``sock``."""
    return struct.unpack("3i", sock.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED, struct.calcsize("3i")))


def _ask(sock: socket.socket, message: dict, fds=()) -> dict | None:
    """Send ``message`` with ``fds`` and return the server's answer; None where it refused (closed the
    connection) or did not answer within :data:`REPLY_SECONDS`."""
    try:
        sock.settimeout(REPLY_SECONDS)
        _send(sock, message, fds=fds)
        reply, _ = _receive(sock)
        sock.settimeout(None)
    except OSError:  # socket.timeout included
        return None
    return reply


def _request(sock: socket.socket, message: dict, fds):
    """Ask for a child (:func:`_ask`); its pid, or None (the connection is then closed)."""
    reply = _ask(sock, message, fds)
    if not reply or "pid" not in reply:
        sock.close()
        return None
    return int(reply["pid"])


def _state(print_: dict | None, **request) -> dict | None:
    """The server's answer to a "status" or "watch" ``request`` (fingerprint ``print_``, default this
    process's): ``{"pid", "pending", "watching"}``; None where none answers."""
    print_ = fingerprint() if print_ is None else print_
    sock = _connect(print_)
    if sock is None:
        return None
    with sock:
        reply = _ask(sock, {**request, "fingerprint": print_})
        return None if not reply else {"pid": _peer(sock)[0], "pending": int(reply["pending"]),
                                       "watching": list(reply["watching"])}


def watch(pid: int, print_: dict | None = None) -> bool:
    """Ask the server of fingerprint ``print_`` (default this process's) to live at least as long as process
    ``pid``; whether one answered."""
    return _state(print_, kind="watch", pid=int(pid)) is not None


def _ended(pid: int, handle) -> bool:
    """Whether the watched process ``pid`` has ended (``handle``: its pidfd, or None, see :func:`_watch`)."""
    if handle is not None:
        return bool(select.select([handle], [], [], 0)[0])  # a pidfd is readable once its process ended
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        pass
    return False


def server_status(print_: dict | None = None) -> dict | None:
    """The state of the server of fingerprint ``print_`` (default this process's): ``{"pid", "pending",
    "watching"}``, the number of modules it has still to preload (0: fully loaded) and the processes it
    watches; None where none answers."""
    return _state(print_, kind="status")


def request_kernel(kernel_cmd, env: dict, cwd=None, *, print_: dict | None = None):
    """A :class:`ForkedChild` running ``kernel_cmd`` (``[python, "-m", "ipykernel_launcher", ...]``) with
    environment ``env`` in ``cwd``, forked by the server of fingerprint ``fingerprint(env)`` (``print_``,
    if given); None where no such server answers, where ``kernel_cmd`` is not this interpreter's ``-m
    ipykernel_launcher`` (a fresh kernel is what it asks for) or where the server is switched off.
    The kernel's stdout and stderr are this process's, as for a kernel jupyter_client launches."""
    import shutil

    cmd = [str(c) for c in kernel_cmd]
    if not enabled(env) or len(cmd) < 3 or cmd[1:3] != ["-m", "ipykernel_launcher"]:
        return None
    exe = shutil.which(cmd[0], path=env.get("PATH", os.defpath)) if os.sep not in cmd[0] else cmd[0]
    if exe is None or os.path.abspath(exe) != sys.executable:
        return None
    if cwd is not None and os.path.abspath(cwd) != os.getcwd():
        return None
    env = dict(env)
    env.setdefault("JPY_PARENT_PID", str(os.getpid()))  # as jupyter_client's launch_kernel sets it
    print_ = fingerprint(env) if print_ is None else print_
    sock = _connect(print_)
    if sock is None:
        return None
    server = _peer(sock)[0]
    devnull = os.open(os.devnull, os.O_RDONLY)
    try:
        pid = _request(sock, {"kind": "kernel", "fingerprint": print_, "argv": cmd[3:], "env": env,
                              "cwd": os.getcwd()},
                       (devnull, sys.stdout.fileno(), sys.stderr.fileno()))
    finally:
        os.close(devnull)
    if pid is None:
        return None
    print(f"kernel server {server}: the kernel is its child {pid}", file=sys.stderr, flush=True)
    return ForkedChild(sock, pid)


#: the signals a job's client passes on to the forked job (the rest end the client, and so the job)
RELAYED = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2)

_IN_CHILD = False  # True in a child the server forked: it asks for no job of its own

#: the environment variable that, set to ``off``, makes every job start its own kernel as before (no server)
SWITCH = "SLOSHROM_KERNEL_SERVER"


def enabled(env=None) -> bool:
    """Whether jobs may use a kernel server: unless :data:`SWITCH` is ``off`` in ``env`` (this process's)."""
    return (os.environ if env is None else env).get(SWITCH, "").lower() != "off"


def run_job(module: str, argv) -> int | None:
    """Run ``module.main(argv)`` (a module of this package) in a child forked by the server of this
    process's fingerprint, with this process's stdio, working directory and environment, and return its exit
    status; None where no server answers (the caller then runs it itself). Signals :data:`RELAYED` are passed
    on to the child; if this process dies the server kills the child."""
    if _IN_CHILD or not enabled():
        return None
    print_ = fingerprint()
    sock = _connect(print_)
    if sock is None:
        return None
    server = _peer(sock)[0]
    pid = _request(sock, {"kind": "job", "fingerprint": print_, "module": module, "argv": list(argv),
                          "env": dict(os.environ), "cwd": os.getcwd()}, (0, 1, 2))
    if pid is None:
        return None
    job = ForkedChild(sock, pid)
    print(f"kernel server {server}: this job runs in its child {pid}", file=sys.stderr, flush=True)

    def relay(signum, frame):
        job.send_signal(signum)

    saved = {s: signal.signal(s, relay) for s in RELAYED}
    try:
        while job.returncode is None and not job.lost:
            job._read(1.0)
    finally:
        for s, handler in saved.items():
            signal.signal(s, handler)
    if job.lost:  # the server ended first: the job's status is unknown, so it has failed (and must write no more)
        try:
            os.killpg(job.pid, signal.SIGKILL)
        except OSError:
            pass
        print(f"error: the kernel server ended while it ran this job (pid {job.pid}); the job was stopped",
              file=sys.stderr)
        return 1
    status = job.returncode
    return status if status >= 0 else 128 - status  # killed by signal N: the shell's status 128 + N


def start_server(env=None, idle: float = IDLE_SECONDS, watch=()):
    """Start the kernel server of fingerprint ``fingerprint(env)`` in the background (its own session, no
    files inherited, nothing written): ``python -m sloshrom.pipeline.kernel_server`` with this process's
    interpreter and working directory and environment ``env`` (default this process's): what a fresh kernel
    would be started with; it lives at least as long as the processes ``watch`` (pids). Returns the
    ``Popen``; a second server of one fingerprint finds its name taken and ends at once."""
    import subprocess

    return subprocess.Popen([sys.executable, "-m", "sloshrom.pipeline.kernel_server", "--idle", str(idle),
                             *(a for pid in watch for a in ("--watch", str(int(pid))))],
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=dict(os.environ if env is None else env), start_new_session=True,
                            close_fds=True)


def _ready_client():
    import queue

    from jupyter_client.asynchronous import AsyncKernelClient

    class ReadyKernelClient(AsyncKernelClient):
        """jupyter_client's asynchronous client, whose ``wait_for_ready`` ends its IOPub flush when the flush
        is done instead of 0.2 s later."""

        async def wait_for_ready(self, timeout: float | None = None) -> None:
            """jupyter_client's own steps (``KernelClient._async_wait_for_ready``, for a client its kernel
            manager made): send kernel_info until a reply comes on the shell channel and IOPub delivers a
            message, then flush IOPub. jupyter_client flushes until IOPub has been silent for 0.2 s, a wait
            every job paid; here the flush ends at the idle status of the request that was answered (the
            last message that request makes the kernel publish), or, should that status have been lost
            (published before IOPub connected), at 0.2 s of silence as before."""
            deadline = time.time() + (float("inf") if timeout is None else timeout)
            while True:
                self.kernel_info()
                try:
                    reply = await self.shell_channel.get_msg(timeout=1)
                except queue.Empty:
                    reply = None
                if reply is not None and reply["msg_type"] == "kernel_info_reply":
                    try:  # IOPub connected: else start over, as jupyter_client does
                        msg = await self.iopub_channel.get_msg(timeout=0.2)
                    except queue.Empty:
                        pass
                    else:
                        self._handle_kernel_info_reply(reply)
                        break
                if not await self._async_is_alive():
                    raise RuntimeError("Kernel died before replying to kernel_info")
                if time.time() > deadline:
                    raise RuntimeError(f"Kernel didn't respond in {timeout:.0f} seconds")
            answered = reply["parent_header"].get("msg_id")
            while not (msg["msg_type"] == "status" and msg["content"].get("execution_state") == "idle"
                       and msg["parent_header"].get("msg_id") == answered):
                try:
                    msg = await self.iopub_channel.get_msg(timeout=0.2)
                except queue.Empty:
                    break

    return ReadyKernelClient


def _forking_manager():
    from jupyter_client.manager import AsyncKernelManager
    from traitlets import default

    class ForkingKernelManager(AsyncKernelManager):
        """jupyter_client's kernel manager, its kernel forked by the kernel server where one answers
        (:func:`request_kernel`), else launched as usual; its clients are :class:`ReadyKernelClient`."""

        @default("client_factory")
        def _client_factory_default(self):
            return sys.modules[__name__].ReadyKernelClient  # made on first use (the module's __getattr__)

        async def _async_launch_kernel(self, kernel_cmd, **kw):
            from jupyter_client.provisioning import LocalProvisioner

            process = None
            if isinstance(self.provisioner, LocalProvisioner):
                process = request_kernel(kernel_cmd, kw.get("env", os.environ), kw.get("cwd"))
            if process is None:
                print(f"no kernel server of this environment answered ({SWITCH}="
                      f"{os.environ.get(SWITCH, '')!r}): the kernel is started afresh", file=sys.stderr, flush=True)
                return await super()._async_launch_kernel(kernel_cmd, **kw)
            prov = self.provisioner
            prov.process, prov.pid, prov.pgid = process, process.pid, process.pid
            prov.cwd = kw.get("cwd", os.getcwd())
            self.forked = True
            self._reconcile_connection_info(prov.connection_info)

        async def _async_wait(self, pollinterval: float = 0.1) -> None:
            # a kernel's end (shutdown_kernel's kill, a job's last step) is polled every 10 ms, not every
            # 100 ms: the server reports a killed child's status within milliseconds, and the first poll
            # after the kill, always too early, cost every job a 0.1 s sleep
            await super()._async_wait(pollinterval=min(pollinterval, 0.01))

    return ForkingKernelManager


def __getattr__(name):
    # made on first use: jupyter_client is imported only then
    if name in ("ForkingKernelManager", "ReadyKernelClient"):
        cls = (_forking_manager if name == "ForkingKernelManager" else _ready_client)()
        globals()[name] = cls
        return cls
    raise AttributeError(name)


def _child(message: dict, fds, inherited) -> None:
    """In a child the server forked: take the requester's stdio (``fds``) and environment, leave the server's
    sockets (``inherited``) and its signal handling, then run what ``message`` asks and exit with its status:
    the kernel ``python -m ipykernel_launcher *argv`` ("kernel") or ``module.main(argv)`` ("job")."""
    global _IN_CHILD
    _IN_CHILD = True
    code = 1
    try:
        signal.set_wakeup_fd(-1)
        for sig in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2):
            signal.signal(sig, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        for sock in inherited:  # the server's sockets, and the pidfds of the processes it watches
            if isinstance(sock, int):
                os.close(sock)
            else:
                sock.close()
        os.setsid()  # its own session, as jupyter_client starts a kernel: signals go to its process group
        for target, fd in zip((0, 1, 2), fds):
            os.dup2(fd, target)
        for fd in fds:
            if fd > 2:
                os.close(fd)
        os.chdir(message["cwd"])  # the requester's (the fingerprint made sure it is the server's own)
        os.environ.clear()
        os.environ.update(message["env"])
        if "numpy" in sys.modules:  # numpy's global generator: seeded afresh, as in a fresh process
            sys.modules["numpy"].random.seed()
        if message["kind"] == "kernel":
            os.environ.update(_PRELOAD_ENV)  # what its imports set in a fresh kernel (not in a papermill job)
            import ipykernel_launcher

            sys.argv = [ipykernel_launcher.__file__, *message["argv"]]
            # ipykernel_launcher's own step: the working directory leaves sys.path while the kernel loads
            if sys.path and (sys.path[0] == "" or Path(sys.path[0]) == Path.cwd()):
                del sys.path[0]
            from ipykernel import kernelapp

            kernelapp.launch_new_instance()
            code = 0
        else:
            import importlib

            module = importlib.import_module(message["module"])
            sys.argv = [module.__file__, *message["argv"]]
            code = module.main(message["argv"])
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:  # noqa: BLE001 - reported on the requester's stderr, then the child ends
        import traceback

        traceback.print_exc()
    finally:
        try:
            atexit._run_exitfuncs()
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code if isinstance(code, int) else 1)


def _preload_names(root: Path) -> list[str]:
    """:data:`PRELOAD`, the sloshrom modules the notebooks of checkout ``root`` import, then
    :data:`NUMBA_TARGET` and :data:`WARM`."""
    names = list(PRELOAD)
    try:
        from . import dependencies

        modules = set()
        for nb in sorted((root / "notebooks").glob("*.ipynb")):
            modules |= dependencies.module_closure(root, dependencies.notebook_modules(
                root, dependencies.notebook_code(nb)))
        names += sorted(modules)
    except Exception:  # noqa: BLE001 - only speed depends on what is preloaded
        pass
    return names + [NUMBA_TARGET, WARM]


def _warm_text() -> None:
    """Draw a figure with text and mathtext in the figures' style to PNG and PDF in memory (rcParams
    restored): matplotlib then has its mathtext parser built and its font list and text caches filled,
    which each figure job paid for again (about 0.25 s; the FreeType fonts themselves matplotlib opens
    again after a fork). Only caches change: the paper's figures were the same bytes with and
    without it, and tests/pipeline/test_kernel_server.py checks that a kernel's rcParams are a fresh one's."""
    import io

    import matplotlib
    from matplotlib.figure import Figure

    from sloshrom.figures import plotting

    with matplotlib.rc_context(plotting.STYLE):
        fig = Figure(layout="constrained")
        ax = fig.subplots()
        ax.plot([0, 1], [0, 1], label=r"$|\varphi_2|$ and $\tau$")
        ax.set_xlabel(r"$4|C(T_1)|^2$")
        ax.legend()
        fig.savefig(io.BytesIO(), format="png", dpi=300)
        fig.savefig(io.BytesIO(), format="pdf")


def _warm_numba() -> None:
    """Initialize numba's CPU target (its typing and target contexts, with their registries of numpy and
    builtin implementations), which the first compiled function of a process pays for whether it is compiled
    or loaded from numba's cache: about 0.3 s in each figure job that integrates (5). Only once
    :mod:`sloshrom.full.jit` has chosen the CPU features (``numba.config.CPU_FEATURES``), which the
    target reads when it is made: a kernel then compiles for the features a fresh kernel would
    (tests/pipeline/test_kernel_server.py compares them)."""
    if "sloshrom.full.jit" not in sys.modules:
        return
    from numba.core.registry import cpu_target

    cpu_target.typing_context.refresh()
    cpu_target.target_context.refresh()


def _preload_one(name: str, before: dict) -> None:
    """Import ``name`` (an error only costs speed) and note the variables the import set (``before``: the
    environment before any import)."""
    import importlib

    try:
        if name == WARM:
            _warm_text()
        elif name == NUMBA_TARGET:
            _warm_numba()
        else:
            importlib.import_module(name)
    except Exception:  # noqa: BLE001 - the kernel imports it itself, and meets the error there
        pass
    _PRELOAD_ENV.update({k: v for k, v in os.environ.items() if before.get(k) != v})


def serve(idle: float = IDLE_SECONDS, watch=()) -> int:
    """Run the kernel server of this process's fingerprint until it has had no child for ``idle`` s and the
    processes ``watch`` (pids; more come with "watch" requests) have ended."""
    global _START_PATH
    print_ = json.loads(json.dumps(fingerprint()))  # as a job sends it (tuples become lists)
    _START_PATH = list(sys.path)  # what the children's own requests are fingerprinted with
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        listener.bind(server_address(print_))  # taken: another server of this fingerprint runs
    except OSError:
        return 0
    # requests that come while the modules load wait in the backlog (for at most REPLY_SECONDS)
    listener.listen(64)
    # the first modules (what every job and kernel imports first) now, the rest between requests: a job
    # that comes before a module is loaded imports it itself
    before = dict(os.environ)
    # ipykernel's own default for its kernels (IPKernelApp.init_gui_pylab), which a fresh kernel sets before
    # it imports matplotlib, so that matplotlib's rcParams["backend"] is read from it at import
    if not os.environ.get("MPLBACKEND"):
        os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    pending = _preload_names(Path.cwd())
    for name in pending[:FIRST]:
        _preload_one(name, before)
    del pending[:FIRST]
    # a child's end wakes the loop at once (its requester waits for the status)
    wake, wakeup = socket.socketpair()
    wake.setblocking(False)
    wakeup.setblocking(False)
    signal.set_wakeup_fd(wakeup.fileno())
    signal.signal(signal.SIGCHLD, lambda *_: None)
    children: dict[int, socket.socket | None] = {}  # child pid -> its requester's connection (None: closed)
    watched: dict[int, int | None] = {}  # watched pid -> its pidfd or None (_watch)
    for pid in watch:
        _watch(watched, pid)
    last = time.monotonic()
    while True:
        for pid, handle in list(watched.items()):
            if _ended(pid, handle):  # idle time counts from the end of the run too
                del watched[pid]
                if handle is not None:
                    os.close(handle)
                last = max(last, time.monotonic())
        if not (children or pending or watched or time.monotonic() - last < idle):
            break
        open_ = [c for c in children.values() if c is not None]
        try:
            ready = select.select([listener, wake, *open_], [], [], 0 if pending else 1.0)[0]
        except InterruptedError:
            ready = []
        if not ready and pending:
            _preload_one(pending.pop(0), before)
            continue
        for sock in ready:
            if sock is wake:
                try:
                    while wake.recv(512):
                        pass
                except BlockingIOError:
                    pass
            elif sock is listener:
                conn, _ = listener.accept()
                pid = _accept(conn, print_, [listener, wake, wakeup, *open_, *(h for h in watched.values() if h)],
                              children, pending, watched)
                if pid is not None:
                    children[pid] = conn
                else:
                    conn.close()
            else:  # a requester's connection is readable only when it closed: it ended or died
                pid = next(p for p, c in children.items() if c is sock)
                sock.close()
                children[pid] = None
                try:
                    os.killpg(pid, signal.SIGKILL)
                except OSError:
                    pass
        while children:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                break
            if pid == 0:
                break
            conn = children.pop(pid, None)
            if conn is not None:
                try:
                    _send(conn, {"status": os.waitstatus_to_exitcode(status)})
                except OSError:
                    pass
                conn.close()
            last = time.monotonic()
    return 0


def _watch(watched: dict, pid) -> None:
    """Add process ``pid`` (an int; anything else is ignored) to ``watched``, unless it has ended, with its
    pidfd (immune to the reuse of the pid) or, where the system gives none, None (the pid alone)."""
    if not (isinstance(pid, int) and pid > 0) or pid in watched:
        return
    try:
        watched[pid] = os.pidfd_open(pid)
    except ProcessLookupError:  # it has ended
        pass
    except (AttributeError, OSError):
        watched[pid] = None


def _accept(conn: socket.socket, print_: dict, inherited, children, pending, watched):
    """Fork the child ``conn`` asks for; its pid, or None (refused: another user, another fingerprint, or a
    job asked for by one of the server's own children, which runs its job itself; or answered: a "status"
    request, told how many modules are still to preload, or a "watch" request, whose process is added to
    ``watched``)."""
    peer, uid, _ = _peer(conn)
    conn.settimeout(10)
    try:
        message, fds = _receive(conn, with_fds=3)
    except (OSError, ValueError):
        return None
    if (uid == os.getuid() and message and message.get("kind") in ("status", "watch")
            and message.get("fingerprint") == print_):
        if message["kind"] == "watch":
            _watch(watched, message.get("pid"))
        try:
            _send(conn, {"pending": len(pending), "watching": sorted(watched)})
        except OSError:
            pass
        return None
    if (uid != os.getuid() or not message or message.get("fingerprint") != print_ or len(fds) != 3
            or message.get("kind") not in ("kernel", "job") or (message["kind"] == "job" and peer in children)
            # ipykernel's kernelapp, imported, holds the JPY_PARENT_PID it read then: the kernel must import it
            or (message["kind"] == "kernel" and "ipykernel.kernelapp" in sys.modules)):
        for fd in fds:
            os.close(fd)
        return None
    # the server's objects out of the cyclic collector's reach (gc.freeze, as the gc docs advise before a
    # fork): a child's full collections no longer traverse the ~300 000 objects of the preloaded modules,
    # 0.2 s each, one or two in every figure job. Nothing the child computes changes; only garbage cycles
    # among the server's objects are no longer collected in the child, which ends with its notebook
    gc.freeze()
    pid = os.fork()
    if pid == 0:
        _child(message, fds, [conn, *inherited])
    for fd in fds:
        os.close(fd)
    try:
        _send(conn, {"pid": pid})
    except OSError:
        os.kill(pid, signal.SIGKILL)
    conn.settimeout(None)
    return pid


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m sloshrom.pipeline.kernel_server",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("--idle", type=float, default=IDLE_SECONDS,
                        help=f"seconds without a kernel after which the server ends (default {IDLE_SECONDS:g})")
    parser.add_argument("--fingerprint", action="store_true",
                        help="print this environment's fingerprint and server name (JSON) and exit")
    parser.add_argument("--start", action="store_true",
                        help="start the server of this environment in the background, unless one answers, and "
                             "return at once (Snakemake's onstart: the first jobs find it)")
    parser.add_argument("--watch", type=int, action="append", default=[], metavar="PID",
                        help="the server (started, or found by --start) lives at least as long as process PID "
                             "(Snakemake's onstart: the run's own process)")
    args = parser.parse_args(argv)
    if args.start:
        if not enabled():
            return 0
        sock = _connect(fingerprint())
        if sock is None:
            start_server(watch=args.watch)
        else:
            sock.close()
            for pid in args.watch:
                watch(pid)
        return 0
    if args.fingerprint:
        print_ = fingerprint()
        json.dump({"server": server_address(print_)[1:], "fingerprint": print_}, sys.stdout, indent=1)
        print()
        return 0
    return serve(args.idle, args.watch)


if __name__ == "__main__":
    # the package's module, not this __main__ copy: its state (_IN_CHILD) is what the children's jobs import
    from sloshrom.pipeline import kernel_server

    sys.exit(kernel_server.main())
