"""python -m coif_ray: runs samples [start, start + count) of a Coif recipe on a Ray cluster.

One Ray worker a CPU (an actor) keeps a `coif dataset RECIPE -o OUT --stdin-shards` on its node
and is given shards of samples one at a time, into OUT on a filesystem every node shares. A shard
whose coif fails, or whose worker dies (Ray restarts it), is tried again; the rerun skips the
samples already made. Progress
goes to stdout, one line at a time; a failure ends with one `coif-ray: …` line on stderr and
exit code 1 (2 for a mistake in the options).
"""
import argparse
import logging
import os
import signal
import socket
import sys
import threading
import time

from .progress import Progress
from .shards import shard_ranges, shard_size
from .task import CoifWorker, ShardFailed, ShardRefused

#: Seconds between looks at the output folder for samples done.
POLL_S = 1.0
#: Seconds between progress lines when nothing changed.
QUIET_S = 15.0


class Failure(Exception):
    """Ends the run with its message and exit code 1."""


def parse(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m coif_ray", description=__doc__.split("\n\n")[0])
    p.add_argument("--address", required=True, help="the cluster's head, host:port, or auto (RAY_ADDRESS or the cluster started on this machine)")
    p.add_argument("--recipe", required=True, help="the recipe, at a path every node can read")
    p.add_argument("--out", required=True, help="the dataset folder, on a filesystem every node shares")
    p.add_argument("--start", type=int, default=0)
    p.add_argument("--count", type=int, required=True)
    p.add_argument("--shard-size", type=int, help="samples per task (default: about 2 tasks per CPU, at most 32 samples)")
    p.add_argument("--max-retries", type=int, default=3, help="retries of a failed task (default 3)")
    p.add_argument("--connect-timeout", type=float, default=60.0, help="seconds to wait for the cluster (default 60)")
    p.add_argument("coif", nargs=argparse.REMAINDER, help="after --: the command that runs coif on every node, e.g. -- node /opt/coif/bin/coif.mjs")
    args = p.parse_args(argv)
    if args.coif[:1] == ["--"]:
        args.coif = args.coif[1:]
    if not args.coif:
        p.error("give the command that runs coif after --")
    if args.start < 0 or args.count < 1:
        p.error("--start must be 0 or more and --count 1 or more")
    if args.shard_size is not None and args.shard_size < 1:
        p.error("--shard-size must be 1 or more")
    if args.max_retries < 0:
        p.error("--max-retries must be 0 or more")
    return args


def plural(n: int, one: str, many: str = "") -> str:
    return f"{n} {one if n == 1 else many or one + 's'}"


def check_reachable(address: str) -> None:
    """Fails at once, with the reason, where nothing listens at host:port (ray.init would wait for minutes)."""
    host, sep, port = address.rpartition(":")
    if not sep or not port.isdigit():
        raise Failure(f'the Ray address "{address}" is not host:port or auto')
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=10).close()
    except OSError as e:
        raise Failure(f"cannot reach the Ray cluster at {address}: {e.strerror or e}") from None


def connect(ray, address: str, timeout: float) -> None:
    if address != "auto":
        check_reachable(address)

    def give_up() -> None:
        sys.stderr.write(f"coif-ray: the Ray cluster at {address} did not answer within {timeout:g} s\n")
        os._exit(1)

    watchdog = threading.Timer(timeout, give_up)
    watchdog.daemon = True
    watchdog.start()
    package = os.path.dirname(os.path.abspath(__file__))
    try:
        # The package goes to the nodes with the job: they need Ray alone, and run this very code.
        ray.init(address=address, runtime_env={"py_modules": [package]}, logging_level=logging.ERROR, log_to_driver=False)
    except ConnectionError as e:
        raise Failure(f"cannot connect to the Ray cluster at {address}: {str(e).splitlines()[0]}") from None
    finally:
        watchdog.cancel()


def run(args: argparse.Namespace, say) -> None:
    try:
        import ray
    except ImportError:
        raise Failure(f"this Python ({sys.executable}) has no Ray: npm run setup:ray makes .venv-ray with it, or pip install ray") from None
    out, recipe = os.path.abspath(args.out), os.path.abspath(args.recipe)
    connect(ray, args.address, args.connect_timeout)
    cpus = int(ray.cluster_resources().get("CPU", 0))
    nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
    if cpus < 1:
        raise Failure(f"the Ray cluster at {args.address} has no CPUs")
    size = args.shard_size or shard_size(args.count, cpus)
    shards = shard_ranges(args.start, args.count, size)
    say(f"Ray: {plural(cpus, 'CPU')} on {plural(nodes, 'node')}; {plural(len(shards), 'task')} of up to {plural(size, 'sample')}")

    # One worker a CPU, each keeping its coif between shards; a worker whose process dies is
    # restarted by Ray, and the shard it had is tried again.
    worker = ray.remote(num_cpus=1, max_restarts=-1)(CoifWorker)
    workers = [worker.remote(args.coif, recipe, out) for _ in range(min(cpus, len(shards)))]
    queue, tries, idle = list(shards), {}, list(workers)
    pending = {}
    progress = Progress(out, args.start, args.count)
    failed: list[str] = []
    cpu: dict[str, tuple[float, float]] = {}
    said, said_at = None, 0.0
    parent = os.getppid()
    finished = False
    try:
        while queue or pending:
            if os.getppid() != parent:  # the coif command that started this is gone: stop as on Ctrl+C
                raise KeyboardInterrupt
            while idle and queue:
                w, shard = idle.pop(), queue.pop(0)
                pending[w.run_shard.remote(*shard)] = (shard, w)
            ready, _ = ray.wait(list(pending), num_returns=len(pending), timeout=POLL_S)
            for ref in ready:
                shard, w = pending.pop(ref)
                idle.append(w)
                first, count = shard
                try:
                    used = ray.get(ref)
                    progress.finished(first, count)
                    cpu[used["worker"]] = (used["coif_cpu"], used["worker_cpu"])
                    continue
                except ShardRefused as e:
                    raise Failure(str(e.args[0] if e.args else e)) from None
                except ShardFailed as e:
                    why = str(e.args[0] if e.args else e)
                except ray.exceptions.RayError as e:
                    # A task's own error first (its first line names only the task), else Ray's (a worker that died).
                    why = f"samples {first}-{first + count - 1}: {(str(getattr(e, 'cause', None) or e).strip().splitlines() or [type(e).__name__])[0]}"
                tries[shard] = tries.get(shard, 0) + 1
                if tries[shard] <= args.max_retries:
                    queue.insert(0, shard)  # the rerun skips the samples already made
                else:
                    failed.append(why)
            progress.poll([s for s, _ in pending.values()])
            if progress.done != said or time.monotonic() - said_at > QUIET_S:
                say(progress.line())
                said, said_at = progress.done, time.monotonic()
        if not failed:
            # The workers' coifs end, one having rebuilt the manifest.
            ray.get([w.close.remote(k == 0) for k, w in enumerate(workers)])
            finished = True
    finally:
        for stop in (signal.SIGINT, signal.SIGTERM):  # a second Ctrl+C must not cut the cancelling short
            signal.signal(stop, signal.SIG_IGN)
        if not finished:  # on a failure or a stop: end the work still running (a worker's coif dies with it)
            for w in workers:
                ray.kill(w, no_restart=True)
    coif_cpu, worker_cpu = sum(c for c, _ in cpu.values()), sum(w for _, w in cpu.values())
    say(f"CPU: {coif_cpu:.1f} s in coif, {worker_cpu:.1f} s in Ray's workers")
    if failed:
        raise Failure(f"{len(failed)} of {plural(len(shards), 'task')} failed after {plural(args.max_retries, 'retry', 'retries')}; the first: {failed[0]}")


def main(argv: list[str] | None = None) -> int:
    args = parse(sys.argv[1:] if argv is None else argv)
    # A stop (Ctrl+C, or the coif command being ended) cancels the tasks; a rerun resumes.
    signal.signal(signal.SIGTERM, signal.default_int_handler)

    def say(line: str) -> None:
        print(line, flush=True)

    try:
        run(args, say)
        return 0
    except Failure as e:
        sys.stderr.write(f"coif-ray: {e}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("coif-ray: stopped; run the same command again to resume\n")
        return 130


if __name__ == "__main__":
    sys.exit(main())
