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
    "subst-member", # .field -> .sibling: another field of the same type in the same struct
    "subst-local",  # a local -> the nearest other local of the same type in scope
    "latch-drop",   # m_ = m_ || e -> m_ = e; !m_ && e -> e; a multi-line m_ = ...; removed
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


_SCALAR_TYPES = r"(?:Scalar|bool|int|long|double|float|std::size_t)"
_FIELD = re.compile(r"^\s*(?:static constexpr |const )?(" + _SCALAR_TYPES +
                    r") (\w+)(?: = [^;]*| \{[^;]*\}|\{[^;]*\})?;\s*$")
_TYPE_OPEN = re.compile(r"^(?:struct|class) (\w+)\b[^;]*\{\s*$")
_LOCAL = re.compile(r"^\s*(?:const )?(" + _SCALAR_TYPES + r") (\w+)(?: = |\()")


def sibling_fields(texts):
    """{field: [siblings]}: for each data member of a struct or class (of a scalar, bool or
    integer type), the other members of the same type in every type that declares it (only
    those shared by all of them, so a substitution compiles whichever type the access is on),
    in declaration order starting after the field itself."""
    groups = []  # (type name, member type, [fields in order])
    for text in texts:
        masked = mask(text)
        stack = []  # [type name or None, brace depth at which its members are]
        depth = 0
        current = {}
        for line in masked.split("\n"):
            opened = _TYPE_OPEN.match(line.strip())
            if opened and stack is not None:
                stack.append((opened.group(1), depth + 1))
            if stack and depth == stack[-1][1]:
                f = _FIELD.match(line)
                if f and "(" not in line.split("=")[0]:
                    key = (stack[-1][0], f.group(1))
                    current.setdefault(key, []).append(f.group(2))
            depth += line.count("{") - line.count("}")
            while stack and depth < stack[-1][1]:
                name, _ = stack.pop()
                for (type_name, member_type), fields in list(current.items()):
                    if type_name == name:
                        groups.append((type_name, member_type, fields))
                        del current[(type_name, member_type)]
    options = {}
    for _, _, fields in groups:
        for i, f in enumerate(fields):
            others = fields[i + 1:] + fields[:i]
            options.setdefault(f, []).append(others)
    out = {}
    for f, lists in options.items():
        shared = [g for g in lists[0] if all(g in other for other in lists[1:])]
        if shared:
            out[f] = shared
    return out


def _member_mutations(masked_line, siblings, own):
    """Accesses (a.f, a->f) take their siblings from every header; bare members (f_, in the
    class's own code) from this file's types only."""
    out = []
    for m in re.finditer(r"(?:(?<=\.)|(?<=->)|(?<![\w.>:]))([A-Za-z_]\w*)\b(?!\s*\()",
                         masked_line):
        name = m.group(1)
        before = masked_line[:m.start(1)]
        is_access = before.endswith((".", "->"))
        table = siblings if is_access else own
        if name not in table:
            continue
        if not is_access and not name.endswith("_"):
            continue  # a bare name is a member only in the class's own code (trailing _)
        if not is_access and re.search(r"(?:" + _SCALAR_TYPES + r")\s*$", before):
            continue  # its declaration
        out.append((m.start(1), m.end(1), table[name][0], "subst-member"))
    return out


def _local_mutations(masked_lines):
    """{line index: [(start, end, replacement, "subst-local")]} over a file's masked lines: each
    read of a local is replaced by the most recently declared other local of the same type in
    scope. Locals are those declared in a code block (a brace opened on a line with a ")":
    a function, a lambda, an if or a loop), not a type's fields."""
    out = {}
    scopes = [(False, [])]  # per open brace: (is code, [(name, type)] declared in it)
    for index, line in enumerate(masked_lines):
        declared = _LOCAL.match(line)
        if declared and declared.group(0).endswith("(") and not line.rstrip().endswith(";"):
            declared = None  # a function's declaration, not a direct-initialised local
        in_code = scopes[-1][0]
        in_scope = [d for code, scope in scopes if code for d in scope]
        if in_code and not _SKIP_LINE.match(line):
            for m in re.finditer(r"(?<![\w.>:])([A-Za-z_]\w*)\b(?!\s*\()", line):
                name = m.group(1)
                if declared and m.start(1) == declared.start(2):
                    continue
                types = [t for n, t in in_scope if n == name]
                if not types:
                    continue
                if re.match(r"\s*(=[^=]|[-+*/]=)", line[m.end(1):]):
                    continue  # assigned, not read
                others = [n for n, t in reversed(in_scope) if t == types[-1] and n != name]
                if others:
                    out.setdefault(index, []).append(
                        (m.start(1), m.end(1), others[0], "subst-local"))
            if declared:
                scopes[-1][1].append((declared.group(2), declared.group(1)))
        for i, c in enumerate(line):
            if c == "{":
                scopes.append((")" in line[:i] or (in_code and not line[:i].strip()), []))
            elif c == "}" and len(scopes) > 1:
                scopes.pop()
    return out


def _latch_mutations(masked_line, next_lines):
    out = []
    # m_ = m_ || e  ->  m_ = e: the latch forgets
    for m in re.finditer(r"\b(\w+_) = (\1 \|\| )", masked_line):
        out.append((m.start(2), m.end(2), "", "latch-drop"))
    # !m_ && e -> e, e && !m_ -> e: the guard that keeps a latched state is dropped
    for m in re.finditer(r"!\w+_ && ", masked_line):
        out.append((m.start(), m.end(), "", "latch-drop"))
    for m in re.finditer(r" && !\w+_\b(?!\s*\()", masked_line):
        out.append((m.start(), m.end(), "", "latch-drop"))
    # an assignment to a member that continues on the next lines: removed whole
    stripped = masked_line.strip()
    a = re.match(r"^\w+_ (?:[-+*/|&]?=) ", stripped)
    if a and not stripped.endswith(";"):
        lead = len(masked_line) - len(masked_line.lstrip())
        extra = 0
        for nxt in next_lines:
            extra += len(nxt) + 1
            if nxt.rstrip().endswith(";"):
                out.append((lead, len(masked_line) + extra, "", "latch-drop"))
                break
            if nxt.rstrip().endswith(("{", "}")):
                break
    return out


def generate(path, text, operators=OPERATORS, siblings=None):
    """All mutants of one file's text, in file order. @p siblings: sibling_fields() of the
    files whose types this one uses (default: this file's own)."""
    own = sibling_fields([text])
    if siblings is None:
        siblings = own
    masked = mask(text)
    masked_lines = masked.split("\n")
    locals_by_line = _local_mutations(masked_lines) if "subst-local" in operators else {}
    mutants = []
    offset = 0
    seen_lines = {}
    prev_code = None
    original_lines = text.split("\n")
    for number, masked_line in enumerate(masked_lines, start=1):
        original = original_lines[number - 1]
        key = original.strip()
        occurrence = seen_lines.get(key, 0)
        seen_lines[key] = occurrence + 1
        digest = hashlib.sha1(key.encode()).hexdigest()[:10]
        lead = len(original) - len(original.lstrip())
        found = _line_mutations(masked_line, prev_code)
        if not _SKIP_LINE.match(masked_line):
            found += _member_mutations(masked_line, siblings, own)
            found += locals_by_line.get(number - 1, [])
            found += _latch_mutations(masked_line, masked_lines[number:number + 6])
        for s, e, rep, op in sorted(set(found)):
            if op not in operators:
                continue
            ident = f"{path}:{digest}:{occurrence}:{op}:{s - lead}:{e - s}"
            mutants.append(Mutant(path, number, offset + s, offset + e, rep, op, ident, original))
        if masked_line.strip():
            prev_code = masked_line
        offset += len(masked_line) + 1
    return mutants
