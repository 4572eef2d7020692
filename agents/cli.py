"""Command-line helpers: an ``argparse`` parser built from a dataclass."""
from __future__ import annotations

import argparse
import dataclasses
import typing


def _field_help(cls) -> dict[str, str]:
    """Per-field help from ``field(metadata={"help": ...})``."""
    return {f.name: f.metadata.get("help", "") for f in dataclasses.fields(cls)}


def parser_from_dataclass(cls, prog: str | None = None, description: str | None = None) -> argparse.ArgumentParser:
    """``--field-name`` options for each field of ``cls`` (defaults, types and help from the dataclass)."""
    p = argparse.ArgumentParser(prog=prog, description=description or (cls.__doc__ or "").strip(),
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    hints = typing.get_type_hints(cls)
    helps = _field_help(cls)
    for f in dataclasses.fields(cls):
        name = "--" + f.name.replace("_", "-")
        default = f.default if f.default is not dataclasses.MISSING else (
            f.default_factory() if f.default_factory is not dataclasses.MISSING else None)
        h = helps.get(f.name, "")
        t = hints[f.name]
        args = typing.get_args(t)
        base = next((a for a in args if a is not type(None)), t) if args else t
        kind = f.metadata.get("kind")
        if "default" not in h and base is not bool:  # BooleanOptionalAction states its default itself
            h += f" (default: {default!r})"
        if kind == "list":
            p.add_argument(name, nargs="*", default=default, help=h)
        elif kind == "kv":  # repeated flags add up (``--hp a=1 --hp b=2``): the last must not drop the first
            p.add_argument(name, nargs="*", action="extend", default=list(default or []), metavar="JSON|KEY=VALUE",
                           help=h + "; repeatable")
        elif base is bool:
            p.add_argument(name, action=argparse.BooleanOptionalAction, default=default, help=h)
        else:
            choices = f.metadata.get("choices")
            p.add_argument(name, type=base if base in (int, float, str) else str, default=default,
                           choices=choices, help=h)
    return p
