"""The scenario schema is written once: every field's range lives in its
metadata, validation reads it, and docs/scenarios.md is generated from it."""

import dataclasses as dc
import math

import pytest
import yaml

from diagrams.scenario import (Scenario, ScenarioError, load_scenario, schema_markdown,
                               schema_rows, sections)
from scripts.scenario_schema import PAGE


def test_the_schema_page_is_generated_from_the_schema():
    assert PAGE.read_text() == schema_markdown(), "run scripts/scenario_schema.py"


def test_every_field_is_documented():
    for section, config in sections(Scenario()):
        for f in dc.fields(config):
            if not dc.is_dataclass(f.type):
                assert f.metadata.get("doc"), f"{section}.{f.name}"
    assert len(list(schema_rows())) == sum(
        1 for _, c in sections(Scenario()) for f in dc.fields(c) if not dc.is_dataclass(f.type))


def outside(allowed):
    """Values just outside a numeric range (none for an unbounded end)."""
    values = []
    if math.isfinite(allowed.lo):
        values.append(allowed.lo if allowed.lo_open else allowed.lo - max(1.0, abs(allowed.lo)))
    if math.isfinite(allowed.hi):
        values.append(allowed.hi if allowed.hi_open else allowed.hi + max(1.0, abs(allowed.hi)))
    return values


def nested(path, value):
    *head, last = path.split(".")
    tree = {last: value}
    for key in reversed(head):
        tree = {key: tree}
    return tree


CASES = []
for _section, _config in sections(Scenario()):
    for _f in dc.fields(_config):
        _allowed = _f.metadata.get("allowed")
        if _allowed is None or _allowed.choices:
            continue
        _path = f"{_section}.{_f.name}" if _section else _f.name
        for _x in outside(_allowed):
            CASES.append((_path, _f.metadata["size"], _x))


@pytest.mark.parametrize("path, size, value", CASES)
def test_every_range_is_enforced_and_named(path, size, value):
    station = "ur10_aluminium_plate" if path.startswith("ur10.") else "paper_sim1"
    if size is None:
        over = nested(path, value)
        expected = path
    else:
        section, name = path.split(".")
        current = list(getattr(load_scenario(station), section).__dict__[name])
        current[0] = value
        over = nested(path, current)
        expected = f"{path}[0]"
    with pytest.raises(ScenarioError) as info:
        load_scenario(station, yaml.safe_dump(over, default_flow_style=True))
    assert str(info.value).startswith(expected), str(info.value)
