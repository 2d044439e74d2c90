"""The named-layout description: offsets, slices and errors."""

import numpy as np
import pytest

from fdc_cli.layout import Layout


def test_blocks_are_laid_end_to_end():
    layout = Layout("type", ("params", 10), "on", "ramp")
    assert [b.offset for b in layout] == [0, 1, 11, 12]
    assert layout.size == 13 and len(layout) == 4
    assert layout.slice("params") == slice(1, 11)
    assert layout.names == ("type", "params", "on", "ramp")


def test_a_layout_can_start_after_another():
    head = Layout(("states", 12), "ground")
    tail = Layout(("gusts", 2), ("filters", 5), start=head.stop)
    assert tail.offset("gusts") == 13 and tail.stop == 20 and tail.size == 7


def test_slices_address_the_packed_vector():
    layout = Layout(("a", 2), ("b", 3), ("empty", 0), "c")
    vector = np.arange(layout.size, dtype=float)
    assert vector[layout.slice("b")].tolist() == [2.0, 3.0, 4.0]
    assert vector[layout.slice("empty")].size == 0
    assert vector[layout.offset("c")] == 5.0


def test_unknown_and_repeated_names_are_errors():
    with pytest.raises(ValueError, match="twice"):
        Layout("a", "a")
    with pytest.raises(KeyError, match="blocks: a, b"):
        Layout("a", "b")["c"]


def test_offsets_unpack_into_index_constants():
    first, params, on, ramp = Layout("type", ("params", 10), "on", "ramp").offsets()
    assert (first, params, on, ramp) == (0, 1, 11, 12)
    assert Layout("a", "b", start=5).offsets() == (5, 6)
