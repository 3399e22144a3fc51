"""build_with_split_outputs alone: one system's input exported by name, its
vector output split, in order, into named ports of the given sizes."""

import numpy as np
import pytest
from pydrake.systems.framework import Diagram
from pydrake.systems.primitives import MatrixGain

from systems.split_outputs import build_with_split_outputs

GAIN = np.arange(12.0).reshape(6, 2)  # 2 in, 6 out


class Split(Diagram):
    def __init__(self, outputs):
        Diagram.__init__(self)
        self.inner = build_with_split_outputs(self, "law", MatrixGain(GAIN), "u", outputs)


def test_the_output_is_split_into_named_ports_in_order():
    diagram = Split([("position", 3), ("flag", 1), ("gains", 2)])
    assert [diagram.get_input_port(i).get_name()
            for i in range(diagram.num_input_ports())] == ["u"]
    assert [(diagram.get_output_port(i).get_name(), diagram.get_output_port(i).size())
            for i in range(diagram.num_output_ports())] == [
        ("position", 3), ("flag", 1), ("gains", 2)]
    assert diagram.GetSubsystemByName("law") is diagram.inner
    context = diagram.CreateDefaultContext()
    u = np.array([0.5, -2.0])
    diagram.GetInputPort("u").FixValue(context, u)
    y = GAIN @ u
    np.testing.assert_array_equal(diagram.GetOutputPort("position").Eval(context), y[:3])
    np.testing.assert_array_equal(diagram.GetOutputPort("flag").Eval(context), y[3:4])
    np.testing.assert_array_equal(diagram.GetOutputPort("gains").Eval(context), y[4:])


def test_sizes_that_do_not_add_up_to_the_output_are_refused():
    with pytest.raises(RuntimeError):
        Split([("position", 3), ("flag", 1)])
