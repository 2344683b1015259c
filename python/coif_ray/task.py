"""The Ray worker: one CPU's `coif dataset … --stdin-shards`, kept between the shards it is given."""
import ctypes
import os
import signal
import socket
import subprocess
import sys
import tempfile

#: Characters of the command's stderr a failure keeps (its `coif: …` line is at the end).
STDERR_TAIL = 2000


class ShardFailed(Exception):
    """`coif dataset` failed on a shard in a way a retry may mend (exit 1, or killed)."""


class ShardRefused(Exception):
    """`coif dataset` refused the shard's command line (exit 2): every retry would too."""


def _die_with_parent() -> None:
    # If Ray kills this worker, the kernel kills its coif too: a retry never races an orphan on
    # the same samples. Linux only; elsewhere the orphan finishes its sample and exits.
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def worker_command(coif: list[str], recipe: str, out: str) -> list[str]:
    return [*coif, "dataset", recipe, "-o", out, "--stdin-shards"]


def _cpu_seconds(pid: int) -> float:
    """CPU seconds process `pid` has used (Linux /proc; 0 elsewhere, or once it is gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def _close(proc: subprocess.Popen) -> None:
    """Closes the pipes to and from `proc`, which may have ended with its input unread."""
    for pipe in (proc.stdin, proc.stdout):
        try:
            pipe.close()
        except BrokenPipeError:
            pass


class CoifWorker:
    """Makes shards of a recipe's samples into `out` with one `coif dataset` process, started at
    the first shard (its Node.js start, the recipe's heads and any Chromium are paid once) and
    again after one that failed."""

    def __init__(self, coif: list[str], recipe: str, out: str):
        self.command = worker_command(coif, recipe, out)
        self.proc: subprocess.Popen | None = None
        self.stderr = None
        self.cpu = 0.0  # of the coif processes this worker has ended

    def _start(self) -> subprocess.Popen:
        if self.proc is None:
            self.stderr = tempfile.TemporaryFile()
            self.proc = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.stderr, preexec_fn=_die_with_parent)
        return self.proc

    def close(self, manifest: bool) -> None:
        """Ends this worker's coif; with `manifest`, once it has rebuilt the dataset's manifest
        (one worker does, at the end of a run)."""
        proc = self._start() if manifest else self.proc
        if proc is None:
            return
        self.proc = None
        try:
            if manifest:
                proc.stdin.write(b"manifest\n")
                proc.stdin.flush()
                proc.stdout.readline()
        except BrokenPipeError:
            pass  # it has ended already
        _close(proc)
        proc.wait()
        self.stderr.close()

    def run_shard(self, first: int, count: int) -> dict:
        """Makes samples [first, first + count). Returns the CPU seconds this worker and its coif
        processes have taken so far, with the worker's name: Ray reaps neither."""
        proc = self._start()
        try:
            proc.stdin.write(f"{first} {count}\n".encode())
            proc.stdin.flush()
            answer = proc.stdout.readline()
        except BrokenPipeError:
            answer = b""
        if answer:
            me = os.times()
            return {"worker": f"{socket.gethostname()}:{os.getpid()}", "coif_cpu": self.cpu + _cpu_seconds(proc.pid), "worker_cpu": me.user + me.system}
        # The coif ended: the next shard starts another.
        _, status, usage = os.wait4(proc.pid, 0)
        code = proc.returncode = os.waitstatus_to_exitcode(status)
        self.cpu += usage.ru_utime + usage.ru_stime
        self.proc = None
        _close(proc)
        self.stderr.seek(0)
        tail = self.stderr.read().decode("utf-8", "replace").strip()[-STDERR_TAIL:]
        self.stderr.close()
        last = tail.splitlines()[-1] if tail else "(no message)"
        how = f"killed by signal {-code}" if code < 0 else f"exit code {code}"
        where = f"samples {first}-{first + count - 1}"
        if code == 2:
            raise ShardRefused(f"{where}: coif dataset refused its options ({how}): {last}")
        raise ShardFailed(f"{where}: coif dataset failed ({how}): {last}")
