"""Named terms: small functions `(state, **params) -> tensor [N]` looked up by their config key."""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass


class Registry(dict):
    """A name -> function table; `@registry.register` adds a function under its own name."""

    def __init__(self, kind: str):
        super().__init__()
        self.kind = kind

    def register(self, fn: Callable) -> Callable:
        if fn.__name__ in self:
            raise ValueError(f"{self.kind} term {fn.__name__!r} is registered twice")
        self[fn.__name__] = fn
        return fn

    def bind(self, name: str, params: Mapping, field: str) -> "Term":
        """The term `name` with its params checked against the function's signature."""
        if name not in self:
            raise ValueError(f"unknown {self.kind} term {field}.{name}; available: {sorted(self)}")
        fn = self[name]
        accepted = list(inspect.signature(fn).parameters)[1:]
        unknown = set(params) - set(accepted)
        if unknown:
            raise ValueError(f"{field}.{name} has unknown parameters {sorted(unknown)}; "
                             f"{name} takes {accepted}")
        try:
            inspect.signature(fn).bind(None, **params)
        except TypeError as err:
            raise ValueError(f"{field}.{name}: {err}; {name} takes {accepted}") from None
        return Term(name, fn, dict(params))


@dataclass
class Term:
    name: str
    fn: Callable
    params: dict

    def __call__(self, state):
        return self.fn(state, **self.params)
