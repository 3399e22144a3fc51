"""Names for the entries of the systems' state and parameter vectors.

Each vector is described by a `pydrake.common.containers.namedview` with one
field per scalar; a per-axis quantity q is the three fields q_x, q_y, q_z.
Code that is not run every step reads a vector through its view. The
per-step updates loop over the axes on plain lists, and read them through
the indices and slices derived here from the same views' fields: a view
there costs a Python property call per read.
"""

import numpy as np
from pydrake.common.containers import namedview

AXES = "xyz"


def axis_fields(*names):
    """The fields name_x, name_y, name_z of each per-axis name, in order."""
    return [f"{name}_{axis}" for name in names for axis in AXES]


def field_index(view, field):
    """The index of `field` in the vectors `view` (a namedview class) names."""
    return view.get_fields().index(field)


def axis_slice(view, name):
    """The slice of the per-axis quantity `name` (its fields name_x, name_y,
    name_z, consecutive) in the vectors `view` names."""
    start = field_index(view, f"{name}_x")
    if view.get_fields()[start:start + 3] != tuple(axis_fields(name)):
        raise ValueError(f"{name}'s axes are not consecutive in {view.__name__}")
    return slice(start, start + 3)


def per_axis_view(name, entries):
    """A namedview of `entries` per axis, axis after axis (entry_x, ...,
    entry_y, ...), and the slice of each axis's entries."""
    view = namedview(name, [f"{e}_{axis}" for axis in AXES for e in entries])
    return view, tuple(slice(field_index(view, f"{entries[0]}_{axis}"),
                             field_index(view, f"{entries[-1]}_{axis}") + 1)
                       for axis in AXES)


def vector(view, **values):
    """A float array of the vectors `view` names, every field given by name:
    a scalar field by its own name, a per-axis quantity q (fields q_x, q_y,
    q_z) by q, as one value for all three axes or as three."""
    fields = view.get_fields()
    out = np.zeros(len(fields))
    given = set()
    for name, value in values.items():
        if name in fields:
            out[fields.index(name)] = value
            given.add(name)
        else:
            out[axis_slice(view, name)] = np.broadcast_to(np.asarray(value, float), (3,))
            given.update(axis_fields(name))
    missing = [f for f in fields if f not in given]
    if missing:
        raise ValueError(f"{view.__name__}: no value for {missing}")
    return out
