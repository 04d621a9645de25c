#!/usr/bin/env python3
"""Compile-time checks of the public headers, run by ctest with the build's C++ compiler.

  check.py include-only CXX EIGEN_INCLUDE SOURCE_DIR WORK_DIR
      builds and runs consumer.cpp with nothing but `-I include` and Eigen's include path.
  check.py strict CXX EIGEN_INCLUDE SOURCE_DIR WORK_DIR
      every public header on its own, tests/test_instantiation.cpp (every class template for
      float and double) and consumer.cpp (the function templates), with the headers as normal
      (non-system) includes and STRICT_FLAGS, warnings as errors.
  check.py type-errors CXX EIGEN_INCLUDE SOURCE_DIR WORK_DIR
      each case of type_errors.cpp must compile with the right type and fail with a type error
      with the wrong one.
  check.py aliases CXX EIGEN_INCLUDE SOURCE_DIR WORK_DIR
      finds every public template whose first parameter is Scalar (and whose others have
      defaults), generates a file that instantiates its d and f aliases and checks that they
      name Name<double> and Name<float>, and compiles it: a new template without aliases fails.
  check.py readme CXX EIGEN_INCLUDE SOURCE_DIR WORK_DIR
      README's C++ example, wrapped in main(), built with STRICT_FLAGS (Eigen as -isystem, as
      README says) and run: it must print nothing and exit 0.
  check.py emit-aliases SOURCE_DIR OUT
      writes that file to OUT; CMake compiles it into the unit tests as well.
"""
import concurrent.futures
import os
import pathlib
import re
import subprocess
import sys

STRICT_FLAGS = [
    "-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wconversion", "-Wsign-conversion",
    "-Wold-style-cast", "-Wdouble-promotion", "-Werror",
]
TYPE_ERROR = re.compile(
    r"no matching|cannot convert|could not convert|no viable|conversion from|"
    r"cannot bind|invalid initialization|no known conversion")
CASES = 11


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def compile_cmd(cxx, eigen, root, extra, source, out=None, system_eigen=True):
    cmd = [cxx, "-std=c++17", "-I", str(root / "include")]
    cmd += ["-isystem", eigen] if system_eigen else ["-I", eigen]
    cmd += extra + [str(source)]
    cmd += ["-o", str(out)] if out else ["-fsyntax-only"]
    return cmd


def public_headers(root):
    return sorted((root / "include" / "unicycle_control").glob("*.hpp"))


def parallel(jobs):
    """Runs (label, cmd) pairs; returns the labels of the failures with their output."""
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for label, result in zip([j[0] for j in jobs], pool.map(lambda j: run(j[1]), jobs)):
            if result.returncode != 0:
                failures.append((label, result.stdout + result.stderr))
    return failures


def include_only(cxx, eigen, root, work):
    exe = work / "consumer_include_only"
    built = run(compile_cmd(cxx, eigen, root, [], root / "tests/compile/consumer.cpp", exe,
                            system_eigen=False))
    if built.returncode != 0:
        print(built.stderr)
        return 1
    ran = run([str(exe)])
    print(ran.stdout, end="")
    return 0 if ran.returncode == 0 and "from -I include: ok" in ran.stdout else 1


def strict(cxx, eigen, root, work):
    jobs = []
    for header in public_headers(root):
        source = work / f"strict_{header.stem}.cpp"
        source.write_text(f'#include "unicycle_control/{header.name}"\n')
        jobs.append((header.name, compile_cmd(cxx, eigen, root, STRICT_FLAGS, source)))
    for source in [root / "tests/test_instantiation.cpp", root / "tests/compile/consumer.cpp"]:
        jobs.append((source.name, compile_cmd(cxx, eigen, root, STRICT_FLAGS, source)))
    failures = parallel(jobs)
    for label, output in failures:
        print(f"--- {label} is not clean under {' '.join(STRICT_FLAGS)}\n{output}")
    print(f"{len(jobs) - len(failures)} of {len(jobs)} files clean under the strict flags")
    return 1 if failures else 0


def type_errors(cxx, eigen, root, work):
    source = root / "tests/compile/type_errors.cpp"
    jobs = []
    for case in range(1, CASES + 1):
        jobs.append((f"{case} ok", compile_cmd(cxx, eigen, root, [f"-DUC_CASE={case}", "-DUC_OK"],
                                               source)))
    oks = {label for label, _ in parallel(jobs)}
    bad = 0
    for case in range(1, CASES + 1):
        wrong = run(compile_cmd(cxx, eigen, root, [f"-DUC_CASE={case}"], source))
        if f"{case} ok" in oks:
            print(f"case {case}: the right type does not compile (the case is broken)")
            bad += 1
        elif wrong.returncode == 0:
            print(f"case {case}: the wrong type compiles")
            bad += 1
        elif not TYPE_ERROR.search(wrong.stderr):
            print(f"case {case}: fails, but not with a type error:\n{wrong.stderr[:2000]}")
            bad += 1
        else:
            print(f"case {case}: wrong type rejected")
    print(f"{CASES - bad} of {CASES} type-error cases hold")
    return 1 if bad else 0


TEMPLATE = re.compile(
    r"^template <typename (?:Scalar|ScalarType)((?:, [^>]*?=[^>]*?)*)>\s*\n"
    r"(?:struct|class|using)\s+(\w+)", re.M)


def scalar_templates(root):
    found = []
    for header in public_headers(root):
        text = header.read_text()
        # Only namespace-scope public templates: drop detail blocks.
        text = re.sub(r"namespace detail \{.*?\}  // namespace detail", "", text, flags=re.S)
        for match in TEMPLATE.finditer(text):
            found.append((header.name, match.group(2)))
    return found


def alias_source(root):
    names = scalar_templates(root)
    lines = ['#include <type_traits>', '#include "unicycle_control/unicycle_control.hpp"',
             "namespace uc = unicycle_control;"]
    for header, name in names:
        lines.append(f"// {header}")
        lines.append(f"static_assert(std::is_same_v<uc::{name}d, uc::{name}<double>>);")
        lines.append(f"static_assert(std::is_same_v<uc::{name}f, uc::{name}<float>>);")
        lines.append(f"static_assert(sizeof(uc::{name}d) > 0 && sizeof(uc::{name}f) > 0);")
    return names, "\n".join(lines) + "\n"


def emit_aliases(root, out):
    """Writes the alias file to OUT (compiled into the unit tests, so that a template's missing
    alias is a build error there too), rewriting it only when its text changes."""
    _, text = alias_source(root)
    if not out.exists() or out.read_text() != text:
        out.write_text(text)
    return 0


def aliases(cxx, eigen, root, work):
    names, text = alias_source(root)
    source = work / "aliases.cpp"
    source.write_text(text)
    result = run(compile_cmd(cxx, eigen, root, [], source))
    if result.returncode != 0:
        print(result.stderr[:5000])
        print("some public template lacks its d/f aliases (use UNICYCLE_CONTROL_SCALAR_ALIASES)")
        return 1
    if len(names) < 30:  # the scan itself must keep finding the templates
        print(f"only {len(names)} templates found: the scan is broken")
        return 1
    print(f"{len(names)} templates on Scalar, each with its d and f aliases")
    return 0


def readme(cxx, eigen, root, work):
    text = (root / "README.md").read_text()
    block = re.search(r"```cpp\n(.*?)```", text, re.S)
    if not block:
        print("README has no C++ example")
        return 1
    lines = block.group(1).splitlines()
    top = [l for l in lines if l.startswith(("#include", "namespace "))]
    body = [l for l in lines if not l.startswith(("#include", "namespace "))]
    source = work / "readme_example.cpp"
    # The example's values are used, so that -Wunused cannot pass by the example doing nothing.
    source.write_text("\n".join(top) + "\nint main() {\n" + "\n".join(body) +
                      "\n  return out.input.allFinite() && run.switch_count() == 1 &&"
                      " cmd.command.allFinite() ? 0 : 1;\n}\n")
    exe = work / "readme_example"
    built = run(compile_cmd(cxx, eigen, root, STRICT_FLAGS, source, exe))
    if built.returncode != 0:
        print(built.stdout + built.stderr)
        return 1
    ran = run([str(exe)])
    ok = ran.returncode == 0 and not ran.stdout
    print("README's C++ example: " + ("builds clean and runs" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    if sys.argv[1] == "emit-aliases":  # check.py emit-aliases SOURCE_DIR OUT
        return emit_aliases(pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3]))
    mode, cxx, eigen, root, work = sys.argv[1:6]
    root, work = pathlib.Path(root), pathlib.Path(work)
    work.mkdir(parents=True, exist_ok=True)
    return {"include-only": include_only, "strict": strict, "type-errors": type_errors,
            "aliases": aliases, "readme": readme}[mode](cxx, eigen, root, work)


if __name__ == "__main__":
    sys.exit(main())
