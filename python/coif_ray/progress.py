"""Progress of a run, read from the shared output folder: a sample is done once its
sample.json exists (`coif dataset` writes it last, atomically)."""
import os
import time

from .shards import sample_id


def _record(out: str, index: int) -> str:
    return os.path.join(out, "samples", sample_id(index), "sample.json")


def format_duration(seconds: float) -> str:
    s = int(round(seconds))
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{s // 60 % 60:02d}m"


class Progress:
    """Samples done of a run's [start, start + count), its rate and the time left."""

    def __init__(self, out: str, start: int, count: int, clock=time.monotonic):
        self.out, self.count, self.clock = out, count, clock
        self.todo = {i for i in range(start, start + count) if not os.path.exists(_record(out, i))}
        self.before = count - len(self.todo)  # done by an earlier run: not part of the rate
        self.began = clock()

    @property
    def done(self) -> int:
        return self.count - len(self.todo)

    def finished(self, first: int, count: int) -> None:
        """A shard's task returned: its samples are done."""
        self.todo.difference_update(range(first, first + count))

    def poll(self, running: list[tuple[int, int]]) -> None:
        """Looks for the records of samples in the running shards."""
        for first, count in running:
            for i in range(first, first + count):
                if i in self.todo and os.path.exists(_record(self.out, i)):
                    self.todo.discard(i)

    def line(self) -> str:
        made, elapsed = self.done - self.before, self.clock() - self.began
        text = f"{self.done}/{self.count} samples"
        if made > 0 and elapsed > 0:
            rate = made / elapsed
            text += f", {rate * 60:.1f} a minute, {format_duration(len(self.todo) / rate)} left"
        return text
