#!/usr/bin/env python3
"""Type stubs for the `unicycle_control` extension: mypy's stubgen on the built module, then the
few annotations pybind11 cannot state.

  generate_stubs.py MODULE_DIR OUTPUT.pyi           write the stubs
  generate_stubs.py MODULE_DIR OUTPUT.pyi --check   fail if OUTPUT.pyi is not what they would be

pybind11 (2.10) names every array argument and every py::object return `object`; stubgen copies
that. So, after stubgen:
- an array argument (`state: object`, ...) takes `numpy.typing.ArrayLike`, as vector_arg() does;
- `numpy.ndarray[numpy.float64]` (one type argument, which mypy refuses) is
  `numpy.typing.NDArray[numpy.float64]`;
- compute() and reference() return a `ControlOutput`, ControlLoop.update() a `LoopOutput`
  (namedtuples built in controllers.cpp; stubgen sees their runtime class, written here as
  `typing.NamedTuple`s), ControlLoop.disturbance is an array or None;
- `measure` and `actuate` are optional callables, `__reduce__` (which raises) returns `NoReturn`.
Anything else left as `object` or `Any` fails the generation, so a new binding that needs an
annotation is noticed.
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

NDARRAY = "numpy.typing.NDArray[numpy.float64]"

NAMEDTUPLES = {
    "ControlOutput": [("input", NDARRAY), ("law", "Law")],
    "LoopOutput": [("command", NDARRAY), ("law", "Law"), ("status", "LoopStatus")],
}

# py::object returns: (function name, what it returns).
RETURNS = {
    "compute": "ControlOutput",
    "reference": "ControlOutput",
    "update": "LoopOutput",
    "disturbance": f"Optional[{NDARRAY}]",
    "__reduce__": "NoReturn",
}

# `object` arguments that are not arrays.
NOT_ARRAYS = {
    "other": "object",  # __eq__ and friends
    "measure": "Optional[Callable[[float, " + NDARRAY + "], ArrayLike]]",
    "actuate": "Optional[Callable[[float, " + NDARRAY + ", " + NDARRAY + "], ArrayLike]]",
}

# Returns left as Any on purpose: the loop's controller is one of five classes, by its params.
ANY_ALLOWED = {"controller"}


def namedtuple_stub(name, fields):
    lines = [f"class {name}(NamedTuple):"]
    lines += [f"    {field}: {annotation}" for field, annotation in fields]
    return "\n".join(lines) + "\n"


def replace_class(text, name, body):
    """The class block `name` (to the next top-level line) replaced by `body`."""
    pattern = re.compile(rf"^class {name}\b.*?(?=^\S)", re.S | re.M)
    if not pattern.search(text):
        sys.exit(f"generate_stubs: class {name} not in stubgen's output")
    return pattern.sub(lambda _: body + "\n", text, count=1)


def split_top_level(text):
    """`text` split at the commas outside brackets and parentheses."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        depth += c in "([{"
        depth -= c in ")]}"
        if c == "," and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    parts.append(text[start:].strip())
    return [p for p in parts if p]


def keyword_constructor(module, name):
    """The keyword constructor of class `name` from pybind11's signature, its defaults as `...`
    (stubgen gives up on defaults that are reprs of structs, and writes *args, **kwargs), and
    the type of each parameter; None where the class has no keyword constructor."""
    doc = (getattr(getattr(module, name), "__init__").__doc__ or "").splitlines()
    found = re.match(r"__init__\(self: [\w.]+, (.*)\) -> None$", doc[0] if doc else "")
    if not found:
        return None, {}
    params, types = [], {}
    for param in split_top_level(found.group(1)):
        if param == "*":
            params.append("*")
            continue
        declared, _, default = param.partition(" = ")
        declared = declared.replace("unicycle_control.", "")
        field, _, annotation = declared.partition(": ")
        types[field] = annotation
        params.append(declared + (" = ..." if default else ""))
    return "def __init__(self, " + ", ".join(params) + ") -> None: ...", types


def with_module(text, module):
    """The constructors and optional fields stubgen could not type, from the module itself: a
    field the constructor takes as Optional[T] (an optional struct: the struct or None) is
    Optional[T], where stubgen wrote T or None."""
    out, cls, types = [], None, {}
    for line in text.splitlines():
        top = re.match(r"class (\w+)", line)
        if top:
            cls = top.group(1)
            types = keyword_constructor(module, cls)[1] if hasattr(module, cls) else {}
        elif line and not line.startswith(" "):
            cls, types = None, {}
        if cls and line.strip() == "def __init__(self, *args, **kwargs) -> None: ...":
            constructor = keyword_constructor(module, cls)[0]
            if constructor:
                line = "    " + constructor
        field = re.match(r"    (\w+): (\w+)$", line)
        if field and types.get(field.group(1), "").startswith("Optional["):
            line = f"    {field.group(1)}: {types[field.group(1)]}"
        elif field and field.group(2) == "None":
            sys.exit(f"generate_stubs: {cls}.{field.group(1)} is typed None")
        out.append(line)
    text = "\n".join(out) + "\n"
    # stubgen leaves out the exception's attribute, the submodule and the version
    text = text.replace("class InvalidParameter(ValueError): ...",
                        "class InvalidParameter(ValueError):\n    field: str\n    path: str")
    # the bindings' own helper (the path search calls it), not for users
    text = re.sub(r"\n    def _validate_fields\(self\) -> None: \.\.\.", "", text)
    constants = sorted(c for c in dir(module.table1) if not c.startswith("_"))
    text += "\nclass _Table1:\n    \"\"\"Table 1's values (the submodule unicycle_control.table1).\"\"\"\n"
    text += "".join(f"    {c}: float\n" for c in constants)
    text += "\ntable1: _Table1\n__version__: str\n"
    return text


def annotate(text):
    for name, fields in NAMEDTUPLES.items():
        text = replace_class(text, name, namedtuple_stub(name, fields))
    text = re.sub(r"numpy\.ndarray\[(numpy\.\w+)\]", r"numpy.typing.NDArray[\1]", text)
    # What stubgen leaves untyped or typed as pybind11 states it, in terms mypy --strict takes.
    for old, new in [
        (r"-> tuple:", "-> tuple[Any, ...]:"),
        (r"arg0: tuple\)", "state: tuple[Any, ...])"),
        (r"\(self, \*args, \*\*kwargs\)", "(self, *args: Any, **kwargs: Any)"),
        (r"ClassVar\[dict\]", "ClassVar[dict[str, Any]]"),
        (r"memo: dict\)", "memo: dict[int, Any])"),
        # a mutable class has no hash: pybind11 sets __hash__ to None, which object's type refuses
        (r"__hash__: ClassVar\[None\] = \.\.\.", "__hash__: ClassVar[None]  # type: ignore[assignment]"),
        # equality takes any object (pybind11 returns NotImplemented for another type)
        (r"def (__eq__|__ne__)\(self, arg0: \w+\)", r"def \1(self, other: object)"),
    ]:
        text = re.sub(old, new, text)

    def returns(match):
        name = match.group(1)
        if name not in RETURNS:
            sys.exit(f"generate_stubs: {name}() returns object: annotate it in RETURNS")
        return match.group(0)[: -len("object: ...")] + RETURNS[name] + ": ..."

    text = re.sub(r"def (\w+)\(.*\) -> object: \.\.\.", returns, text)

    def argument(match):
        name = match.group(1)
        return f"{name}: {NOT_ARRAYS.get(name, 'ArrayLike')}"

    text = re.sub(r"\b(\w+): object\b", argument, text)
    for line in text.splitlines():
        found = re.search(r"def (\w+)\(.*-> Any:", line)
        if found and found.group(1) not in ANY_ALLOWED:
            sys.exit(f"generate_stubs: {found.group(1)}() returns Any: {line.strip()}")
    header = (
        "# Generated by python/generate_stubs.py (stubgen, then the annotations pybind11 cannot\n"
        "# state); ctest python_stubs fails when this differs from what it generates.\n"
        "from typing import Callable, NamedTuple, NoReturn\n"
        "import numpy.typing\n"
        "from numpy.typing import ArrayLike\n"
    )
    return header + text


def generate(module_dir):
    with tempfile.TemporaryDirectory() as out:
        env = dict(os.environ, PYTHONPATH=str(module_dir))
        subprocess.run(
            [sys.executable, "-c", "import sys; from mypy.stubgen import main; main(sys.argv[1:])",
             "-m", "unicycle_control", "-o", out],
            check=True, env=env, stdout=subprocess.DEVNULL)
        sys.path.insert(0, str(module_dir))
        import unicycle_control
        text = (pathlib.Path(out) / "unicycle_control.pyi").read_text()
        return annotate(with_module(text, unicycle_control))


def main():
    if len(sys.argv) not in (3, 4) or (len(sys.argv) == 4 and sys.argv[3] != "--check"):
        sys.exit(__doc__)
    module_dir, output = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    stubs = generate(module_dir)
    if len(sys.argv) == 4:
        if not output.exists() or output.read_text() != stubs:
            sys.exit(f"{output} is not what python/generate_stubs.py generates from the module: "
                     f"run `python3 python/generate_stubs.py {module_dir} {output}`")
        print("the stubs are current")
        return
    output.write_text(stubs)


if __name__ == "__main__":
    main()
