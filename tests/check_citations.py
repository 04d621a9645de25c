#!/usr/bin/env python3
"""Every citation of docs/derivations.md in the headers, tests, README and docs/ pages resolves to a
note or a section that exists, and every header that README or the docs name exists in include/.

  check_citations.py SOURCE_DIR
"""
import pathlib
import re
import sys


def main():
    root = pathlib.Path(sys.argv[1])
    doc = (root / "docs/derivations.md").read_text()
    notes = {int(n) for n in re.findall(r"^(\d+)\. \*\*", doc, re.M)}
    sections = {int(n) for n in re.findall(r"^## (\d+)\. ", doc, re.M)}
    headers = {p.name for p in (root / "include/unicycle_control").rglob("*.hpp")}
    problems = []
    cited = 0
    sources = sorted((root / "include").rglob("*.hpp")) + sorted((root / "tests").glob("*.[ch]pp"))
    sources += [root / "README.md", root / "examples" / "parallel_parking.cpp"]
    sources += sorted((root / "docs").glob("*.md"))
    for path in sources:
        text = path.read_text()
        if "equations.md" in text:
            problems.append(f"{path.relative_to(root)} cites equations.md, which is not shipped")
        flat = re.sub(r"\s*\n\s*(///|//)?\s*", " ", text)  # citations may wrap across comment lines
        for kind, numbers in re.findall(
                r"derivations\.md,? (notes?|sections?) ([0-9][0-9 ,and\-]*)", flat):
            values = [int(n) for n in re.findall(r"\d+", numbers)]
            if "-" in numbers and len(values) == 2:
                values = list(range(values[0], values[1] + 1))
            have = notes if kind.startswith("note") else sections
            for v in values:
                cited += 1
                if v not in have:
                    problems.append(f"{path.relative_to(root)}: {kind} {v} is not in docs/derivations.md")
    for path in [root / "README.md"] + sorted((root / "docs").glob("*.md")):
        for name in set(re.findall(r"`(?:detail/)?([a-z_0-9]+\.hpp)`", path.read_text())):
            if name not in headers:
                problems.append(f"{path.relative_to(root)} names {name}, which is not a header")
    for p in problems:
        print(p)
    if cited < 10:
        problems.append(f"only {cited} citations found: the scan is broken")
        print(problems[-1])
    print(f"{cited} citations checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
