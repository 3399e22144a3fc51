"""The scenario schema is written once: every field's range lives in its
metadata, validation reads it, and docs/scenarios.md is generated from it,
over every variant of the station, the environment, the task and the
estimator."""

import dataclasses as dc
import inspect
import math
import re

import pytest

from diagrams import scenario as sc
from diagrams.scenario import Scenario, ScenarioError, load_scenario, schema_markdown
from diagrams.schema import schema_rows, variants
from scripts.scenario_schema import PAGE
from systems.ekf_impedance_estimator import EkfImpedanceEstimator
from systems.hunt_crossley_estimator import HuntCrossleyEstimator
from systems.naive_impedance_estimator import NaiveImpedanceEstimator
from systems.rls_impedance_estimator import RlsImpedanceEstimator


def test_the_schema_page_is_generated_from_the_schema():
    assert PAGE.read_text() == schema_markdown(), "run scripts/scenario_schema.py"


def _struct_fields(schema):
    """Every leaf field of `schema` and of every variant, counted."""
    count = 0
    for f in dc.fields(schema):
        options = variants(f.type)
        if options:
            count += 1 + sum(_struct_fields(v) for v in options)
        elif dc.is_dataclass(f.type):
            count += _struct_fields(f.type)
        else:
            count += 1
    return count


def test_every_field_of_every_variant_is_documented():
    rows = list(schema_rows(Scenario))
    for path, _default, _unit, _allowed, doc in rows:
        assert doc, path
    assert len(rows) == _struct_fields(Scenario)
    paths = {row[0] for row in rows}
    for tag in ("station: !Ur10", "environment: !TiltedPlane", "task: !PressAndSlide",
                "estimator: !BfgsPlane", "estimator: !Ekf", "task: !Press.approach: "
                "!Straight"):
        assert any(p.startswith(tag + ".") for p in paths), tag


@pytest.mark.parametrize("variant, cls", [(sc.Rls, RlsImpedanceEstimator),
                                          (sc.Ekf, EkfImpedanceEstimator),
                                          (sc.HuntCrossley, HuntCrossleyEstimator),
                                          (sc.Naive, NaiveImpedanceEstimator)])
def test_a_peer_variant_carries_its_constructors_defaults(variant, cls):
    """Written once in the constructor and once, with its meaning, in the
    schema: the two cannot drift apart. (lowpass_cutoff_hz is the regressor
    low-pass's in front of the peer, diagrams/estimators.py, off by default;
    a scale-aware field, unset in the schema, carries the constructor's
    absolute default in the variant's ABSOLUTE.)"""
    signature = inspect.signature(cls.__init__).parameters
    assert variant().lowpass_cutoff_hz == 0.0
    names = [f.name for f in dc.fields(variant)
             if f.name not in ("period", "z0", "lowpass_cutoff_hz")]
    assert set(names) == set(signature) - {"self", "period", "z0", "offset"}
    for name in names:
        default = signature[name].default
        expected = list(default) if isinstance(default, tuple) else default
        value = getattr(variant(), name)
        if value is None:
            value = variant.ABSOLUTE[name]
        assert value == expected, name


def outside(allowed):
    """Values just outside a numeric range (none for an unbounded end)."""
    values = []
    if math.isfinite(allowed.lo):
        values.append(allowed.lo if allowed.lo_open else allowed.lo - max(1.0, abs(allowed.lo)))
    if math.isfinite(allowed.hi):
        values.append(allowed.hi if allowed.hi_open else allowed.hi + max(1.0, abs(allowed.hi)))
    return values


# The named scenario a variant's fields are tried on (a variant must go with
# the others around it: a UR10's environment is a model, a plane task takes
# the plane estimator).
BASES = {"station: !Ur10": "ur10_aluminium_plate",
         "environment: !SurfaceModel": "ur10_aluminium_plate",
         "task: !Press.approach: !Straight": "ur10_aluminium_plate",
         "environment: !TiltedPlane": "point_mass_tilted_plane",
         "task: !PressAndSlide": "point_mass_tilted_plane",
         "estimator: !BfgsPlane": "point_mass_tilted_plane",
         "environment: !PatchedPlane": "point_mass_stiffness_map",
         "task: !RasterScan": "point_mass_stiffness_map"}
_PART = re.compile(r"^(\w+)(?:: (!\w+))?$")


def _override(path, value):
    """The YAML text that sets the schema table's `path` (`a.b: !Tag.c`) to
    value, with its variants' tags."""
    text = repr(value)
    parts = path.split(".")
    name = parts.pop()
    for part in reversed(parts):
        key, tag = _PART.match(part).groups()
        text = f"{{{name}: {text}}}"
        if tag is not None:
            text = f"{tag} {text}"
        name = key
    return f"{{{name}: {text}}}"


def _leaf_cases(schema, path=""):
    for f in dc.fields(schema):
        name = f"{path}.{f.name}" if path else f.name
        options = variants(f.type)
        if options:
            for v in options:
                yield from _leaf_cases(v, f"{name}: !{v.__name__}")
            continue
        if dc.is_dataclass(f.type):
            yield from _leaf_cases(f.type, name)
            continue
        allowed = f.metadata.get("allowed")
        if allowed is None or allowed.choices:
            continue
        default = getattr(schema(), f.name)
        if default is None:  # a scale-aware field, unset: its absolute default
            default = schema.ABSOLUTE[f.name]
        for x in outside(allowed):
            yield name, f.metadata.get("size"), default, x


def _base_of(path):
    for prefix, base in BASES.items():
        if path.startswith(prefix + ".") or path.startswith(prefix + ": "):
            return base
    return "paper_sim1"


def _error_path(path):
    """The path an error names: the table's path without its tags."""
    return re.sub(r": !\w+", "", path)


CASES = list(_leaf_cases(Scenario))


@pytest.mark.parametrize("path, size, default, value", CASES)
def test_every_range_of_every_variant_is_enforced_and_named(path, size, default, value):
    base = _base_of(path)
    if size is None:
        over, expected = _override(path, value), _error_path(path)
    else:
        over, expected = _override(path, [value] + list(default)[1:]), \
            _error_path(path) + "[0]"
    with pytest.raises(ScenarioError) as info:
        load_scenario(base, over)
    assert str(info.value).startswith(expected), (over, str(info.value))
