"""What a kernel forked from a preloaded parent would save a figure notebook (issue 12: the figures stage).

    python benchmarks/forked_kernel.py [--notebook notebooks/fig02_modal_masses.ipynb] [--repeat 3]

Every figure is its own papermill job with a fresh kernel (so that a changed config section reruns that figure
only), and each fresh kernel pays the interpreter's start, IPython's and ipykernel's imports, and the notebook's own
imports (numpy, matplotlib, pandas, scipy, sloshrom) before any work. This measures, in one run and alternating,
the notebook's code cells (its parameters cell as written, the output stem moved to a temporary folder) executed

* ``fresh``: in a kernel started as jupyter_client starts one (``python -m ipykernel_launcher -f CONN``), and
* ``forked``: in a kernel forked from this process after it imported IPython, ipykernel, numpy, matplotlib (with
  the inline backend), pandas, scipy.optimize and the notebook's sloshrom modules — what a fork server started
  once per Snakemake run would give each notebook job,

and prints for each the time until the kernel answers, the time of the cells, and the CPU seconds of the kernel
process (user + system, from the exit status), best of ``--repeat``, with the ratio forked / fresh. It changes
nothing in the workflow: it is the measurement behind :mod:`sloshrom.pipeline.kernel_server`, which forks the
figure jobs' kernels (and the jobs) from such a preloaded process.
"""

from __future__ import annotations

import argparse
import importlib
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PRELOAD = ("IPython", "ipykernel.kernelapp", "numpy", "matplotlib", "pandas", "scipy.optimize")


def _cells(notebook: Path, out_dir: Path) -> list[str]:
    import nbformat

    nb = nbformat.read(notebook, as_version=4)
    code = [c.source for c in nb.cells if c.cell_type == "code"]
    code[0] += f'\noutput_stem = "{out_dir.as_posix()}/figure"'
    return code


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(mode: str, cells: list[str], tmp: Path) -> tuple[float, float, float]:
    """(seconds until the kernel is ready, seconds of the cells, CPU seconds of the kernel process)."""
    from jupyter_client import BlockingKernelClient
    from jupyter_client.connect import write_connection_file

    cpu0, t0 = _children_cpu(), time.perf_counter()
    conn, _ = write_connection_file(fname=str(tmp / f"kernel-{mode}.json"))
    if mode == "forked":
        pid = os.fork()
        if pid == 0:  # the kernel: what a fork server's child would run
            try:
                os.setsid()
                devnull = os.open(os.devnull, os.O_WRONLY)  # its banner, as the fresh kernel's goes nowhere
                os.dup2(devnull, 1)
                os.dup2(devnull, 2)
                from ipykernel.kernelapp import IPKernelApp

                app = IPKernelApp.instance()
                app.initialize(["-f", conn, "--log-level=ERROR"])
                app.start()
            finally:
                os._exit(0)
    else:
        pid = subprocess.Popen([sys.executable, "-m", "ipykernel_launcher", "-f", conn, "--log-level=ERROR"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).pid
    kc = BlockingKernelClient(connection_file=conn)
    kc.load_connection_file()
    kc.start_channels()
    try:
        kc.wait_for_ready(timeout=60)
        t1 = time.perf_counter()
        for code in cells:
            reply = kc.execute_interactive(code, timeout=600, output_hook=lambda msg: None)
            if reply["content"]["status"] != "ok":
                raise RuntimeError(f"{mode} kernel: a cell failed: {reply['content'].get('evalue')}")
        t2 = time.perf_counter()
    finally:  # the kernel always goes, a failed cell or not
        kc.shutdown()
        kc.stop_channels()
        deadline = time.monotonic() + 10
        while os.waitpid(pid, os.WNOHANG) == (0, 0):
            if time.monotonic() > deadline:
                os.kill(pid, 9)
                os.waitpid(pid, 0)
                break
            time.sleep(0.02)
    return t1 - t0, t2 - t1, _children_cpu() - cpu0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--notebook", default="notebooks/fig02_modal_masses.ipynb", help="a figure notebook")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each kind (alternating); the best is kept")
    a = ap.parse_args(argv)
    notebook = (ROOT / a.notebook).resolve()
    # the kernels run this checkout's library with the workflow's environment (sloshrom.pipeline.commands)
    os.environ["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")
    sys.path.insert(0, str(ROOT / "src"))
    if os.environ.get("PYTHONHASHSEED") != "0":  # the notebooks' hash seed, for this process (the fork) too
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        cells = _cells(notebook, tmp)
        # the fork server's preload, done once (not timed per notebook): as ipykernel does, inline backend first
        os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
        t = time.perf_counter()
        for name in PRELOAD:
            importlib.import_module(name)
        from sloshrom.pipeline.dependencies import notebook_code, notebook_modules

        for mod in sorted(notebook_modules(ROOT, notebook_code(notebook))):
            importlib.import_module(mod)
        print(f"preload (once per run): {time.perf_counter() - t:.2f} s")
        best = {}
        for _ in range(a.repeat):
            for mode in ("fresh", "forked"):
                r = run(mode, cells, tmp)
                best[mode] = r if mode not in best else tuple(min(x, y) for x, y in zip(best[mode], r))
    print(f"{notebook.relative_to(ROOT)}: best of {a.repeat}")
    print(f"{'kernel':8s} {'ready s':>8s} {'cells s':>8s} {'CPU s':>7s}")
    for mode, (ready, cells_s, cpu) in best.items():
        print(f"{mode:8s} {ready:8.2f} {cells_s:8.2f} {cpu:7.2f}")
    print(f"forked / fresh CPU: {best['forked'][2] / best['fresh'][2]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
