"""One configuration path: a dataclass holds the defaults, ROS parameters are declared from it.

A component's settings are a dataclass whose fields carry `param(...)` metadata (description, range, choices,
read-only); a field whose type is itself such a dataclass is a group, its fields named `<field>.<name>` (as a Nav2
critic's `GoalCritic.cost_weight`). `bind_parameters(node, Cls)` declares one ROS parameter per field with a full
descriptor, reads the overrides (command line, YAML), validates, and keeps the node's config in step with
`ros2 param set`: a bad value is rejected in the on-set callback with the reason, a good one is applied in the post-set
callback. `markdown_table(Cls)` renders the README table from the same dataclass, so there is no second list of
defaults anywhere.
"""
from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from prom_common.errors import ConfigError

C = TypeVar('C')

KINDS = ('bool', 'int', 'float', 'str', 'list[int]', 'list[float]', 'list[str]')


@dataclass(frozen=True)
class ParamSpec:
    description: str
    min: float | None = None
    max: float | None = None
    choices: tuple[Any, ...] | None = None
    read_only: bool = False


def param(description: str, *, min: float | None = None, max: float | None = None,  # noqa: A002 - as ROS names them
          choices: Sequence[Any] | None = None, read_only: bool = False) -> dict[str, ParamSpec]:
    """Field metadata: `field(default=1.0, metadata=param('Playback speed', min=0.01, max=100.0))`."""
    return {'param': ParamSpec(description, min, max, tuple(choices) if choices is not None else None, read_only)}


@dataclass(frozen=True)
class ParamField:
    name: str
    kind: str  # one of KINDS
    default: Any
    spec: ParamSpec


def param_fields(cls: type) -> list[ParamField]:
    """The parameters a config dataclass declares, in field order; a group's (a field whose type is a config
    dataclass) in its place, named `<group>.<name>`."""
    return _fields(cls, '', None)


def _fields(cls: type, prefix: str, defaults: Any) -> list[ParamField]:
    """`defaults`: the group's default instance (its enclosing field's default), None at the top."""
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        where = f'{cls.__name__}.{f.name}'
        if defaults is not None:
            default = getattr(defaults, f.name)
        elif f.default is not dataclasses.MISSING:
            default = f.default
        elif f.default_factory is not dataclasses.MISSING:
            default = f.default_factory()
        else:
            raise TypeError(f'{where} needs a default')
        hint = hints[f.name]
        if isinstance(hint, type) and dataclasses.is_dataclass(hint):
            out += _fields(hint, f'{prefix}{f.name}.', default)
            continue
        spec = f.metadata.get('param')
        if spec is None:
            raise TypeError(f'{where} has no param(...) metadata')
        out.append(ParamField(prefix + f.name, _kind(hint, where), default, spec))
    return out


def _value(config: Any, name: str) -> Any:
    """The value of parameter `name` (`group.field` reaches into a group)."""
    for part in name.split('.'):
        config = getattr(config, part)
    return config


def _replace(config: C, values: dict[str, Any]) -> C:
    """A copy of `config` with parameters replaced; a group with a replaced parameter is copied, not changed."""
    own: dict[str, Any] = {k: v for k, v in values.items() if '.' not in k}
    groups: dict[str, dict[str, Any]] = {}
    for name, value in values.items():
        if '.' in name:
            group, rest = name.split('.', 1)
            groups.setdefault(group, {})[rest] = value
    own.update({group: _replace(getattr(config, group), sub) for group, sub in groups.items()})
    return dataclasses.replace(config, **own)  # type: ignore[type-var]


def flatten(values: dict[str, Any], prefix: str = '') -> dict[str, Any]:
    """Nested mappings as a YAML file writes groups (`goal: {cost_weight: 5.0}`) → dotted names, as rclpy reads them."""
    out: dict[str, Any] = {}
    for name, value in values.items():
        if isinstance(value, dict):
            out.update(flatten(value, f'{prefix}{name}.'))
        else:
            out[prefix + name] = value
    return out


def _kind(hint: Any, where: str) -> str:
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint in (bool, int, float, str):
        return hint.__name__
    if origin in (list, tuple) and args and args[0] in (int, float, str):
        return f'list[{args[0].__name__}]'
    raise TypeError(f'{where}: type {hint!r} cannot be a ROS parameter (use one of {", ".join(KINDS)})')


def _coerce(field: ParamField, value: Any) -> Any:
    """A value as ROS or YAML hands it over → the field's Python type; ConfigError when it is not that type."""
    kind = field.kind
    try:
        if kind == 'bool' and isinstance(value, bool):
            return value
        if kind == 'int' and isinstance(value, int) and not isinstance(value, bool):
            return value
        if kind == 'float' and isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
        if kind == 'str' and isinstance(value, str):
            return value
        if kind.startswith('list[') and not isinstance(value, str | bytes) and hasattr(value, '__iter__'):
            item = ParamField(field.name, kind[5:-1], None, field.spec)
            return [_coerce(item, v) for v in value]
    except ConfigError:
        raise ConfigError(f"parameter '{field.name}': {value!r} is not a {kind}") from None
    raise ConfigError(f"parameter '{field.name}': {value!r} is not a {kind}")


def check(config: Any, cross_field: bool = True) -> None:
    """Ranges, choices, then (unless `cross_field` is False) the `validate()` of each group and of the dataclass
    itself, for cross-field rules such as a required value. Raises ConfigError."""
    for f in param_fields(type(config)):
        value = _value(config, f.name)
        for v in value if f.kind.startswith('list[') else [value]:
            if isinstance(v, float) and not math.isfinite(v):
                raise ConfigError(f"parameter '{f.name}': {v} is not a finite number")
            if f.spec.min is not None and v < f.spec.min:
                raise ConfigError(f"parameter '{f.name}': {v!r} is below the minimum {f.spec.min}")
            if f.spec.max is not None and v > f.spec.max:
                raise ConfigError(f"parameter '{f.name}': {v!r} is above the maximum {f.spec.max}")
            if f.spec.choices is not None and v not in f.spec.choices:
                allowed = ', '.join(repr(c) for c in f.spec.choices)
                raise ConfigError(f"parameter '{f.name}': {v!r} is not one of {allowed}")
    if cross_field:
        _validate(config)


def _validate(config: Any) -> None:
    """Each group's `validate()`, then the config's own."""
    for f in dataclasses.fields(config):
        value = getattr(config, f.name)
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            _validate(value)
    validate = getattr(config, 'validate', None)
    if validate is not None:
        try:
            validate()
        except ValueError as e:
            raise ConfigError(str(e)) from None


def with_values(config: C, values: dict[str, Any], cross_field: bool = True) -> C:
    """A checked copy of `config` with some parameters replaced (values as ROS/YAML give them: a group's by dotted
    name, or nested as in YAML)."""
    fields = {f.name: f for f in param_fields(type(config))}
    values = flatten(values)
    unknown = sorted(set(values) - set(fields))
    if unknown:
        raise ConfigError(f"unknown parameter(s) {', '.join(unknown)} for {type(config).__name__}; "
                          f"known: {', '.join(fields)}")
    new = _replace(config, {k: _coerce(fields[k], v) for k, v in values.items()})
    check(new, cross_field)
    return new


def from_values(cls: type[C], values: dict[str, Any] | None = None, cross_field: bool = True) -> C:
    """The defaults of `cls` with `values` applied, checked: how YAML files and tests build a config."""
    return with_values(cls(), values or {}, cross_field)


class ParameterBinding(Generic[C]):
    """The ROS parameters of one node, declared from a config dataclass and kept in step with it."""

    def __init__(self, node: Any, cls: type[C], on_change: Callable[[C, set[str]], None] | None = None) -> None:
        from rcl_interfaces.msg import SetParametersResult
        from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
        from rclpy.parameter import Parameter

        self._node = node
        self._fields = {f.name: f for f in param_fields(cls)}
        self._on_change = on_change
        self._pending: C | None = None
        self.rejected = 0   # parameter changes refused (out of range, wrong type): nodes report it in diagnostics
        self._counted = False   # whether the change under way is counted in `rejected` already
        self._result = SetParametersResult
        self._types = {'bool': Parameter.Type.BOOL, 'int': Parameter.Type.INTEGER, 'float': Parameter.Type.DOUBLE,
                       'str': Parameter.Type.STRING, 'list[int]': Parameter.Type.INTEGER_ARRAY,
                       'list[float]': Parameter.Type.DOUBLE_ARRAY, 'list[str]': Parameter.Type.STRING_ARRAY}
        self._make_float_overrides_float()
        for f in self._fields.values():
            try:
                node.declare_parameter(f.name, *self._default_and_descriptor(f))
            except (InvalidParameterTypeException, InvalidParameterValueException) as e:
                raise ConfigError(f"parameter '{f.name}': {e}") from None
        values = {}
        for name, f in self._fields.items():
            value = node.get_parameter_or(name).value
            if value is None:  # an empty-list default nothing overrode: give the declared parameter its value
                node.set_parameters([Parameter(name, self._types[f.kind], f.default)])
                value = f.default
            values[name] = value
        self.config: C = from_values(cls, values)
        node.add_pre_set_parameters_callback(self._count_refusal)
        node.add_on_set_parameters_callback(self._validate)
        node.add_post_set_parameters_callback(self._apply)

    def _default_and_descriptor(self, f: ParamField) -> tuple[Any, Any]:
        from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor

        types = self._types
        d = ParameterDescriptor(name=f.name, type=types[f.kind].value, description=f.spec.description,
                                read_only=f.spec.read_only)
        lo, hi = f.spec.min, f.spec.max
        if lo is not None and hi is not None and f.kind in ('float', 'list[float]'):
            d.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
        elif lo is not None and hi is not None and f.kind in ('int', 'list[int]'):
            d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]
        constraints = _constraints(f.spec)
        if constraints:
            d.additional_constraints = constraints
        # An empty list has no type of its own: declare the type, the default is applied when nothing overrides it.
        default = types[f.kind] if isinstance(f.default, list) and not f.default else f.default
        return default, d

    def _make_float_overrides_float(self) -> None:
        """`-p rate:=2` arrives as an integer; for a float parameter that is what the user meant."""
        from rclpy.parameter import Parameter

        overrides = getattr(self._node, '_parameter_overrides', None)
        if not isinstance(overrides, dict):
            return
        for name, f in self._fields.items():
            p = overrides.get(name)
            if p is None:
                continue
            if f.kind == 'float' and p.type_ == Parameter.Type.INTEGER:
                overrides[name] = Parameter(name, Parameter.Type.DOUBLE, float(p.value))
            elif f.kind == 'list[float]' and p.type_ == Parameter.Type.INTEGER_ARRAY:
                overrides[name] = Parameter(name, Parameter.Type.DOUBLE_ARRAY, [float(v) for v in p.value])

    def _count_refusal(self, params: list[Any]) -> list[Any]:
        """Before rclpy's own checks (read-only, type, range), which refuse without calling `_validate`: count a
        change that will be refused, for the node's diagnostics. The parameters go on unchanged."""
        ours = {p.name: p.value for p in params if p.name in self._fields}
        self._counted = False
        try:
            if any(self._fields[name].spec.read_only for name in ours):
                raise ConfigError('read-only')
            if ours:
                with_values(self.config, ours)
        except Exception:  # noqa: BLE001 - whatever makes the value unusable (wrong type too) is a refusal
            self.refused()
        return params

    def refused(self) -> None:
        """Count the change under way as refused, once: for a node's own rules (an on-set callback of its own)."""
        if not self._counted:
            self.rejected += 1
            self._counted = True

    def _validate(self, params: list[Any]) -> Any:
        ours = {p.name: p.value for p in params if p.name in self._fields}
        if not ours:
            return self._result(successful=True)
        try:
            self._pending = with_values(self.config, ours)
        except ConfigError as e:
            self._pending = None
            return self._result(successful=False, reason=str(e))
        return self._result(successful=True)

    def _apply(self, params: list[Any]) -> None:
        changed = {p.name for p in params if p.name in self._fields}
        if not changed or self._pending is None:
            return
        self.config, self._pending = self._pending, None
        if self._on_change is not None:
            self._on_change(self.config, changed)


def bind_parameters(node: Any, cls: type[C], on_change: Callable[[C, set[str]], None] | None = None
                    ) -> ParameterBinding[C]:
    """Declare `cls`'s fields as ROS parameters of `node`; the binding's `.config` is always the applied config."""
    return ParameterBinding(node, cls, on_change)


def _constraints(spec: ParamSpec) -> str:
    parts = []
    if spec.choices is not None:
        parts.append('one of ' + ', '.join(str(c) for c in spec.choices))
    if spec.min is not None and spec.max is None:
        parts.append(f'>= {spec.min}')
    if spec.max is not None and spec.min is None:
        parts.append(f'<= {spec.max}')
    return '; '.join(parts)


def markdown_table(cls: type) -> str:
    """The README table of a config dataclass: name, type, default, allowed values, description."""
    rows = ['| parameter | type | default | allowed | description |', '|---|---|---|---|---|']
    for f in param_fields(cls):
        allowed = _constraints(f.spec)
        if f.spec.min is not None and f.spec.max is not None:
            allowed = f'{f.spec.min} … {f.spec.max}' + (f'; {allowed}' if allowed else '')
        if f.spec.read_only:
            allowed = (allowed + '; ' if allowed else '') + 'read-only at run time'
        default = f'`{f.default!r}`' if f.default != '' else "`''`"
        description = f.spec.description.replace('|', '\\|')
        rows.append(f'| `{f.name}` | {f.kind} | {default} | {allowed} | {description} |')
    return '\n'.join(rows)
