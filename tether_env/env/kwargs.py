"""Environment kwargs from the command line: ``key=value`` pairs or a JSON object."""
from __future__ import annotations

import json
from typing import Any


def _parse_value(text: str):
    """``key=value`` values: JSON if it parses (numbers, true/false, lists, null), else the string."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        low = text.lower()
        if low in ("true", "false"):
            return low == "true"
        if low in ("none", "null"):
            return None
        return text


def parse_env_kwargs(items) -> dict[str, Any]:
    """``['{"a": 1}']`` (JSON dict) or ``['a=1', 'b=x']`` (key=value pairs, values JSON-parsed)."""
    out: dict[str, Any] = {}
    for item in items or []:
        item = item.strip()
        if not item:
            continue
        if item.startswith("{"):
            d = json.loads(item)
            if not isinstance(d, dict):
                raise ValueError(f"expected a JSON object, got {item!r}")
            out.update(d)
        elif "=" in item:
            k, v = item.split("=", 1)
            out[k.strip()] = _parse_value(v.strip())
        else:
            raise ValueError(f"expected a JSON object or key=value, got {item!r}")
    return out
