#!/usr/bin/env python3
"""Every figure README states, and every measured figure a header's comment states, is on one of
the docs/ pages, where it has its command and commit: numbers rot where they are repeated, so
each has one home.

  check_readme_figures.py SOURCE_DIR

A figure is a number with a unit or a ratio sign (8.48 s, 77.2 ns, 0.465×, 99.7 %, 1.14) in
README's prose and tables (code blocks left out: those are inputs), and in the headers a ratio
(0.94x, 0.47×) or a percentage in a comment. Version numbers (0.2.0) and section numbers are not
figures.
"""
import pathlib
import re
import sys

UNIT = r"(?:\s?(?:%|×|x\b|ns\b|µs\b|ms\b|s\b|m/s\b|rad/s\b|mm\b|cm\b|m\b|°))"
FIGURE = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?" + UNIT + r"|\d+\.\d+(?![\d.]))")
HEADER_FIGURE = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?\s?(?:×|x\b|%))")


def prose(text):
    """README without fenced code blocks and inline code spans."""
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`]*`", "", text)


def normalise(text):
    return re.sub(r"\s+", " ", text)


def on_a_page(figure, home):
    """Whether the figure is on a page as a whole number: 1.14 is not found in 1.149 or 21.14."""
    return re.search(r"(?<![\d.])" + re.escape(figure) + r"(?![\d])", home) is not None


def main():
    root = pathlib.Path(sys.argv[1])
    pages = sorted((root / "docs").glob("*.md"))
    home = normalise(" ".join(p.read_text() for p in pages))
    problems, checked = [], 0
    readme = prose((root / "README.md").read_text())
    for m in FIGURE.finditer(normalise(readme)):
        figure = m.group(1)
        checked += 1
        if not on_a_page(figure, home):
            problems.append(f"README.md: {figure!r} is on no docs/ page")
    for header in sorted((root / "include").rglob("*.hpp")):
        for line in header.read_text().splitlines():
            comment = line.partition("//")[2]
            for m in HEADER_FIGURE.finditer(comment):
                checked += 1
                if not on_a_page(m.group(1), home):
                    problems.append(f"{header.relative_to(root)}: {m.group(1)!r} is on no docs/ page")
    for p in problems:
        print(p)
    if checked < 10:
        problems.append(f"only {checked} figures found: the scan is broken")
        print(problems[-1])
    print(f"{checked} figures checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
