"""How a run's samples are cut into shards, which the workers (one a CPU) are given one at a time."""
import math

#: Shards per CPU. A worker keeps its coif between shards, so a shard costs a line each way:
#: two a CPU let the faster nodes take the last shards from the slow, and a retry redo less.
SHARDS_PER_CPU = 2
#: A shard at most this many samples: a run of thousands still spreads over the cluster, and a
#: node that is slow or lost holds back at most one shard. Retrying a shard costs little whatever
#: its size: the rerun skips the samples it had finished and redoes only the one it was making.
MAX_SHARD = 32


def shard_size(count: int, cpus: int) -> int:
    """Samples per shard for `count` samples on a cluster with `cpus` CPUs."""
    if count <= 0:
        return 1
    return max(1, min(MAX_SHARD, math.ceil(count / (SHARDS_PER_CPU * max(1, cpus)))))


def shard_ranges(start: int, count: int, size: int) -> list[tuple[int, int]]:
    """[start, start + count) cut into (first, count) pieces of at most `size`, in order."""
    return [(k, min(size, start + count - k)) for k in range(start, start + count, size)]


def sample_id(index: int) -> str:
    """The folder name of sample `index` under DIR/samples, as `coif dataset` names it."""
    return f"s{index:06d}"
