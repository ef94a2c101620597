"""sloshrom.pipeline.kernel_server: a kernel forked from the server is the kernel a fresh start gives (same
sys.path, environment, working directory), only with its imports done; a server answers only jobs of its
own fingerprint; a job or kernel whose requester dies is killed; signals reach a forked job; a notebook job
run through the server writes what a job without it writes."""
from __future__ import annotations

import asyncio
import json
import os
import queue
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

from sloshrom.pipeline import kernel_server as ks

ROOT = Path(__file__).resolve().parents[2]

#: printed by a kernel: what must not depend on how it was started (argv[-1], its connection file, does)
PROBE_CODE = ("import sys, os, json; print(json.dumps({'path': sys.path, 'env': sorted(os.environ), "
              "'cwd': os.getcwd(), 'argv': sys.argv[:-1], 'name': __name__, 'ppid': os.getppid(), "
              "'preloaded': 'papermill' in sys.modules, 'parent_handle': "
              "sys.modules['ipykernel.kernelapp'].IPKernelApp.instance().parent_handle, "
              "'JPY_PARENT_PID': int(os.environ['JPY_PARENT_PID']), "
              "'rcParams': repr(sorted(__import__('matplotlib').rcParams.items())), "
              "'mathtext': __import__('matplotlib.mathtext').mathtext.MathTextParser._parser is not None, "
              "'warnings': [__import__(m) for m in ('numpy', 'pandas', 'scipy.optimize', 'numba', 'sloshrom.figures.plotting')] "
              "and sorted(map(repr, __import__('warnings').filters)), 'umask': os.umask(os.umask(0)), "
              "'signals': [repr(__import__('signal').getsignal(s)) for s in (2, 15, 17)], "
              "'cwd_real': os.path.realpath('.'), 'tmp': __import__('tempfile').gettempdir(), "
              "'numba_ready': __import__('numba.core.runtime').core.runtime.rtsys._init, "
              "'frozen': __import__('gc').get_freeze_count(), "
              "'gc': [__import__('gc').isenabled(), __import__('gc').get_threshold()], "
              "'cpu_features': __import__('sloshrom.full.jit') and __import__('numba.core.registry').core."
              "registry.cpu_target.target_context.codegen()._tm_features}))")

#: python -m probe MODE: start a kernel (forked: ForkingKernelManager; fresh: jupyter_client's own), run
#: PROBE_CODE, print {'forked', 'pid', 'probe'}; "hang" prints the pid and waits to be killed
PROBE = f'''
import asyncio, json, os, sys, time
from jupyter_client.manager import AsyncKernelManager
from sloshrom.pipeline import kernel_server as ks

async def main(mode):
    km = (AsyncKernelManager if mode == "fresh" else ks.ForkingKernelManager)(kernel_name="python3")
    await km.start_kernel()
    pid = km.provisioner.pid
    if mode == "hang":
        print(json.dumps({{"forked": getattr(km, "forked", False), "pid": pid}}), flush=True)
        time.sleep(60)
    kc = km.client()
    kc.start_channels()
    await kc.wait_for_ready(timeout=60)
    kc.execute({PROBE_CODE!r})
    while True:
        msg = await kc.get_iopub_msg(timeout=30)
        if msg["msg_type"] == "stream":
            probe = json.loads(msg["content"]["text"])
            break
    await km.shutdown_kernel()
    print(json.dumps({{"forked": getattr(km, "forked", False), "pid": pid, "probe": probe}}))

asyncio.run(main(sys.argv[1]))
'''


def _env(tmp_path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("JPY_", "PYTEST_"))}
    env.update(PYTHONPATH=str(tmp_path / "src"), JUPYTER_PREFER_ENV_PATH="1", PYTHONHASHSEED="0")
    return env


def _python(tmp_path, *args, timeout=120, **kw):
    return subprocess.run([sys.executable, *args], cwd=tmp_path, env=_env(tmp_path), capture_output=True,
                          text=True, timeout=timeout, **kw)


def _address(tmp_path) -> str:
    out = _python(tmp_path, "-m", "sloshrom.pipeline.kernel_server", "--fingerprint")
    assert out.returncode == 0, out.stderr
    return "\0" + json.loads(out.stdout)["server"]


def _answers(address) -> bool:
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
        try:
            s.connect(address)
        except OSError:
            return False
        return True


def _gone(pid, seconds=10.0) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        try:  # a child of this process (the fresh kernel's case) is reaped here
            if os.waitpid(pid, os.WNOHANG)[0] == pid:
                return True
        except ChildProcessError:
            pass
        time.sleep(0.05)
    return False


@pytest.fixture
def checkout(tmp_path):
    """A working directory with this checkout's library as src/, its notebooks (what the server preloads
    follows from their imports) and the probe module."""
    (tmp_path / "src").symlink_to(ROOT / "src")
    (tmp_path / "notebooks").symlink_to(ROOT / "notebooks")
    (tmp_path / "probe.py").write_text(PROBE)
    return tmp_path


def _start_server(checkout, *args) -> subprocess.Popen:
    """A kernel server of the checkout's fingerprint (``args``: its options), once it has preloaded all."""
    assert not _answers(_address(checkout))
    proc = subprocess.Popen([sys.executable, "-m", "sloshrom.pipeline.kernel_server", *args],
                            cwd=checkout, env=_env(checkout), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    deadline = time.monotonic() + 60
    print_ = _fingerprint(checkout)
    while (ks.server_status(print_) or {"pending": -1})["pending"] != 0:  # all preloaded
        assert proc.poll() is None, proc.stderr.read()
        assert time.monotonic() < deadline, "the kernel server did not finish its preload within 60 s"
        time.sleep(0.1)
    assert ks.server_status(print_)["pid"] == proc.pid
    return proc


def _fingerprint(checkout) -> dict:
    return json.loads(_python(checkout, "-m", "sloshrom.pipeline.kernel_server", "--fingerprint").stdout)[
        "fingerprint"]


@pytest.fixture
def server(checkout):
    """A kernel server of the checkout's fingerprint, run until the test ends."""
    proc = _start_server(checkout, "--idle", "30")
    yield proc
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


@pytest.mark.slow
def test_a_server_lives_as_long_as_the_runs_it_watches(checkout):
    # Snakemake's onstart: --start --watch <the run's pid> starts the server or, when one answers, has it watch
    # that run as well; the server then outlives its idle time (1 s here) as long as a watched run lives,
    # as a build's regime stage holds the cores for minutes between two notebook jobs
    runs = [subprocess.Popen(["sleep", "120"]) for _ in range(2)]
    proc = _start_server(checkout, "--idle", "1", "--watch", str(runs[0].pid))
    try:
        out = _python(checkout, "-m", "sloshrom.pipeline.kernel_server", "--start", "--watch", str(runs[1].pid))
        assert out.returncode == 0, out.stderr
        print_ = _fingerprint(checkout)
        assert ks.server_status(print_)["watching"] == sorted(r.pid for r in runs)
        for run in runs:
            time.sleep(3)  # three times the idle time, with no child
            assert proc.poll() is None and ks.server_status(print_)["pid"] == proc.pid
            run.kill()
            run.wait()
        proc.wait(timeout=15)  # the last watched run ended: the server ends after its idle time
    finally:
        for run in runs:
            run.kill()
            run.wait()
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


@pytest.mark.slow
def test_a_forked_kernel_is_the_kernel_a_fresh_start_gives(checkout, server):
    fresh = json.loads(_python(checkout, "-m", "probe", "fresh").stdout)
    forked = json.loads(_python(checkout, "-m", "probe", "forked").stdout)
    assert forked["forked"] and not fresh["forked"]
    assert forked["probe"]["ppid"] == server.pid  # the server's child ...
    assert forked["probe"]["preloaded"] and not fresh["probe"]["preloaded"]  # ... with the imports done
    # ipykernel reads its parent's pid when its kernelapp is imported: the kernel's own, not the server's
    assert forked["probe"]["parent_handle"] == forked["probe"]["JPY_PARENT_PID"]
    # the warnings filters, once the notebooks' modules are imported, are a fresh kernel's (their order is
    # the order of the imports, which adds them: a preloaded module's come before the kernel's own), and
    # those that papermill's imports (requests, urllib3: preloaded for the jobs) and sympy (preloaded for the
    # notebooks that import sloshrom.derivation) add for their own warnings
    extra = set(forked["probe"]["warnings"]) - set(fresh["probe"]["warnings"])
    assert set(fresh["probe"]["warnings"]) <= set(forked["probe"]["warnings"])
    assert extra and all(any(f"'{m}." in f for m in ("urllib3", "requests", "sympy")) for f in extra), extra
    # matplotlib's text warmed in the server (its mathtext parser built), its settings a fresh kernel's
    assert forked["probe"]["mathtext"] and not fresh["probe"]["mathtext"]
    # numba's CPU target made in the server, after sloshrom.full.jit chose the CPU features: a fresh
    # kernel's features (the same machine code); the server's objects frozen, the collector as a fresh one's
    assert forked["probe"]["numba_ready"] and not fresh["probe"]["numba_ready"]
    assert forked["probe"]["frozen"] > 100_000 and fresh["probe"]["frozen"] == 0
    for key in ("path", "env", "cwd", "argv", "name", "rcParams", "umask", "signals", "cwd_real", "tmp",
                "cpu_features", "gc"):
        assert forked["probe"][key] == fresh["probe"][key], key
    assert _gone(forked["pid"]) and _gone(fresh["pid"])


@pytest.mark.slow
def test_a_kernel_whose_job_dies_is_killed(checkout, server):
    proc = subprocess.Popen([sys.executable, "-m", "probe", "hang"], cwd=checkout, env=_env(checkout),
                            stdout=subprocess.PIPE, text=True)
    try:
        started = json.loads(proc.stdout.readline())
        assert started["forked"]
        os.kill(started["pid"], 0)  # running
    finally:
        proc.kill()  # SIGKILL: the job cannot shut its kernel down; the server must
        proc.wait()
    assert _gone(started["pid"])


def test_no_server_of_another_fingerprint_answers(checkout, server):
    env = _env(checkout)
    cmd = [sys.executable, "-m", "ipykernel_launcher", "-f", str(checkout / "k.json")]
    other = dict(env, SLOSHROM_SOMETHING="1")  # a variable a preloaded module might read
    print_ = ks.fingerprint(other)
    assert ks.server_address(print_) != ks.server_address(ks.fingerprint(env))
    assert ks.request_kernel(cmd, other, print_=print_) is None
    # a volatile variable (set by the shell) does not make another fingerprint
    assert ks.fingerprint(dict(env, SHLVL="7", _="/bin/x")) == ks.fingerprint(env)
    # a kernel command other than this interpreter's -m ipykernel_launcher is never forked
    assert ks.request_kernel(["/bin/python9", *cmd[1:]], env) is None
    assert ks.request_kernel([sys.executable, "-m", "other_kernel", "-f", "k.json"], env) is None


def test_an_edited_source_file_makes_another_server(tmp_path):
    co = tmp_path / "checkout"
    lib = co / "src" / "sloshrom"
    lib.parent.mkdir(parents=True)
    subprocess.run(["cp", "-r", str(ROOT / "src" / "sloshrom"), str(lib)], check=True)
    first = _address(co)
    assert _address(co) == first
    f = lib / "model" / "equations_of_motion.py"
    st = f.stat()
    os.utime(f, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000_000))
    edited = _address(co)
    assert edited != first
    (co / "numpy.py").write_text("")  # a module of the working directory would shadow numpy
    shadowed = _address(co)
    assert shadowed not in (first, edited)
    # the checkout made again at the same path, its files' times kept (cp -a): other files, another server
    subprocess.run(["cp", "-a", str(co), str(tmp_path / "copy")], check=True)
    subprocess.run(["rm", "-rf", str(co)], check=True)
    (tmp_path / "copy").rename(co)
    assert _address(co) not in (first, edited, shadowed)


def _job_notebook(path: Path, body: str) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("x: int = 1  # a number", metadata={"tags": ["parameters"]}),
                nbformat.v4.new_code_cell(body)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, str(path))
    return path


def _outputs(path) -> list:
    nb = nbformat.read(str(path), as_version=4)
    return [(c.source, c.get("execution_count"), c.get("outputs")) for c in nb.cells]


def _run_job(checkout, notebook, output, *extra, timeout=120):
    proc = subprocess.Popen([sys.executable, "-m", "sloshrom.pipeline.notebook", notebook, output, "--parameters",
                             '{"x": 21}', *extra], cwd=checkout, env=_env(checkout), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    out, _ = proc.communicate(timeout=timeout)
    return proc, out


@pytest.mark.slow
def test_a_notebook_job_through_the_server_writes_what_a_job_without_it_writes(checkout, server):
    body = "import os\nprint(x * 2)\nprint(os.getppid(), os.environ['JPY_PARENT_PID'])"
    _job_notebook(checkout / "n.ipynb", body)
    results = {}
    for mode in ("plain", "forked"):
        proc, out = _run_job(checkout, "n.ipynb", f"{mode}.ipynb", *(["--fork-kernel"] if mode == "forked" else []))
        assert proc.returncode == 0, out
        cells = _outputs(checkout / f"{mode}.ipynb")
        answer, parent, requester = cells[-1][2][0]["text"].split()
        results[mode] = (proc.pid, cells, answer, int(parent), int(requester))
    pid, plain, answer, parent, requester = results["plain"]
    assert answer == "42" and parent == requester == pid  # a fresh kernel: the job's child
    pid, forked, answer, parent, requester = results["forked"]
    # forked: the kernel is the server's child, asked for by the job the server forked (not this process)
    assert answer == "42" and parent == server.pid and requester not in (pid, server.pid)
    assert [c[:2] for c in forked] == [c[:2] for c in plain]
    assert [c[2] for c in forked[:-1]] == [c[2] for c in plain[:-1]]


@pytest.mark.slow
def test_a_forked_job_gets_the_signal_and_ends_with_it(checkout, server):
    _job_notebook(checkout / "slow.ipynb", "open('started', 'w').close()\nimport time\ntime.sleep(120)")
    proc = subprocess.Popen([sys.executable, "-m", "sloshrom.pipeline.notebook", "slow.ipynb", "out.ipynb",
                             "--parameters", "{}", "--fork-kernel"], cwd=checkout, env=_env(checkout),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not (checkout / "started").exists():
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.05)
    children = [int(p) for p in subprocess.run(["pgrep", "-P", str(server.pid)], capture_output=True,
                                               text=True).stdout.split()]
    assert len(children) == 2  # the job and its kernel
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=30) == 128 + signal.SIGTERM  # the job's own end: killed by SIGTERM
    for pid in children:
        assert _gone(pid)


def test_the_switch_turns_the_server_off(checkout, server, monkeypatch):
    """With SLOSHROM_KERNEL_SERVER=off nothing is asked of a server that would answer."""
    out = _python(checkout, "-m", "sloshrom.pipeline.kernel_server", "--fingerprint")
    print_ = json.loads(out.stdout)["fingerprint"]  # the server's own
    cmd = [sys.executable, "-m", "ipykernel_launcher", "-f", str(checkout / "k.json")]
    monkeypatch.setattr(ks, "fingerprint", lambda env=None: print_)
    monkeypatch.chdir(checkout)
    assert ks.run_job("sloshrom.pipeline.notebook", ["--help"]) == 0  # answered: the server's child ran it
    monkeypatch.setenv(ks.SWITCH, "off")
    assert not ks.enabled() and ks.enabled({})
    assert ks.run_job("sloshrom.pipeline.notebook", ["--help"]) is None
    assert ks.request_kernel(cmd, dict(os.environ), print_=print_) is None



class _Channel:
    """A fake channel of jupyter_client: message i can be received from ``at[i]`` s after the channel was
    made; ``get_msg(timeout)`` waits for the next one at most ``timeout`` s, else raises queue.Empty."""

    def __init__(self, messages, at):
        self.messages, self.at, self.t0 = list(messages), list(at), time.monotonic()

    async def get_msg(self, timeout=None):
        now = time.monotonic() - self.t0
        if not self.messages or (timeout is not None and self.at[0] > now + timeout):
            await asyncio.sleep(timeout)
            raise queue.Empty
        await asyncio.sleep(max(0.0, self.at[0] - now))
        self.at.pop(0)
        return self.messages.pop(0)


def _message(msg_type, parent, **content):
    return {"msg_type": msg_type, "parent_header": {"msg_id": parent}, "content": content}


@pytest.mark.parametrize("lost_idle", [False, True])
def test_wait_for_ready_flushes_iopub_up_to_the_idle_status_of_the_answered_kernel_info(lost_idle):
    # the first kernel_info is answered before IOPub connects (at 0.25 s): a second is sent at 0.2 s; its
    # status messages follow the welcome, and 0.1 s after them a message that the next request (an
    # execute) makes, which is not the flush's to take (jupyter_client's flush, until 0.2 s of silence, takes it)
    later = _message("stream", "execute-1", text="x")
    statuses = [_message("status", "info-2", execution_state="busy")] + (
        [] if lost_idle else [_message("status", "info-2", execution_state="idle")])

    class Client(ks.ReadyKernelClient):
        sent = []
        shell_channel = _Channel([_message("kernel_info_reply", "info-1"), _message("kernel_info_reply", "info-2")],
                                 [0.0, 0.2])
        iopub_channel = _Channel([_message("iopub_welcome", None), *statuses, later],
                                 [0.25] * (1 + len(statuses)) + [0.35])

        def kernel_info(self):
            self.sent.append(f"info-{len(self.sent) + 1}")
            return self.sent[-1]

        def _handle_kernel_info_reply(self, msg):
            self.answered = msg["parent_header"]["msg_id"]

        async def _async_is_alive(self):
            return True

    client = Client()
    asyncio.run(client.wait_for_ready(timeout=10))
    assert client.sent == ["info-1", "info-2"] and client.answered == "info-2"
    # the idle status lost, the flush ends at 0.2 s of silence, as jupyter_client's, having taken the later
    # message; else it stops at the idle status and leaves that message to its own request
    assert Client.iopub_channel.messages == ([] if lost_idle else [later])


def test_the_end_of_a_kernel_is_polled_every_10_ms(monkeypatch):
    # shutdown_kernel kills the kernel and polls until it is gone: the server reports a killed child within
    # milliseconds, so the manager polls at 10 ms (jupyter_client's 100 ms made every job sleep 0.1 s)
    km = ks.ForkingKernelManager(kernel_name="python3")
    alive, slept = iter([True, True, False]), []

    async def is_alive():
        return next(alive)

    real_sleep = asyncio.sleep

    async def sleep(seconds):
        slept.append(seconds)
        await real_sleep(0)

    monkeypatch.setattr(km, "_async_is_alive", is_alive)
    monkeypatch.setattr(asyncio, "sleep", sleep)
    asyncio.run(km._async_wait())
    assert slept == [0.01, 0.01]
