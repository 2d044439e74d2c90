"""Your own flight-control laws: the `control:` section of a scenario, compiled into the loop.

    schema.py         the section (references, outputs, actuators); blocks.py the block types
    graph.py          the wiring: names, the order of evaluation, algebraic loops
    linear.py         linear blocks as state-space realisations, their discretisation
    encode.py         the section -> the arrays the loop reads (layout.py: their rows)
    kernels.py        the compiled evaluation in the loop; block_kernels.py one block's math
    arrays.py         the members' controllers stacked for the loop
    signals.py        the signal bus the blocks read

Reference: docs/control-laws.md; docs/control-blocks.md (generated).
"""
