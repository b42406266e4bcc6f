"""Ctrl+C stops a long run or sweep with KeyboardInterrupt, soon."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

SCRIPT = """
import sys, time, pygaitlab
print("started", flush=True)
start = time.perf_counter()
try:
    {call}
except KeyboardInterrupt:
    print("interrupted after %.2f s" % (time.perf_counter() - start), flush=True)
    sys.exit(0)
print("finished", flush=True)
sys.exit(3)
"""

CALLS = {
    "run": 'pygaitlab.run(preset="case2-smc", steps=1000000, every=100000)',
    "sweep": 'pygaitlab.sweep(preset="case2-smc", steps=1000, x="controller.k=0:40:64")',
}


@pytest.mark.parametrize("what", sorted(CALLS))
def test_ctrl_c_interrupts(what, tmp_path):
    proc = subprocess.Popen(
        [sys.executable, "-c", SCRIPT.format(call=CALLS[what])],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=tmp_path,
    )
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "started"
    time.sleep(1.0)
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    waited = time.perf_counter() - sent
    assert proc.returncode == 0, (out, err)
    assert out.startswith("interrupted after"), (out, err)
    # a run stops at its next sample, a sweep when each core's cell notices
    assert waited < 5.0, f"{what} took {waited:.2f} s to stop"
