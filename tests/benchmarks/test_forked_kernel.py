"""benchmarks/forked_kernel.py: the notebook's cells it runs, and one run of each kind of kernel (no timing is
asserted: speed is the benchmark's to report)."""
import importlib.util
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _bench():
    spec = importlib.util.spec_from_file_location("forked_kernel", ROOT / "benchmarks" / "forked_kernel.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_cells_are_the_notebooks_with_the_output_in_the_temporary_folder(tmp_path):
    cells = _bench()._cells(ROOT / "notebooks" / "fig02_modal_masses.ipynb", tmp_path)
    assert cells[0].endswith(f'\noutput_stem = "{tmp_path.as_posix()}/figure"') and "parameters" not in cells[0]
    assert any("save_figure" in c for c in cells) and len(cells) > 3


@pytest.mark.parametrize("mode", ["fresh", "forked"])
def test_each_kind_of_kernel_executes_the_cells_in_this_checkouts_library(tmp_path, mode):
    from jupyter_client.kernelspec import KernelSpecManager

    if "python3" not in KernelSpecManager().find_kernel_specs():
        pytest.skip("no python3 Jupyter kernel (ipykernel) in this environment")
    out = tmp_path / "where.txt"
    code = ["import sloshrom, os", f"open({str(out)!r}, 'w').write(sloshrom.__file__ + ' ' + str(os.getpid()))"]
    ready, cells, cpu = _bench().run(mode, code, tmp_path)
    where, pid = out.read_text().split()
    assert ready > 0 and cells > 0 and cpu > 0 and int(pid) != os.getpid()      # a kernel process of its own
    assert Path(where).resolve().is_relative_to((ROOT / "src").resolve())
    with pytest.raises(RuntimeError, match="a cell failed"):
        _bench().run(mode, ["1 / 0"], tmp_path)
