"""The config machinery under the scenario schema (diagrams/schema.py):
variants chosen by YAML tags, overrides that keep the variant they
override, one-line errors naming the field, range checks and the schema
table over every variant."""

import dataclasses as dc
import typing

import pytest
from pydrake.common.yaml import yaml_dump_typed

from diagrams.schema import (POSITIVE, Allowed, SchemaError, check_fields, field, load, parse,
                             schema_rows, sections, tag, variants)


@dc.dataclass
class Press:
    force: float = field(10.0, "F_d", "N", POSITIVE)


@dc.dataclass
class Slide:
    force: float = field(10.0, "F_d", "N", POSITIVE)
    distance: float = field(0.03, "how far", "m", Allowed(0.0, 1.0))
    direction: list[float] = field([1.0, 0.0, 0.0], "world", "", Allowed(-1.0, 1.0), 3)


@dc.dataclass
class Inner:
    gain: float = field(2.0, "a gain", "", Allowed(0.0, 5.0))


@dc.dataclass
class Outer:
    duration: float = field(3.0, "simulated time", "s", POSITIVE)
    task: typing.Union[Press, Slide] = field(Press(), "the task")
    inner: Inner = dc.field(default_factory=Inner)


def loaded(text, defaults=None):
    return load(Outer, parse(text), defaults)


def test_a_tag_chooses_the_variant_and_an_untagged_mapping_the_first():
    assert loaded("{task: !Slide {distance: 0.5}}").task == Slide(distance=0.5)
    assert loaded("{task: {force: 3.0}}").task == Press(force=3.0)
    assert variants(Outer.__annotations__["task"]) == (Press, Slide)


def test_an_untagged_override_keeps_the_variant_it_overrides():
    slide = loaded("{task: !Slide {distance: 0.5}}")
    over = loaded("{task: {force: 3.0}}", defaults=slide)
    assert over.task == Slide(force=3.0, distance=0.5)
    # ... including a field only that variant has, and the defaults untouched.
    assert loaded("{task: {distance: 0.25}}", defaults=slide).task.distance == 0.25
    assert slide.task == Slide(distance=0.5)


def test_a_tagged_override_of_another_variant_switches_carrying_the_shared_fields():
    slide = loaded("{task: !Slide {distance: 0.5, force: 3.0}}")
    assert loaded("{task: !Press {}}", defaults=slide).task == Press(force=3.0)
    assert loaded("{task: !Press {force: 4.0}}", defaults=slide).task == Press(force=4.0)
    press = loaded("{task: {force: 5.0}}")
    assert loaded("{task: !Slide {}}", defaults=press).task == Slide(force=5.0)
    assert loaded("{task: !Slide {force: 2.0}}", defaults=slide).task == \
        Slide(force=2.0, distance=0.5)


def test_mistakes_are_one_line_naming_the_field():
    cases = {
        "{task: !Walk {}}": "task: unknown variant !Walk (allowed: !Press, !Slide)",
        "{task: {distance: 0.5}}": "task.distance: unknown field of !Press (allowed: force)",
        "{task: 3}": "task: must be a mapping of fields, tagged with one of !Press, !Slide",
        "{inner: !Press {}}": "inner: takes no tag",
        "{inner: {gain: [1]}}": "inner.gain: must be a number",
        "{durations: 1}": "durations: unknown field (allowed: duration, task, inner)",
        "{task: !Slide {direction: [1, x, 0]}}": "task.direction[1]: must be a number",
        "{task: [": "scenario: not valid YAML",
    }
    for text, start in cases.items():
        with pytest.raises(SchemaError) as info:
            loaded(text)
        message = str(info.value)
        assert message.startswith(start), (text, message)
        assert "\n" not in message


def test_ranges_are_checked_inside_variants_by_path():
    with pytest.raises(SchemaError, match=r"^task\.distance: must be a finite number in "
                                          r"\[0, 1\] \(got 2\.0\)"):
        check_fields(loaded("{task: !Slide {distance: 2.0}}"))
    with pytest.raises(SchemaError, match=r"^task\.direction\[2\]: .* \(got -3\.0\)"):
        check_fields(loaded("{task: !Slide {direction: [0.0, 0.0, -3.0]}}"))
    with pytest.raises(SchemaError, match=r"^inner\.gain: "):
        check_fields(loaded("{inner: {gain: 6.0}}"))
    check_fields(loaded("{task: !Slide {}}"))


def test_sections_walk_into_the_chosen_variant():
    paths = [path for path, _ in sections(loaded("{task: !Slide {}}"))]
    assert paths == ["", "task", "inner"]
    assert isinstance(dict(sections(loaded("{task: !Slide {}}")))["task"], Slide)


def test_the_schema_table_lists_every_variant_and_the_default_tag():
    rows = {row[0]: row for row in schema_rows(Outer)}
    assert rows["task"][1] == "!Press"
    assert "`!Press`, `!Slide`" in rows["task"][3]
    assert {"task: !Press.force", "task: !Slide.force", "task: !Slide.distance",
            "task: !Slide.direction", "inner.gain", "duration"} <= set(rows)
    assert rows["task: !Slide.direction"][3] == "3 x [-1, 1]"


def test_a_dump_loads_back_to_the_same_config():
    config = loaded("{duration: 2.0, task: !Slide {distance: 0.5}, inner: {gain: 1.0}}")
    text = yaml_dump_typed(config)
    assert f"task: {tag(Slide)}" in text
    assert load(Outer, parse(text)) == config
