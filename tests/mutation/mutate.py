#!/usr/bin/env python3
"""Mutation testing of the library's headers against the project's own test suite.

    python3 tests/mutation/mutate.py [--build-dir DIR] [--jobs N] [--sample N --seed S]
                                     [--files GLOB] [--min-score PCT] [--report FILE] [--rerun REPORT]
                                     [--resume REPORT] [--ids FILE]
                                     [--list]

It generates one-token mutants of include/unicycle_control/**/*.hpp (mutants.py: operator and
comparison swaps, sign flips, dropped terms, factors and statements, constant changes, swapped
arguments; a field or a local replaced by a sibling of the same type, a latch that forgets),
and for each one rebuilds and runs the tests that can see it:

- a test unit is one test source file linked alone with the Catch2 main (the fuzz-corpus replay
  and the RapidCheck properties are units too); a unit sees a mutant when its source includes
  the mutated header, directly or not (from the compiler's own dependency list);
- the unit's object is compiled from a worker's private copy of include/ holding the mutant, and
  linked with the objects of the baseline build that do not see it;
- units run in order of how many mutants they have killed so far, and a mutant killed by one
  unit (failed test, crash, or ten times the unit's baseline time) is not run on the others;
- with --coverage, each unit is first built with gcov (at -O0, where every line with code keeps
  its entry) and run once, and a mutant of a line that some unit executes is run only on the
  units that execute it (a unit that never runs the line cannot tell the mutant apart; skipping
  it can only turn a kill into a survivor, never the reverse). Lines no unit has code for
  (declarations, constants) are run on every unit.

A survivor judged equivalent to the original program is listed in equivalent.txt beside this
file with the reason; the score is killed / (mutants - equivalent - not compiling).
Exit status: 0, or 1 when --min-score is given and not reached, 2 on a usage or setup error.
"""
import argparse
import concurrent.futures
import fnmatch
import json
import os
import random
import re
import shlex
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutants as mutgen  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INCLUDE = os.path.join(ROOT, "include")
HERE = os.path.dirname(os.path.abspath(__file__))

# How a unit is run beyond its binary (mirrors tests/CMakeLists.txt).
RUN_ARGS = {"unicycle_control_fuzz_replay": [os.path.join(ROOT, "tests", "fuzz", "corpus")]}
PCH_TEXT = "#include <catch2/catch.hpp>\n#include <Eigen/Core>\n" \
           "#include <random>\n#include <string>\n#include <vector>\n"
RUN_ENV = {"unicycle_control_properties": {"RC_PARAMS": "max_success=10000 seed=42"}}


def log(*args):
    print(*args, flush=True)


def fail(message):
    print(f"mutate.py: {message}", file=sys.stderr)
    sys.exit(2)


# Issue 23's operators, reported apart from the others as well as with them: a field or a local
# replaced by a sibling of the same type, and a latch or state member that forgets.
SUBSTITUTION_OPERATORS = ("subst-member", "subst-local", "latch-drop")


def score_lines(results):
    """The score of every mutant, of the substitution operators and of the others: one line each,
    `name: P% (killed / non-equivalent)`. A timeout counts as killed; equivalent and
    non-compiling mutants are not scored. results: (operator, status) pairs."""
    def score(rows):
        killed = sum(1 for _, status in rows if status in ("killed", "timeout"))
        scored = killed + sum(1 for _, status in rows if status == "survived")
        return f"{100.0 * killed / scored if scored else 100.0:.1f}% ({killed} / {scored})"
    rows = list(results)
    subst = [r for r in rows if r[0] in SUBSTITUTION_OPERATORS]
    others = [r for r in rows if r[0] not in SUBSTITUTION_OPERATORS]
    return [f"  all operators: {score(rows)}",
            f"  substitution ({', '.join(SUBSTITUTION_OPERATORS)}): {score(subst)}",
            f"  the others: {score(others)}"]


def carry_over(earlier, mutants, keep_survivors):
    """Split mutants into those to run and those whose result an earlier report already holds.

    earlier: {id: result} of that report. A result is carried when its id (which names the
    mutated line's text) is among today's mutants, and, unless keep_survivors, it did not
    survive. Returns (to run, [(mutant, result) carried], [ids of the report now gone])."""
    by_id = {m.ident: m for m in mutants}
    gone = [i for i in earlier if i not in by_id]
    carried = [(by_id[i], r) for i, r in earlier.items()
               if i in by_id and (keep_survivors or r["status"] != "survived")]
    kept = {m.ident for m, _ in carried}
    return [m for m in mutants if m.ident not in kept], carried, gone


def covering_units(coverage, path, lines):
    """The names of the units that can see a mutant of `lines` (1-based) of `path`, or None for
    every unit that includes the header. coverage: {unit name: {path: {line: count}}}, from gcov.

    A unit sees the mutant when it executed one of its lines (count > 0). Where no unit has
    data for any of them (no code: a declaration, a constant, a line the compiler folded away),
    coverage cannot tell, and every unit is run. Where units have code for them but none ran it,
    those units are run: code run only in a child process that aborts (a death test) leaves no
    count behind."""
    executable = any(line in cov.get(path, {}) for cov in coverage.values() for line in lines)
    if not executable:
        return None
    ran = {name for name, cov in coverage.items()
           if any(cov.get(path, {}).get(line, 0) > 0 for line in lines)}
    return ran or {name for name, cov in coverage.items()
                   if any(line in cov.get(path, {}) for line in lines)}


def parse_gcov_json(document, root):
    """{repository path: {line: count}} of the library headers in one `gcov -t -j` document."""
    out = {}
    prefix = os.path.join(root, "include", "unicycle_control") + os.sep
    cwd = document.get("current_working_directory", root)
    for f in document.get("files", []):
        full = os.path.realpath(os.path.join(cwd, f["file"]))
        if not full.startswith(prefix):
            continue
        lines = out.setdefault(os.path.relpath(full, root), {})
        for entry in f.get("lines", []):
            n = entry["line_number"]
            lines[n] = lines.get(n, 0) + entry["count"]
    return out


def load_equivalents(path):
    """{mutant id: reason} from equivalent.txt (`id  reason`, # comments)."""
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            ident, _, reason = line.partition(" ")
            out[ident] = reason.strip()
    return out


def all_mutants(pattern):
    texts = {}
    for dirpath, _, files in os.walk(os.path.join(INCLUDE, "unicycle_control")):
        for name in sorted(files):
            if name.endswith(".hpp"):
                rel = os.path.relpath(os.path.join(dirpath, name), ROOT)
                with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
                    texts[rel] = f.read()
    # A field's siblings come from every header: code reads the parameter structs of others.
    siblings = mutgen.sibling_fields(texts[rel] for rel in sorted(texts))
    found = []
    for rel in sorted(texts):
        if pattern and not fnmatch.fnmatch(rel, pattern):
            continue
        found.extend(mutgen.generate(rel, texts[rel], siblings=siblings))
    found.sort(key=lambda m: (m.path, m.start, m.end, m.operator, m.replacement))
    return found


class Unit:
    """One test source (plus objects that see no library header) linked as its own binary."""

    def __init__(self, target, source, compile_args, compile_dir, object_path, others,
                 link_prefix, link_suffix, cwd):
        self.target, self.source, self.compile_args = target, source, compile_args
        self.compile_dir = compile_dir
        self.object_path, self.others = object_path, others
        self.link_prefix, self.link_suffix, self.cwd = link_prefix, link_suffix, cwd
        self.name = f"{target}:{os.path.relpath(source, ROOT)}"
        self.headers = set()
        self.baseline_seconds = 0.0
        self.kills = 0
        self.kills_by_header = {}
        self.compile_seconds = 3.0  # refined by every compile
        self.pch = None
        self.coverage = {}  # {header path: {line: count}} with --coverage

    def compile_cmd(self, include_dir, obj, pch=None):
        args = []
        for a in self.compile_args:
            if a == "-I" + INCLUDE:
                a = "-I" + include_dir
            if a == "-Werror":
                continue  # a mutant that only draws a warning is still a mutant
            args.append(a)
        out = args.index("-o")
        args[out + 1] = obj
        if pch:
            args[1:1] = ["-include", pch]
        return args

    def flags_without_io(self):
        """The compile flags less the source, the output and the library's include path."""
        args = list(self.compile_args)
        out = args.index("-o")
        del args[out:out + 2]
        return [a for a in args[1:] if a not in (self.source, "-c", "-Werror", "-I" + INCLUDE)
                and os.path.realpath(a) != self.source]

    def link_cmd(self, obj, binary):
        return self.link_prefix + [obj] + self.others + ["-o", binary] + self.link_suffix

    def run(self, binary, timeout):
        env = dict(os.environ, **RUN_ENV.get(self.target, {}))
        start = time.monotonic()
        try:
            proc = subprocess.run([binary] + RUN_ARGS.get(self.target, []), cwd=self.cwd, env=env,
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  timeout=timeout)
            code = proc.returncode
            tail = proc.stdout.decode(errors="replace")[-2000:]
        except subprocess.TimeoutExpired:
            code, tail = None, "timeout"
        return code, tail, time.monotonic() - start


def discover_units(build):
    """Units from the baseline build's compile_commands.json and link lines."""
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as f:
        commands = json.load(f)
    tests_dir = os.path.join(ROOT, "tests")
    generated_dir = os.path.realpath(os.path.join(build, "tests", "generated"))  # test_aliases.cpp
    by_object = {}
    for c in commands:
        src = os.path.realpath(c["file"])
        # Not units: the consumer builds, and the no-exceptions refusal driver, which takes a
        # case on its command line and is judged by tests/no_exceptions/check.py.
        if not (src.startswith(tests_dir + os.sep) or src.startswith(generated_dir + os.sep)) or \
                "/tests/consumer/" in src or "/tests/no_exceptions/" in src:
            continue
        args = c.get("arguments") or shlex.split(c["command"])
        obj = args[args.index("-o") + 1]
        by_object[os.path.normpath(os.path.join(c["directory"], obj))] = (src, args, c["directory"])

    units = []
    tests_build = os.path.join(build, "tests")
    for target in sorted(os.listdir(os.path.join(tests_build, "CMakeFiles"))):
        if not target.endswith(".dir"):
            continue
        link_txt = os.path.join(tests_build, "CMakeFiles", target, "link.txt")
        if not os.path.exists(link_txt):
            continue
        name = target[:-4]
        with open(link_txt, encoding="utf-8") as f:
            link = shlex.split(f.read().strip())
        out = link.index("-o")
        objects = [a for a in link[:out] if a.endswith(".o")]
        prefix = [a for a in link[:out] if not a.endswith(".o")]
        suffix = link[out + 2:]
        abs_objects = [os.path.normpath(os.path.join(tests_build, o)) for o in objects]
        own = [o for o in abs_objects if f"/{target}/" in o and o in by_object]
        for o in own:
            src, args, directory = by_object[o]
            headers = dependencies(args, directory)
            if not headers:
                continue  # sees no library header (e.g. the fuzz replay's main)
            others = [x for x in abs_objects if x != o and
                      (f"/{target}/" not in x or not dependencies(*by_object[x][1:]))]
            unit = Unit(name, src, args, directory, o, others, prefix, suffix, tests_build)
            unit.headers = headers
            units.append(unit)
    return units


_DEPS_CACHE = {}


def dependencies(args, directory):
    """The library headers a compile command's source includes, as repository paths."""
    key = tuple(args)
    if key in _DEPS_CACHE:
        return _DEPS_CACHE[key]
    cmd = [a for a in args]
    out = cmd.index("-o")
    del cmd[out:out + 2]
    cmd += ["-MM", "-MF", "-"]
    proc = subprocess.run(cmd, cwd=directory, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, check=False)
    if proc.returncode != 0:
        fail(f"dependency scan failed: {' '.join(cmd)}\n{proc.stderr}")
    files = proc.stdout.replace("\\\n", " ").split(":", 1)[1].split()
    prefix = os.path.join(INCLUDE, "unicycle_control") + os.sep
    headers = {os.path.relpath(os.path.realpath(x), ROOT) for x in files
               if os.path.realpath(x).startswith(prefix)}
    _DEPS_CACHE[key] = headers
    return headers


def measure_coverage(units, work, jobs):
    """Each unit built with --coverage, run once, and read back with gcov (Unit.coverage)."""
    cov_dir = os.path.join(work, "coverage")
    os.makedirs(cov_dir)

    def one(u):
        safe = re.sub(r"\W", "_", u.name)
        obj = os.path.join(cov_dir, safe + ".o")
        binary = os.path.join(cov_dir, safe)
        # -O0: optimised code merges and drops lines from the line table (at -O1 a unit running
        # the third RK4 stage had no entry for its line), and a unit with no entry for a line
        # is taken not to run it.
        compile_cmd = [a for a in u.compile_cmd(INCLUDE, obj) if not re.fullmatch(r"-O\w*", a)]
        steps = [(compile_cmd + ["-O0", "--coverage"], u.compile_dir),
                 (u.link_cmd(obj, binary) + ["--coverage"], u.cwd)]
        for cmd, cwd in steps:
            proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  text=True)
            if proc.returncode != 0:
                fail(f"coverage build of {u.name} failed:\n{proc.stdout[-2000:]}")
        code, tail, _ = u.run(binary, timeout=60 * max(1.0, u.baseline_seconds) + 60)
        if code != 0:
            fail(f"unit {u.name} fails built with --coverage:\n{tail}")
        proc = subprocess.run(["gcov", "-t", "-j", "-o", cov_dir, obj], cwd=u.compile_dir,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if proc.returncode != 0:
            fail(f"gcov of {u.name} failed:\n{proc.stderr[-2000:]}")
        u.coverage = parse_gcov_json(json.loads(proc.stdout), ROOT)

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(one, units))


def configure_and_build(build, jobs):
    cfg = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=MutationTesting",
           # -O1 with assertions on: Eigen's index checks and libstdc++'s precondition checks
           # (std::clamp's lo <= hi, ...) turn a mutant that breaks them into a kill.
           "-DCMAKE_CXX_FLAGS_MUTATIONTESTING=-O1 -D_GLIBCXX_ASSERTIONS", "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON",
           "-DUNICYCLE_CONTROL_BUILD_EXAMPLES=OFF", "-DUNICYCLE_CONTROL_BUILD_TESTS=ON",
           "-DUNICYCLE_CONTROL_BUILD_BENCHMARKS=OFF", "-DUNICYCLE_CONTROL_SANITIZE=OFF",
           "-DUNICYCLE_CONTROL_BUILD_PYTHON=OFF"]
    for cmd in (cfg, ["cmake", "--build", build, "-j", str(jobs)]):
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if proc.returncode != 0:
            fail(f"baseline build failed: {' '.join(cmd)}\n{proc.stdout[-4000:]}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build", "mutation"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--sample", type=int, help="run a random sample of N mutants")
    parser.add_argument("--seed", type=int, default=1, help="seed of --sample")
    parser.add_argument("--files", help="only headers matching this glob (repository paths)")
    parser.add_argument("--operators", help="comma-separated subset of: " +
                        ",".join(mutgen.OPERATORS))
    parser.add_argument("--min-score", type=float, help="exit 1 below this score [%%]")
    parser.add_argument("--report", help="write one JSON line per mutant here")
    parser.add_argument("--rerun", metavar="REPORT",
                        help="run only what survived in this earlier --report or is new since, "
                             "and count its other results")
    parser.add_argument("--resume", metavar="REPORT",
                        help="continue an interrupted run: carry over every result of this "
                             "earlier --report whose line is unchanged, survivors included, "
                             "and run the rest")
    parser.add_argument("--ids", metavar="FILE",
                        help="run only the mutants whose ids this file lists, one per line (a "
                             "test checked against the bugs it was written for)")
    parser.add_argument("--coverage", action="store_true",
                        help="run each mutant only on the units that execute its line (gcov)")
    parser.add_argument("--list", action="store_true", help="list the mutants and stop")
    parser.add_argument("--equivalents", default=os.path.join(HERE, "equivalent.txt"))
    args = parser.parse_args()
    if args.jobs < 1:
        fail(f"--jobs: must be >= 1, got {args.jobs}")
    if args.sample is not None and args.sample < 1:
        fail(f"--sample: must be >= 1, got {args.sample}")

    mutants = all_mutants(args.files)
    if args.operators:
        wanted = set(args.operators.split(","))
        unknown = wanted - set(mutgen.OPERATORS)
        if unknown:
            fail(f"--operators: unknown {','.join(sorted(unknown))}")
        mutants = [m for m in mutants if m.operator in wanted]
    texts = {}
    for m in mutants:
        if m.path not in texts:
            with open(os.path.join(ROOT, m.path), encoding="utf-8") as f:
                texts[m.path] = f.read()
    if args.ids:
        with open(args.ids, encoding="utf-8") as f:
            wanted_ids = {line.split()[0] for line in f if line.strip() and not line.startswith("#")}
        unknown_ids = wanted_ids - {m.ident for m in mutants}
        if unknown_ids:
            fail(f"--ids: no such mutant (its line changed?): {', '.join(sorted(unknown_ids))}")
        mutants = [m for m in mutants if m.ident in wanted_ids]
    total = len(mutants)
    if args.sample is not None and args.sample < total:
        mutants = sorted(random.Random(args.seed).sample(mutants, args.sample),
                         key=lambda m: (m.path, m.start))
    carried = []  # (mutant, result) of an earlier run, counted but not run again
    if args.rerun and args.resume:
        fail("--rerun and --resume: give one")
    earlier_report = args.rerun or args.resume
    if earlier_report:
        with open(earlier_report, encoding="utf-8") as f:
            earlier = {r["id"]: r for r in map(json.loads, f)}
        # A mutant's id names its line's text: a result is carried over only for a line that
        # is still there, unchanged. Mutants of new or changed lines are run; --rerun runs the
        # survivors again too (against tests that may have changed since).
        mutants, carried, gone = carry_over(earlier, mutants, keep_survivors=bool(args.resume))
        what = "survivors of it and new lines" if args.rerun else "not in it"
        log(f"--{'rerun' if args.rerun else 'resume'}: {len(mutants)} mutants run ({what}), "
            f"{len(carried)} results carried over, {len(gone)} of its mutants gone with their "
            f"lines")
    equivalents = load_equivalents(args.equivalents)
    if args.list:
        for m in mutants:
            mark = "  [equivalent]" if m.ident in equivalents else ""
            log(f"{m.ident}  {m.path}:{m.line}  {m.operator}: {m.describe(texts[m.path])}{mark}")
        log(f"{len(mutants)} of {total} mutants")
        return 0

    build = os.path.abspath(args.build_dir)
    t0 = time.monotonic()
    log(f"baseline build in {build} ...")
    configure_and_build(build, args.jobs)
    units = discover_units(build)
    if not units:
        fail("no test units found in the baseline build")
    work = os.path.join(build, "mutation-work")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    log(f"{len(units)} test units; baseline runs:")
    for u in units:
        binary = os.path.join(work, "baseline-" + re.sub(r"\W", "_", u.name))
        subprocess.run(u.link_cmd(u.object_path, binary), cwd=u.cwd, check=True)
        code, tail, seconds = u.run(binary, timeout=600)
        if code != 0:
            fail(f"unit {u.name} fails without a mutant:\n{tail}")
        u.baseline_seconds = seconds
        log(f"  {u.name}: {seconds:.2f} s, sees {len(u.headers)} headers")

    # Catch2 and Eigen precompiled once per distinct set of flags: a quarter off every compile.
    pch_dir = os.path.join(work, "pch")
    os.makedirs(pch_dir)
    pch_by_flags = {}
    for u in units:
        flags = tuple(u.flags_without_io())
        if flags not in pch_by_flags:
            header = os.path.join(pch_dir, f"pch{len(pch_by_flags)}.hpp")
            with open(header, "w", encoding="utf-8") as f:
                f.write(PCH_TEXT)
            proc = subprocess.run([u.compile_args[0], *flags, "-x", "c++-header", header,
                                   "-o", header + ".gch"], cwd=u.compile_dir,
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if proc.returncode != 0:
                log(f"  precompiled header not built, compiling without: {proc.stdout[-500:]}")
            pch_by_flags[flags] = header if proc.returncode == 0 else None
        u.pch = pch_by_flags[flags]

    coverage = None
    if args.coverage:
        log("coverage: each unit built with --coverage and run once ...")
        measure_coverage(units, work, args.jobs)
        coverage = {u.name: u.coverage for u in units}

    lock = threading.Lock()
    free_workers = list(range(args.jobs))
    for k in free_workers:
        shutil.copytree(INCLUDE, os.path.join(work, f"w{k}", "include"))

    def evaluate(m):
        with lock:
            k = free_workers.pop()
        try:
            return run_mutant(m, k)
        finally:
            with lock:
                free_workers.append(k)

    def run_mutant(m, k):
        wdir = os.path.join(work, f"w{k}")
        target = os.path.join(wdir, "include", os.path.relpath(m.path, "include"))
        original = texts[m.path]
        with open(target, "w", encoding="utf-8") as f:
            f.write(m.apply(original))
        try:
            seeing = [u for u in units if m.path in u.headers]
            skipped = 0
            if coverage is not None:
                first = original.count("\n", 0, m.start) + 1
                lines = range(first, original.count("\n", 0, max(m.start, m.end - 1)) + 2)
                covering = covering_units(coverage, m.path, lines)
                if covering is not None:
                    skipped = sum(1 for u in seeing if u.name not in covering)
                    seeing = [u for u in seeing if u.name in covering]
            with lock:  # most kills of this header's mutants per second of compiling first
                seeing.sort(key=lambda u: (-(u.kills_by_header.get(m.path, 0) + 0.1 * u.kills + 1) /
                                           (u.compile_seconds + u.baseline_seconds)))
            started = time.monotonic()
            result = {"status": "survived", "by": None, "units_run": 0}
            for u in seeing:
                obj = os.path.join(wdir, "unit.o")
                binary = os.path.join(wdir, "unit")
                compile_start = time.monotonic()
                proc = subprocess.run(u.compile_cmd(os.path.join(wdir, "include"), obj, u.pch),
                                      cwd=u.compile_dir,
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                      timeout=600)
                with lock:
                    u.compile_seconds = 0.7 * u.compile_seconds + 0.3 * (
                        time.monotonic() - compile_start)
                if proc.returncode != 0:
                    # Not a program: no unit may build it (a unit that compiled it did not
                    # instantiate the mutated template).
                    result = {"status": "not-compiling", "by": u.name,
                              "units_run": result["units_run"]}
                    break
                subprocess.run(u.link_cmd(obj, binary), cwd=u.cwd, check=True)
                code, tail, _ = u.run(binary, timeout=10 * u.baseline_seconds + 10)
                result["units_run"] += 1
                if code != 0:
                    result = {"status": "timeout" if code is None else "killed", "by": u.name,
                              "units_run": result["units_run"]}
                    with lock:
                        u.kills += 1
                        u.kills_by_header[m.path] = u.kills_by_header.get(m.path, 0) + 1
                    break
            if not seeing:
                why = "no test unit executes this line" if skipped else \
                    "no test unit includes this header"
                result = {"status": "survived", "by": why, "units_run": 0}
            if coverage is not None:
                result["units_skipped"] = skipped
            result["seconds"] = round(time.monotonic() - started, 2)
            if result["status"] == "survived" and m.ident in equivalents:
                result["status"] = "equivalent"
                result["by"] = equivalents[m.ident]
            return result
        finally:
            with open(target, "w", encoding="utf-8") as f:
                f.write(original)

    log(f"running {len(mutants)} of {total} mutants on {args.jobs} workers ...")
    results = []
    report = open(args.report, "w", encoding="utf-8") if args.report else None
    if report:
        for _, r in carried:
            report.write(json.dumps(dict(r, carried=True)) + "\n")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(evaluate, m): m for m in mutants}
        done = 0
        for fut in concurrent.futures.as_completed(futures):
            m = futures[fut]
            r = fut.result()
            done += 1
            results.append((m, r))
            if report:
                report.write(json.dumps({"id": m.ident, "file": m.path, "line": m.line,
                                         "operator": m.operator,
                                         "mutation": m.describe(texts[m.path]),
                                         "mutated_line": m.mutated_line(texts[m.path]),
                                         **r}) + "\n")
                report.flush()
            if r["status"] in ("survived",):
                log(f"  [{done}/{len(mutants)}] SURVIVED {m.path}:{m.line} {m.operator}: "
                    f"{m.describe(texts[m.path])}\n      {m.mutated_line(texts[m.path])}")
            elif sys.stdout.isatty():
                print(f"\r  [{done}/{len(mutants)}]", end="", flush=True)
    if report:
        report.close()

    if carried:
        equivalents_now = load_equivalents(args.equivalents)
        for m, r in carried:
            if r["status"] == "equivalent" and m.ident not in equivalents_now:
                r = dict(r, status="survived")
            elif r["status"] == "survived" and m.ident in equivalents_now:  # --resume
                r = dict(r, status="equivalent", by=equivalents_now[m.ident])
            results.append((m, r))
    counts = {}
    for _, r in results:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    killed = counts.get("killed", 0) + counts.get("timeout", 0)
    scored = killed + counts.get("survived", 0)
    score = 100.0 * killed / scored if scored else 100.0
    results.sort(key=lambda mr: (mr[0].path, mr[0].start))
    log("")
    for status in ("survived", "equivalent"):
        rows = [(m, r) for m, r in results if r["status"] == status]
        if rows:
            log(f"{status}:")
            for m, r in rows:
                why = f"  ({r['by']})" if status == "equivalent" or r["by"] else ""
                log(f"  {m.ident}\n      {m.path}:{m.line} {m.operator}: "
                    f"{m.describe(texts[m.path])}{why}\n      {m.mutated_line(texts[m.path])}")
    minutes = (time.monotonic() - t0) / 60
    log(f"mutants: {len(results)} of {total}; killed {counts.get('killed', 0)}, "
        f"timeout {counts.get('timeout', 0)}, survived {counts.get('survived', 0)}, "
        f"equivalent {counts.get('equivalent', 0)}, not compiling "
        f"{counts.get('not-compiling', 0)}")
    log(f"mutation score: {score:.1f}% ({killed} / {scored} non-equivalent) in {minutes:.1f} min")
    for line in score_lines((m.operator, r["status"]) for m, r in results):
        log(line)
    if args.min_score is not None and score < args.min_score:
        log(f"mutation score {score:.1f}% is below --min-score {args.min_score}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
