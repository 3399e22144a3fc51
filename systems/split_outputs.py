"""Build a Diagram around one system whose single vector output is split into
named output ports (how the SymbolicVectorSystems here get Drake-style named
ports)."""

from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Demultiplexer


def build_with_split_outputs(diagram, name, system, input_name, outputs):
    """Build `system` (added as `name`) into `diagram` (a Diagram being
    constructed), with its input port exported as `input_name` and its
    output split into `outputs`, a list of (port name, size) in order.
    Returns the system as added."""
    builder = DiagramBuilder()
    added = builder.AddNamedSystem(name, system)
    split = builder.AddNamedSystem("split", Demultiplexer([size for _, size in outputs]))
    builder.Connect(added.get_output_port(), split.get_input_port())
    builder.ExportInput(added.get_input_port(), input_name)
    for i, (port_name, _) in enumerate(outputs):
        builder.ExportOutput(split.get_output_port(i), port_name)
    builder.BuildInto(diagram)
    return added
