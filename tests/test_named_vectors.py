"""The names of the systems' vectors: per-axis fields, their indices and
slices, per-axis views, and `vector` filling every field by name."""

import numpy as np
import pytest
from pydrake.common.containers import namedview

from systems.named_vectors import (AXES, axis_fields, axis_slice, field_index, per_axis_view,
                                   vector)

View = namedview("View", ["mass"] + axis_fields("com", "gravity") + ["tag"])


def test_per_axis_fields_and_their_places():
    assert AXES == "xyz"
    assert axis_fields("com", "gravity") == ["com_x", "com_y", "com_z",
                                             "gravity_x", "gravity_y", "gravity_z"]
    assert field_index(View, "tag") == 7
    assert axis_slice(View, "gravity") == slice(4, 7)
    values = np.arange(8.0)
    view = View(values)
    np.testing.assert_array_equal(values[axis_slice(View, "com")],
                                  [view.com_x, view.com_y, view.com_z])


def test_an_axis_slice_needs_its_axes_consecutive():
    Shuffled = namedview("Shuffled", ["p_x", "q_x", "p_y", "p_z"])
    with pytest.raises(ValueError, match="p's axes are not consecutive in Shuffled"):
        axis_slice(Shuffled, "p")


def test_a_per_axis_view_is_axis_after_axis():
    view, slices = per_axis_view("Gains", ["k", "b", "lam"])
    assert view.get_fields()[:4] == ("k_x", "b_x", "lam_x", "k_y")
    values = np.arange(9.0)
    gains = view(values)
    for axis, part in zip(AXES, slices):
        np.testing.assert_array_equal(values[part], [getattr(gains, f"{e}_{axis}")
                                                     for e in ("k", "b", "lam")])


def test_vector_fills_every_field_by_name():
    out = vector(View, mass=2.0, com=[0.1, 0.2, 0.3], gravity=-9.81, tag=7.0)
    view = View(out)
    assert view.mass == 2.0 and view.tag == 7.0
    assert [view.com_x, view.com_y, view.com_z] == [0.1, 0.2, 0.3]
    assert [view.gravity_x, view.gravity_y, view.gravity_z] == [-9.81] * 3  # one for all
    assert out.dtype == float
    with pytest.raises(ValueError, match=r"View: no value for \['gravity_x', 'gravity_y', "
                                         r"'gravity_z', 'tag'\]"):
        vector(View, mass=2.0, com=0.0)
