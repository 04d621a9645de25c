"""The module as a whole: its version, and a docstring on every public class, function, method
and property."""
import inspect
import re
from typing import Any, Optional

import unicycle_control as uc


def test_version_is_the_headers() -> None:
    assert re.fullmatch(r"\d+\.\d+\.\d+", uc.__version__)


def public(namespace: object) -> list[tuple[str, Any]]:
    return [(name, getattr(namespace, name)) for name in dir(namespace) if not name.startswith("_")]


def summary_text(doc: Optional[str]) -> str:
    """A docstring without pybind11's signature lines (a function's doc starts with them)."""
    lines = [l for l in (doc or "").strip().split("\n") if not re.match(r"^\w+\(.*\) ->", l)]
    return "\n".join(l for l in lines if l.strip() and l.strip() != "Overloaded function.")


def test_every_public_item_is_documented() -> None:
    assert uc.__doc__
    undocumented = []
    for name, item in public(uc):
        if isinstance(item, (int, float, str)) or inspect.ismodule(item):
            continue
        if not summary_text(item.__doc__):
            undocumented.append(name)
        if not inspect.isclass(item) or name in ("ControlOutput", "LoopOutput"):
            continue
        enum_values = getattr(item, "__members__", {})
        for member_name, member in vars(item).items():
            if member_name.startswith("_") or member_name in enum_values or \
                    member_name in ("name", "value"):
                continue
            if (isinstance(member, property) or callable(member)) and \
                    not summary_text(member.__doc__):
                undocumented.append(f"{name}.{member_name}")
    assert not undocumented, f"no docstring: {undocumented}"
