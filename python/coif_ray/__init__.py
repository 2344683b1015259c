"""Coif datasets on a Ray cluster: `python -m coif_ray --help`."""
from .shards import shard_ranges, shard_size

__all__ = ["shard_ranges", "shard_size"]
