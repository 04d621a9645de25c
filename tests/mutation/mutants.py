"""Mutant generation: systematic one-token mutations of C++ source, from the code itself.

The library is clang-formatted (Google style), which puts one space on each side of every binary
operator and none inside template brackets; so ` < ` is a comparison and `<` a template bracket,
` - ` a subtraction and `-x` a negation. Comments, string and character literals and preprocessor
lines are masked out before any pattern is matched, so no mutant touches them.

Every mutant is identified by a string that survives edits elsewhere in the file: the file, a
hash of its line's text, which occurrence of that text it is, the operator and the column.
"""
import dataclasses
import hashlib
import re

OPERATORS = (
    "arith",        # + <-> -, * <-> /, += <-> -=
    "ror-boundary", # < <-> <=, > <-> >=
    "ror-negate",   # < <-> >=, > <-> <=, == <-> !=
    "logic",        # && <-> ||
    "not-drop",     # !x -> x
    "sign-drop",    # -x -> x
    "const",        # integer n -> n + 1, real c -> 2 c
    "bool",         # true <-> false
    "minmax",       # std::min <-> std::max
    "swap-args",    # f(a, b) -> f(b, a), adjacent simple arguments
    "drop-term",    # a + b -> a, a - b -> a
    "drop-factor",  # a * b -> a
    "drop-stmt",    # a one-line statement removed
)


@dataclasses.dataclass(frozen=True)
class Mutant:
    path: str         # relative to the repository root
    line: int         # 1-based
    start: int        # offset of the replaced span in the file's text
    end: int
    replacement: str
    operator: str
    ident: str
    original_line: str

    def apply(self, text):
        return text[: self.start] + self.replacement + text[self.end :]

    def mutated_line(self, text):
        """The mutated line, stripped."""
        begin = text.rfind("\n", 0, self.start) + 1
        end = text.find("\n", self.end)
        mutated = self.apply(text)
        shift = len(self.replacement) - (self.end - self.start)
        return mutated[begin:(len(mutated) if end < 0 else end + shift)].strip()

    def describe(self, text):
        return f"{text[self.start:self.end].strip() or repr(text[self.start:self.end])!s} -> " \
               f"{self.replacement.strip() or '(removed)'}"


def mask(text):
    """The text with comments, string and char literal contents and preprocessor lines blanked
    (same length, newlines kept)."""
    out = list(text)
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            i += 1
            continue
        if line_start and c == "#":
            j = text.find("\n", i)
            j = n if j < 0 else j
            for k in range(i, j):
                out[k] = " "
            i = j
            continue
        line_start = c == "\n"
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            for k in range(i, j):
                out[k] = " "
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            for k in range(i, j):
                if out[k] != "\n":
                    out[k] = " "
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            for k in range(i + 1, min(j, n)):
                out[k] = " "
            i = j + 1
        else:
            i += 1
    return "".join(out)


_SKIP_LINE = re.compile(r"^\s*(template\s*<|using\b|static_assert\b|namespace\b|enum\b|#)")
_BINARY_SPACED = re.compile(r"(?<=\S) (\+=|-=|\+|-|\*|/|<=|>=|==|!=|<|>|&&|\|\|) (?=\S)")
_NUMBER = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][-+]?\d+)?|\d*\.\d+(?:[eE][-+]?\d+)?|"
                     r"\d+[eE][-+]?\d+|\d+)(?![\w.])")
_SIMPLE_ARG = re.compile(r"^-?(?:[A-Za-z_][\w:]*|\d[\w.]*)(?:(?:\.|->)[A-Za-z_]\w*|\[[\w:]+\])*$")
_SIMPLE_FACTOR = re.compile(r"(?:[A-Za-z_][\w:]*(?:(?:\.|->)[A-Za-z_]\w*|\[[\w:]+\])*|"
                            r"\d[\w.]*|Scalar\(-?[\w.]+\))")
_KEYWORDS_BEFORE_PAREN = {"if", "for", "while", "switch", "return", "sizeof", "catch",
                          "static_cast", "decltype", "noexcept", "alignof", "template"}
_ROR_BOUNDARY = {"<": "<=", "<=": "<", ">": ">=", ">=": ">"}
_ROR_NEGATE = {"<": ">=", "<=": ">", ">": "<=", ">=": "<", "==": "!=", "!=": "=="}
_ARITH = {"+": "-", "-": "+", "*": "/", "/": "*", "+=": "-=", "-=": "+="}
_TERM_STOP = re.compile(r" (\+|-|\?|:|&&|\|\||<=|>=|==|!=|<|>|=) ")


def _term_end(masked_line, begin):
    """End of the additive term starting at begin, or None if it does not end on this line."""
    depth = 0
    i = begin
    while i < len(masked_line):
        c = masked_line[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            if depth == 0:
                return i
            depth -= 1
        elif depth == 0 and c in ",;":
            return i
        elif depth == 0 and c == " " and _TERM_STOP.match(masked_line, i):
            return i
        i += 1
    return None


def _matching_paren(s, open_index):
    depth = 0
    for i in range(open_index, len(s)):
        if s[i] == "(":
            depth += 1
        elif s[i] == ")":
            depth -= 1
            if depth == 0:
                return i
    return None


def _split_args(inner):
    args, depth, last = [], 0, 0
    for i, c in enumerate(inner):
        if c in "([{<":
            depth += 1
        elif c in ")]}>":
            depth -= 1
        elif c == "," and depth == 0:
            args.append((last, i))
            last = i + 1
    args.append((last, len(inner)))
    return args


def _prev_code_char(masked_line, i):
    j = i - 1
    while j >= 0 and masked_line[j] == " ":
        j -= 1
    return (masked_line[j], j) if j >= 0 else (None, -1)


def _line_mutations(masked_line, prev_code_line):
    """(column start, column end, replacement, operator) for one masked line."""
    out = []
    stripped = masked_line.strip()
    if not stripped or _SKIP_LINE.match(masked_line):
        return out

    has_string = '"' in masked_line  # operators next to strings concatenate: no numeric mutant
    for m in _BINARY_SPACED.finditer(masked_line):
        op, s, e = m.group(1), m.start(1), m.end(1)
        if op in _ARITH and not has_string:
            out.append((s, e, _ARITH[op], "arith"))
        if op in _ROR_BOUNDARY:
            out.append((s, e, _ROR_BOUNDARY[op], "ror-boundary"))
        if op in _ROR_NEGATE:
            out.append((s, e, _ROR_NEGATE[op], "ror-negate"))
        if op in ("&&", "||"):
            out.append((s, e, "||" if op == "&&" else "&&", "logic"))
        if op in ("+", "-") and not has_string:
            end = _term_end(masked_line, e + 1)
            if end is not None and end > e + 1:
                out.append((s - 1, end, "", "drop-term"))
        if op == "*":
            f = _SIMPLE_FACTOR.match(masked_line, e + 1)
            if f and not masked_line[f.end():].startswith(("(", "[", "<", ".", ":")):
                out.append((s - 1, f.end(), "", "drop-factor"))

    for i, c in enumerate(masked_line):
        nxt = masked_line[i + 1] if i + 1 < len(masked_line) else ""
        if c == "!" and nxt not in "=" and nxt != "":
            out.append((i, i + 1, "", "not-drop"))
        if c == "-" and (nxt.isalnum() or nxt in "_(") :
            prev, j = _prev_code_char(masked_line, i)
            before_word = re.search(r"(\w+)\s*$", masked_line[:i])
            unary = (prev is not None and prev in "(,[{?:=<>+-*/&|!") or (
                before_word is not None and before_word.group(1) == "return")
            if prev == "-" or (prev == ">" and j == i - 1):
                unary = False  # "--", "->"
            if unary:
                out.append((i, i + 1, "", "sign-drop"))

    for m in _NUMBER.finditer(masked_line):
        lit = m.group(1)
        if masked_line[:m.start(1)].endswith("<"):
            continue  # a template argument (head<3>): a different type, not a different value
        if re.fullmatch(r"\d+", lit):
            rep = str(int(lit) + 1)
        else:
            value = float(lit) * 2
            rep = repr(value)
        out.append((m.start(1), m.end(1), rep, "const"))

    for m in re.finditer(r"\b(true|false)\b", masked_line):
        out.append((m.start(), m.end(), "false" if m.group(1) == "true" else "true", "bool"))
    for m in re.finditer(r"\bstd::(min|max)\b", masked_line):
        out.append((m.start(1), m.end(1), "max" if m.group(1) == "min" else "min", "minmax"))

    for m in re.finditer(r"([A-Za-z_][\w:]*)\(", masked_line):
        if m.group(1) in _KEYWORDS_BEFORE_PAREN:
            continue
        close = _matching_paren(masked_line, m.end() - 1)
        if close is None:
            continue
        inner_start = m.end()
        args = _split_args(masked_line[inner_start:close])
        if len(args) < 2:
            continue
        texts = [masked_line[inner_start + a:inner_start + b].strip() for a, b in args]
        if not all(_SIMPLE_ARG.match(t) for t in texts):
            continue
        for k in range(len(args) - 1):
            if texts[k] == texts[k + 1]:
                continue
            a0 = inner_start + args[k][0]
            b1 = inner_start + args[k + 1][1]
            seg = masked_line[a0:b1]
            lead = len(seg) - len(seg.lstrip())
            out.append((a0 + lead, b1, f"{texts[k + 1]}, {texts[k]}", "swap-args"))

    starts_statement = prev_code_line is None or prev_code_line.rstrip().endswith(
        (";", "{", "}", ":"))
    if starts_statement and stripped.endswith(";") and not re.match(
            r"^(return|throw|break|continue|case|default)\b", stripped):
        single = (re.match(r"^(\+\+|--)[\w.\[\]>-]+;$", stripped) or
                  re.match(r"^[\w.\[\]:>-]+(\+\+|--);$", stripped) or
                  re.match(r"^[\w.:\[\]>-]+\s*([-+*/]?=)\s[^=].*;$", stripped) or
                  re.match(r"^[\w.:\[\]>-]+\(.*\);$", stripped) or
                  re.match(r"^if \(.*\) [^{]*;$", stripped))
        if single and stripped.count("(") == stripped.count(")"):
            lead = len(masked_line) - len(masked_line.lstrip())
            out.append((lead, len(masked_line.rstrip()), "", "drop-stmt"))
    return out


def generate(path, text, operators=OPERATORS):
    """All mutants of one file's text, in file order."""
    masked = mask(text)
    mutants = []
    offset = 0
    seen_lines = {}
    prev_code = None
    original_lines = text.split("\n")
    for number, masked_line in enumerate(masked.split("\n"), start=1):
        original = original_lines[number - 1]
        key = original.strip()
        occurrence = seen_lines.get(key, 0)
        seen_lines[key] = occurrence + 1
        digest = hashlib.sha1(key.encode()).hexdigest()[:10]
        lead = len(original) - len(original.lstrip())
        for s, e, rep, op in sorted(set(_line_mutations(masked_line, prev_code))):
            if op not in operators:
                continue
            ident = f"{path}:{digest}:{occurrence}:{op}:{s - lead}:{e - s}"
            mutants.append(Mutant(path, number, offset + s, offset + e, rep, op, ident, original))
        if masked_line.strip():
            prev_code = masked_line
        offset += len(masked_line) + 1
    return mutants
