"""How a run's samples are cut into Ray tasks."""
import math

#: Shards per CPU of the cluster: enough for the faster nodes to take over the slower ones' work
#: near the end, few enough that each shard's start (a Node.js process, about 2 s) stays small
#: against its samples.
SHARDS_PER_CPU = 4
#: A shard at most this many samples: a run of thousands still spreads over the cluster and
#: reports progress as shards end. Retrying a shard costs little whatever its size, as the
#: rerun skips the samples it already finished and redoes only the one it was making.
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
