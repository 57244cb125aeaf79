"""The example notebook runs from top to bottom (executed with nbclient, so it cannot rot)."""

import pathlib
from typing import Any, Optional
import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")


def test_vibrated_box_notebook_runs(root: pathlib.Path) -> None:
    path = root / "examples" / "notebooks" / "vibrated_box.ipynb"
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": path.parent}})
    client.execute()
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.output_type == "error"]
    images = [o for o in outputs if o.output_type == "display_data" and "image/png" in o.get("data", {})]
    assert len(images) == 4, f"{len(images)} figures"
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "two runs in" in text and "kurtosis: dense" in text
    assert "⟨|ψ₆|⟩" in text, "the freud cell read the GSD trajectory"


def test_interrupting_the_kernel_stops_a_run_and_the_simulation_goes_on(root: pathlib.Path) -> None:
    """Ctrl-C in a notebook is an interrupt of its kernel (SIGINT to the kernel process): sim.run raises
    KeyboardInterrupt between two events and the next cell continues the same simulation."""
    jupyter_client = pytest.importorskip("jupyter_client")
    km, kc = jupyter_client.manager.start_new_kernel(kernel_name="python3")
    try:

        def execute(code: str, interrupt_after: Optional[float] = None) -> Any:
            msg_id = kc.execute(code)
            if interrupt_after is not None:
                import time

                time.sleep(interrupt_after)
                km.interrupt_kernel()
            reply = kc.get_shell_msg(timeout=120)
            while reply["parent_header"].get("msg_id") != msg_id:
                reply = kc.get_shell_msg(timeout=120)
            return reply["content"]

        scene = root / "examples" / "equilibrium.toml"
        setup = execute(f"import granular\nsim = granular.Scene.from_file({str(scene)!r}).build()\nsim.run(until=1.0)")
        assert setup["status"] == "ok", setup
        cut = execute("sim.run(events=50_000_000)", interrupt_after=1.0)
        assert cut["status"] == "error" and cut["ename"] == "KeyboardInterrupt", cut
        after = execute("done = sim.counters['events']\nassert 0 < done < 50_000_000\nsim.run(events=1000)")
        assert after["status"] == "ok", after
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
