"""The Ray task: one shard of samples, made by `coif dataset` on the node that runs it."""
import ctypes
import os
import resource
import signal
import socket
import subprocess
import sys

#: Characters of the command's stderr a failure keeps (its `coif: …` line is at the end).
STDERR_TAIL = 2000


class ShardFailed(Exception):
    """`coif dataset` failed on a shard in a way a retry may mend (exit 1, or killed)."""


class ShardRefused(Exception):
    """`coif dataset` refused the shard's command line (exit 2): every retry would too."""


def _die_with_parent() -> None:
    # If Ray kills this task's worker, the kernel kills its coif too: a retry never races an
    # orphan on the same samples. Linux only; elsewhere the orphan finishes its sample and exits.
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def shard_command(coif: list[str], recipe: str, out: str, first: int, count: int) -> list[str]:
    return [*coif, "dataset", recipe, "-o", out, "--start", str(first), "--count", str(count), "--workers", "1"]


def run_shard(coif: list[str], recipe: str, out: str, first: int, count: int) -> dict:
    """Makes samples [first, first + count) of the recipe into `out`. Returns the CPU seconds its
    coif took, and those this worker has taken in all (its process, by id): Ray reaps neither."""
    with subprocess.Popen(
        shard_command(coif, recipe, out, first, count),
        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
        preexec_fn=_die_with_parent,
    ) as proc:
        stderr = proc.stderr.read()
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode == 0:
        me = resource.getrusage(resource.RUSAGE_SELF)
        return {"coif_cpu": usage.ru_utime + usage.ru_stime, "worker": f"{socket.gethostname()}:{os.getpid()}", "worker_cpu": me.ru_utime + me.ru_stime}
    tail = stderr.decode("utf-8", "replace").strip()[-STDERR_TAIL:]
    last = tail.splitlines()[-1] if tail else "(no message)"
    how = f"killed by signal {-proc.returncode}" if proc.returncode < 0 else f"exit code {proc.returncode}"
    where = f"samples {first}-{first + count - 1}"
    if proc.returncode == 2:
        raise ShardRefused(f"{where}: coif dataset refused its options ({how}): {last}")
    raise ShardFailed(f"{where}: coif dataset failed ({how}): {last}")
