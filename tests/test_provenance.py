"""Figures and result files name their command and machine."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from tether_env import provenance  # noqa: E402


def test_command_line_of_a_script_and_quoting(monkeypatch):
    monkeypatch.setattr(sys.modules["__main__"], "__spec__", None, raising=False)
    assert provenance.command_line(["train.py", "--env-kwargs", "duration=0.5", "a b"]) == \
        "python train.py --env-kwargs duration=0.5 'a b'"


def test_command_line_of_a_module(monkeypatch):
    class Spec:
        name = "agents.evaluate"

    monkeypatch.setattr(sys.modules["__main__"], "__spec__", Spec(), raising=False)
    assert provenance.command_line(["/x/agents/evaluate.py", "--task", "retrieval"]) == \
        "python -m agents.evaluate --task retrieval"


def test_stamp_names_command_and_machine():
    fig, ax = plt.subplots(2, 1)
    ax[0].plot([0, 1], [0, 1])
    provenance.stamp_figure(fig, "python -m agents.evaluate --task stationkeeping")
    texts = [t.get_text() for t in fig.texts]
    plt.close(fig)
    assert len(texts) == 1
    assert texts[0].startswith("python -m agents.evaluate --task stationkeeping  |  ")
    assert provenance.cpu_model() in texts[0] and f"{provenance.cores_available()} cores" in texts[0]
    m = provenance.machine()
    assert m["cpu_count"] >= m["cpus_available"] >= 1
