"""Config structs in the style of Drake's examples/hardware_sim: dataclasses
whose fields carry their meaning, unit and allowed values, and variants as
`typing.Union` fields chosen by a YAML tag (`station: !Ur10 {...}`), read
with `yaml_load_typed`.

On top of `yaml_load_typed` this module gives every mistake one line naming
its field (`station.mass: unknown field of !Ur10 (allowed: ...)`), checks
each field against its `Allowed`, lists the schema for its documentation
page, and makes an override that leaves out a union's tag keep the variant
it overrides: `yaml_load_typed` alone reads an untagged mapping as the
union's first type, so `{task: {slide_speed: 0.01}}` over a press-and-slide
task would silently become a press."""

import copy
import dataclasses as dc
import math
import typing

import yaml
from pydrake.common.yaml import yaml_dump, yaml_load_data, yaml_load_typed


class SchemaError(ValueError):
    """A configuration a user gave is malformed or out of range: one line,
    starting with the field's path."""


@dc.dataclass(frozen=True)
class Allowed:
    """The values a field may take: a number range (open or closed ends,
    integers only) or a set of choices. Read by `check_fields` and by the
    schema table (`schema_rows`), so a range is written once."""
    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False
    choices: tuple = ()

    def text(self) -> str:
        if self.choices:
            return "one of " + ", ".join(f"`{c}`" for c in self.choices)

        def number(x):
            return str(int(x)) if self.integer and math.isfinite(x) else f"{x:g}"
        lo = "(" if self.lo_open or self.lo == -math.inf else "["
        hi = ")" if self.hi_open or self.hi == math.inf else "]"
        kind = "integer in " if self.integer else ""
        return f"{kind}{lo}{number(self.lo)}, {number(self.hi)}{hi}"

    def check(self, path: str, x) -> None:
        """Raise SchemaError naming `path` unless x is allowed."""
        if self.choices:
            if x not in self.choices:
                raise SchemaError(f"{path}: must be one of {list(self.choices)} (got {x!r})")
            return
        check_number(path, x, lo=self.lo, hi=self.hi, lo_open=self.lo_open,
                     hi_open=self.hi_open, integer=self.integer)


POSITIVE = Allowed(lo=0.0, lo_open=True)
NONNEGATIVE = Allowed(lo=0.0)
UNIT_INTERVAL = Allowed(lo=0.0, hi=1.0)
# A check written out by the config's own validation (the table prints the
# field's doc).
CUSTOM = None


def field(default, doc, unit="", allowed=CUSTOM, size=None):
    """A schema field: its default, what it means, its unit, the values it
    may take (`Allowed`, or CUSTOM) and, for a list, its length."""
    metadata = {"doc": doc, "unit": unit, "allowed": allowed, "size": size}
    if isinstance(default, (list, dict)):
        return dc.field(default_factory=lambda: copy.deepcopy(default), metadata=metadata)
    if dc.is_dataclass(default):
        return dc.field(default_factory=lambda: copy.deepcopy(default), metadata=metadata)
    return dc.field(default=default, metadata=metadata)


def check_number(path, x, lo=-math.inf, hi=math.inf, lo_open=False, hi_open=False,
                 integer=False) -> None:
    """Raise SchemaError naming `path` unless x is a finite number in the range."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise SchemaError(f"{path}: must be a number (got {x!r})")
    lo_ok = x > lo if lo_open else x >= lo
    hi_ok = x < hi if hi_open else x <= hi
    if not (math.isfinite(x) and lo_ok and hi_ok) or (integer and x != int(x)):
        rng = (f"{'(' if lo_open or lo == -math.inf else '['}{lo:g}, "
               f"{hi:g}{')' if hi_open or hi == math.inf else ']'}")
        kind = "an integer" if integer else "a finite number"
        raise SchemaError(f"{path}: must be {kind} in {rng} (got {x!r})")


def check_vector(path, xs, n=3, **kw) -> None:
    """Raise SchemaError unless xs is a list of n numbers each in the range."""
    if not isinstance(xs, list) or len(xs) != n:
        raise SchemaError(f"{path}: must be a list of {n} numbers (got {xs!r})")
    for i, x in enumerate(xs):
        check_number(f"{path}[{i}]", x, **kw)


# -- variants ---------------------------------------------------------------

def variants(schema) -> tuple:
    """The types of a `typing.Union` field (its variants), or () (also for
    an optional field, `typing.Optional`: see `optional`)."""
    if typing.get_origin(schema) is typing.Union and optional(schema) is None:
        return typing.get_args(schema)
    return ()


def optional(schema):
    """The type T of a `typing.Optional[T]` field (null: unset, the default
    its user derives), or None."""
    if typing.get_origin(schema) is typing.Union:
        args = typing.get_args(schema)
        if len(args) == 2 and type(None) in args:
            return next(a for a in args if a is not type(None))
    return None


def tag(value_or_type) -> str:
    """The YAML tag that names a variant: `!` and its class name."""
    cls = value_or_type if isinstance(value_or_type, type) else type(value_or_type)
    return "!" + cls.__name__


def _field_types(schema) -> dict:
    return {f.name: f.type for f in dc.fields(schema)}


def _join(path, name):
    return f"{path}.{name}" if path else name


def _check_shape(data, schema, path, current):
    """Unknown fields, wrong types and unknown tags in parsed YAML data,
    named by their path; `current` is the value the data overrides (or None).
    An untagged mapping for a union field is given the tag of the variant it
    overrides (`current`'s), in place."""
    where = path or "scenario"
    if optional(schema) is not None:
        if data is not None:
            _check_shape(data, optional(schema), path, None)
        return
    options = variants(schema)
    if options:
        if not isinstance(data, dict):
            raise SchemaError(f"{where}: must be a mapping of fields, tagged with one of "
                              f"{', '.join(tag(v) for v in options)} (got {data!r})")
        chosen = data.get("_tag")
        if chosen is None:
            base = current if current is not None and type(current) in options else None
            chosen = tag(base if base is not None else options[0])
            data["_tag"] = chosen
        by_tag = {tag(v): v for v in options}
        if chosen not in by_tag:
            raise SchemaError(f"{where}: unknown variant {chosen} (allowed: "
                              f"{', '.join(by_tag)})")
        variant = by_tag[chosen]
        same = current if type(current) is variant else None
        body = {k: v for k, v in data.items() if k != "_tag"}
        if same is None and dc.is_dataclass(current):
            # Another variant: the fields the two share (name and type) carry
            # over unless given.
            shared = ({(f.name, str(f.type)) for f in dc.fields(variant)}
                      & {(f.name, str(f.type)) for f in dc.fields(current)})
            for name in sorted({n for n, _ in shared} - set(body)):
                body[name] = _as_data(getattr(current, name), None)
        _check_fields_shape(body, variant, path, same, chosen)
        data.clear()
        data.update(body)
        data["_tag"] = chosen
        return
    if dc.is_dataclass(schema):
        if not isinstance(data, dict):
            raise SchemaError(f"{where}: must be a mapping of fields (got {data!r})")
        if "_tag" in data:
            raise SchemaError(f"{where}: takes no tag (got {data['_tag']})")
        _check_fields_shape(data, schema, path, current, None)
    elif typing.get_origin(schema) is dict:
        if not isinstance(data, dict):
            raise SchemaError(f"{where}: must be a mapping (got {data!r})")
        for key, item in data.items():
            _check_shape(item, typing.get_args(schema)[1], f"{path}.{key}", None)
    elif typing.get_origin(schema) is list:
        if not isinstance(data, list):
            raise SchemaError(f"{where}: must be a list (got {data!r})")
        for i, item in enumerate(data):
            _check_shape(item, typing.get_args(schema)[0], f"{path}[{i}]", None)
    elif schema is float:
        if isinstance(data, str):  # the YAML 1.1 resolver reads 1e-5 as a string
            try:
                float(data)
                return
            except ValueError:
                pass
        if isinstance(data, bool) or not isinstance(data, (int, float)):
            raise SchemaError(f"{where}: must be a number (got {data!r})")
    elif schema is int:
        if isinstance(data, bool) or not isinstance(data, int):
            raise SchemaError(f"{where}: must be an integer (got {data!r})")
    elif schema is bool and not isinstance(data, bool):
        raise SchemaError(f"{where}: must be true or false (got {data!r})")
    elif schema is str and not isinstance(data, str):
        raise SchemaError(f"{where}: must be a string (got {data!r})")


def _check_fields_shape(data, schema, path, current, variant_tag):
    fields = _field_types(schema)
    for key, value in data.items():
        if key not in fields:
            of = f" of {variant_tag}" if variant_tag else ""
            raise SchemaError(f"{_join(path, key)}: unknown field{of} (allowed: "
                              f"{', '.join(fields)})")
        _check_shape(value, fields[key], _join(path, key),
                     getattr(current, key) if current is not None else None)


def parse(text: str):
    """YAML text as data, tags kept as `_tag` entries; one line on a YAML error."""
    try:
        data = yaml_load_data(text)
    except yaml.YAMLError as e:
        raise SchemaError("scenario: not valid YAML: " + " ".join(str(e).split())) from None
    return {} if data is None else data


def load(schema, data, defaults=None):
    """An instance of `schema` from parsed YAML data (`parse`) over
    `defaults` (a fresh `schema()` if None): nested partial overrides keep
    the other fields, and an untagged union keeps its current variant.
    Raises SchemaError with one line naming the field."""
    base = copy.deepcopy(defaults) if defaults is not None else schema()
    data = copy.deepcopy(data)
    _check_shape(data, schema, "", base)
    try:
        return yaml_load_typed(schema=schema, data=yaml_dump(data), defaults=base)
    except (RuntimeError, ValueError, TypeError) as e:
        raise SchemaError("scenario: " + " ".join(str(e).split())) from None


# -- walking and checking ---------------------------------------------------

def sections(config, path=""):
    """(path, struct) of `config` and of every struct nested in it, variants
    included, in schema order."""
    yield path, config
    for f in dc.fields(config):
        value = getattr(config, f.name)
        if dc.is_dataclass(value):
            yield from sections(value, _join(path, f.name))


def check_fields(config) -> None:
    """Every field with an `Allowed` in its metadata, in schema order: raise
    SchemaError naming the first out of range (a list's element by index)."""
    for path, struct in sections(config):
        for f in dc.fields(struct):
            allowed = f.metadata.get("allowed")
            if allowed is None:
                continue
            value, size = getattr(struct, f.name), f.metadata.get("size")
            name = _join(path, f.name)
            if value is None and optional(f.type) is not None:
                continue  # unset: the default its user derives
            if size is None:
                allowed.check(name, value)
                continue
            if not isinstance(value, list) or len(value) != size:
                raise SchemaError(f"{name}: must be a list of {size} numbers (got {value!r})")
            for i, x in enumerate(value):
                allowed.check(f"{name}[{i}]", x)


def schema_rows(schema, path=""):
    """The schema table: (field path, default, unit, allowed, meaning) for
    every field of `schema` and of each variant of its union fields (a
    variant's fields under `path: !Tag`), in schema order."""
    defaults = schema()
    for f in dc.fields(schema):
        name = _join(path, f.name)
        options = variants(f.type)
        if options:
            yield (name, tag(getattr(defaults, f.name)), "",
                   "one of " + ", ".join(f"`{tag(v)}`" for v in options),
                   f.metadata.get("doc", ""))
            for v in options:
                yield from schema_rows(v, f"{name}: {tag(v)}")
            continue
        if dc.is_dataclass(f.type):
            yield from schema_rows(f.type, name)
            continue
        allowed, size = f.metadata.get("allowed"), f.metadata.get("size")
        text = "" if allowed is None else allowed.text()
        if size and allowed is not None:
            text = f"{size} x {text}"
        yield (name, getattr(defaults, f.name), f.metadata.get("unit", ""), text,
               f.metadata.get("doc", ""))


def _as_data(value, schema):
    """A config as plain YAML data, every variant with its tag."""
    if dc.is_dataclass(value):
        data = {f.name: _as_data(getattr(value, f.name), f.type) for f in dc.fields(value)}
        if variants(schema):
            data["_tag"] = tag(value)
        return data
    if isinstance(value, list):
        return [_as_data(x, None) for x in value]
    if isinstance(value, dict):
        return {k: _as_data(v, None) for k, v in value.items()}
    return value


def dump(config) -> str:
    """The config as YAML, every field and every variant's tag (what `load`
    reads back equal; floats round-trip exactly)."""
    return yaml_dump(_as_data(config, type(config)))


def as_variant(config, variant):
    """A `variant` with the fields it shares with `config` (another variant
    of the same union; the same name and type) carried over, the rest at
    its defaults."""
    types = {f.name: str(f.type) for f in dc.fields(config)}
    return variant(**{f.name: copy.deepcopy(getattr(config, f.name))
                      for f in dc.fields(variant) if types.get(f.name) == str(f.type)})


def differing_fields(config, reference) -> list[str]:
    """The names of the fields of `config` whose values differ from
    `reference`'s (a struct of the same type)."""
    return [f.name for f in dc.fields(config)
            if getattr(config, f.name) != getattr(reference, f.name)]
