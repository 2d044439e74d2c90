"""Named layouts: the one description of how values are packed into a float vector or row.

The compiled loop passes states, signals and parameters as flat float64 arrays. Each such
vector is described once, as named blocks laid end to end, and every index, slice, name list
and HDF5 group is derived from that description, never written by hand. Module-level integer
constants derived from a layout (``SIG_STATES = SIGNALS.offset("states")``) are compile-time
constants for numba, so named access costs nothing in the kernels.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass


@dataclass(frozen=True)
class Block:
    """One named block of a layout: `size` consecutive elements from `offset`."""

    name: str
    offset: int
    size: int

    @property
    def stop(self) -> int:
        return self.offset + self.size

    @property
    def slice(self) -> slice:
        return slice(self.offset, self.stop)


class Layout:
    """Named blocks laid end to end; a bare name is a block of one element.

    >>> row = Layout("type", ("params", 10), "on", "ramp")
    >>> row.offset("on"), row.size
    (11, 13)
    """

    def __init__(self, *blocks: str | tuple[str, int], start: int = 0):
        self._blocks: dict[str, Block] = {}
        offset = start
        for item in blocks:
            name, size = (item, 1) if isinstance(item, str) else item
            if name in self._blocks:
                raise ValueError(f"layout: block {name!r} defined twice")
            if size < 0:
                raise ValueError(f"layout: block {name!r} has a negative size")
            self._blocks[name] = Block(name, offset, int(size))
            offset += int(size)
        self.start = start
        self.stop = offset

    @property
    def size(self) -> int:
        """Number of elements from `start` to the end of the last block."""
        return self.stop - self.start

    def __getitem__(self, name: str) -> Block:
        try:
            return self._blocks[name]
        except KeyError:
            known = ", ".join(self._blocks)
            raise KeyError(f"layout has no block {name!r} (blocks: {known})") from None

    def __contains__(self, name: object) -> bool:
        return name in self._blocks

    def __iter__(self) -> Iterator[Block]:
        return iter(self._blocks.values())

    def __len__(self) -> int:
        return len(self._blocks)

    def offset(self, name: str) -> int:
        return self[name].offset

    def slice(self, name: str) -> slice:
        return self[name].slice

    def offsets(self) -> tuple[int, ...]:
        """The offset of every block, in order (to unpack into named index constants)."""
        return tuple(b.offset for b in self)

    @property
    def names(self) -> tuple[str, ...]:
        """The block names, in order."""
        return tuple(self._blocks)

    def __repr__(self) -> str:
        inner = ", ".join(f"{b.name}[{b.offset}:{b.stop}]" for b in self)
        return f"Layout({inner})"
