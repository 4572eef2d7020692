"""The local backend of tether_env.parallel.run_cases: order, errors, and no orphaned workers."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from tether_env.parallel import run_cases


def test_results_in_the_order_of_the_items():
    assert run_cases(abs, [-3, 2, -1, 0], workers=2, progress=False) == [3, 2, 1, 0]
    assert run_cases(abs, [], progress=False) == []
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        run_cases(abs, [1], workers=0)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_workers_end_when_the_command_is_killed(tmp_path):
    """A command killed while its worker runs a long job does not leave the worker running."""
    (tmp_path / "slowjob.py").write_text(textwrap.dedent("""
        import os, time
        def job(path):
            with open(path, "w") as f:
                f.write(str(os.getpid()))
            time.sleep(120)
    """))
    pid_file = tmp_path / "worker.pid"
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        import slowjob
        from tether_env.parallel import run_cases
        run_cases(slowjob.job, [{str(pid_file)!r}], workers=1, progress=False)
    """)
    cmd = subprocess.Popen([sys.executable, "-c", script], cwd=os.path.dirname(os.path.dirname(__file__)))
    try:
        deadline = time.time() + 120
        while not (pid_file.exists() and pid_file.read_text()) and time.time() < deadline:
            assert cmd.poll() is None, "the command ended early"
            time.sleep(0.2)
        worker = int(pid_file.read_text())
        assert _alive(worker)
        cmd.send_signal(signal.SIGKILL)
        cmd.wait(timeout=30)
        deadline = time.time() + 20
        while _alive(worker) and time.time() < deadline:
            time.sleep(0.2)
        assert not _alive(worker), "the worker outlived the command"
    finally:
        if cmd.poll() is None:
            cmd.kill()
