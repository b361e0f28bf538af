#!/usr/bin/python3
"""Deterministic mutation fuzzer of the scene reader, through the real command line.

Every shipped scene (reproduce/scenes/**/*.toml, tests/**/*.toml) is mutated into
thousands of variants (deleted/duplicated lines, swapped values, wrong types, extreme
numbers, integer overflow, truncation, non-UTF-8 bytes, unbalanced brackets and quotes,
broken particle CSVs, ...). For each mutant `cgcm info MUTANT` must either

  * accept it: exit status 0 with the scene report on stdout, or
  * reject it: exit status 2 with a message on stderr that names the mutant's file
    (the scene, or the particle CSV when the CSV is what is wrong),

and never crash (signal, sanitizer report, any other status) or hang (per-mutant timeout).
Mutant i is generated from Random(f"{seed}:{i}") alone, so a failure is reproduced by
its number whatever --jobs is; failing mutants are kept under --keep.

usage: fuzz_scene_reader.py --cgcm build/cgcm --source-dir . [--seed S] [--count N]
                            [--jobs J] [--timeout T] [--keep DIR] [--only I,J,...]
"""
import argparse
import collections
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# ---------------------------------------------------------------- values to plant

EXTREME_NUMBERS = [
    "0", "-0", "-0.0", "+0.0", "-1", "-1e-3", "1e308", "-1e308", "1.7976931348623157e308",
    "1e-308", "2.2250738585072014e-308", "5e-324", "4.9e-324", "1e-320", "1e-300", "1e300",
    "1e309", "-1e309", "nan", "+nan", "-nan", "inf", "+inf", "-inf", "9223372036854775807",
    "-9223372036854775808", "4611686018427387904", "2147483648", "-2147483649",
    "0x7fffffffffffffff", "0o777", "0b1", "1_000", "3.0e+2", "1e15", "1e-15", "0.5", "1",
    "2", "1e6", "1e20", "1e100",
]
OVERFLOW_INTEGERS = [
    "99999999999999999999", "-99999999999999999999", "9223372036854775808",
    "-9223372036854775809", "18446744073709551616", "0xffffffffffffffffff",
    "100000000000000000000000000000000000000", "0b" + "1" * 70, "0o" + "7" * 30,
]
WRONG_TYPES = [
    '"abc"', '""', '"1e-4"', "[1, 2]", "[]", '["a", "b", "c"]', "[[1], [2], [3]]", "{a = 1}",
    "{}", "true", "false", "1979-05-27", "1979-05-27T07:32:00Z", "07:32:00", "'literal'",
    '"""multi\nline"""', "[1, \"a\", 3]", "[true, true]", "[1.0, 2.0, 3.0, 4.0]",
    "[1e308, 1e308, 1e308]", "[nan, 1, 1]", "[0, 0, 0]", "[-1, 2, 3]",
]
NON_UTF8 = [b"\xff", b"\xfe\xff", b"\xc3\x28", b"\xa0\xa1", b"\xe2\x28\xa1", b"\xf0\x28\x8c\xbc",
            b"\xed\xa0\x80", b"\xc0\xaf", b"\x80", b"\x00", b"\xef\xbb\xbf", b"\xf8\x88\x80\x80\x80"]
BRACKET_EDITS = ["[", "]", '"', "'", "{", "}", "[[", "]]", '"""', "'''", "=", "==", ",", ".", "\\"]
UNKNOWN_TABLES = ["[materal]", "[material.extra]", "[[material]]", "[domain.size]", "[run]",
                  "[initial]", "[gas]", "[effects]", "[ ]", "[\"\"]", "[a.b.c.d]"]

KEY_VALUE = re.compile(rb"^(\s*)([A-Za-z0-9_\-\.\"']+)(\s*=\s*)(.*?)(\s*(#.*)?)$")
HEADER = re.compile(rb"^\s*\[")


def lines_of(text):
    return text.split(b"\n")


def join(lines):
    return b"\n".join(lines)


def kv_lines(lines):
    return [i for i, l in enumerate(lines) if KEY_VALUE.match(l) and not l.lstrip().startswith(b"#")]


def replace_value(lines, i, new):
    m = KEY_VALUE.match(lines[i])
    lines[i] = m.group(1) + m.group(2) + m.group(3) + new + (m.group(5) or b"")


def pick_kv(rng, lines):
    idx = kv_lines(lines)
    return rng.choice(idx) if idx else None


# ---------------------------------------------------------------- scene mutations
# Each takes (rng, text) and returns the mutated bytes.

def m_delete_line(rng, text):
    lines = lines_of(text)
    cand = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith(b"#")] or [0]
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        if len(lines) > 1:
            i = rng.choice(cand)
            if i < len(lines):
                del lines[i]
    return join(lines)


def m_duplicate_line(rng, text):
    lines = lines_of(text)
    cand = [i for i, l in enumerate(lines) if l.strip()] or [0]
    i = rng.choice(cand)
    j = rng.choice([i + 1, rng.randrange(len(lines) + 1)])
    lines.insert(j, lines[i])
    return join(lines)


def m_swap_values(rng, text):
    lines = lines_of(text)
    idx = kv_lines(lines)
    if len(idx) < 2:
        return text
    a, b = rng.sample(idx, 2)
    va, vb = KEY_VALUE.match(lines[a]).group(4), KEY_VALUE.match(lines[b]).group(4)
    replace_value(lines, a, vb)
    replace_value(lines, b, va)
    return join(lines)


def m_wrong_type(rng, text):
    lines = lines_of(text)
    i = pick_kv(rng, lines)
    if i is None:
        return text
    replace_value(lines, i, rng.choice(WRONG_TYPES).encode())
    return join(lines)


def m_extreme_number(rng, text):
    lines = lines_of(text)
    i = pick_kv(rng, lines)
    if i is None:
        return text
    v = KEY_VALUE.match(lines[i]).group(4)
    new = rng.choice(EXTREME_NUMBERS).encode()
    if v.startswith(b"[") and rng.random() < 0.7:  # one component of an array
        parts = v.strip(b"[]").split(b",")
        parts[rng.randrange(len(parts))] = b" " + new
        new = b"[" + b",".join(parts).strip() + b"]"
    replace_value(lines, i, new)
    return join(lines)


def m_integer_overflow(rng, text):
    lines = lines_of(text)
    big = rng.choice(OVERFLOW_INTEGERS).encode()
    seeds = [i for i, l in enumerate(lines) if re.match(rb"^\s*seed\s*=", l)]
    if seeds and rng.random() < 0.5:
        replace_value(lines, rng.choice(seeds), big)
    elif rng.random() < 0.3:
        lines.insert(0, b"seed = " + big)
        return join([l for k, l in enumerate(lines) if k == 0 or not re.match(rb"^\s*seed\s*=", l)])
    else:
        i = pick_kv(rng, lines)
        if i is None:
            return text
        replace_value(lines, i, big)
    return join(lines)


def m_truncate(rng, text):
    return text[: rng.randrange(len(text) + 1)]


def m_non_utf8(rng, text):
    out = bytearray(text)
    for _ in range(rng.choice([1, 1, 2, 4])):
        bad = rng.choice(NON_UTF8)
        mode = rng.random()
        if mode < 0.4:  # inside a string value
            quotes = [m.start() + 1 for m in re.finditer(rb'"', bytes(out))]
            pos = rng.choice(quotes) if quotes else rng.randrange(len(out) + 1)
        elif mode < 0.6:  # inside a comment
            hashes = [m.start() + 1 for m in re.finditer(rb"#", bytes(out))]
            pos = rng.choice(hashes) if hashes else rng.randrange(len(out) + 1)
        else:
            pos = rng.randrange(len(out) + 1)
        if rng.random() < 0.3 and pos < len(out):
            out[pos:pos + len(bad)] = bad  # overwrite
        else:
            out[pos:pos] = bad
    return bytes(out)


def m_unbalanced(rng, text):
    out = bytearray(text)
    for _ in range(rng.choice([1, 1, 2])):
        structural = [i for i, c in enumerate(out) if c in b'[]"{}\'=']
        if structural and rng.random() < 0.5:
            i = rng.choice(structural)
            if rng.random() < 0.5:
                del out[i]
            else:
                out[i:i] = bytes([out[i]])
        else:
            pos = rng.randrange(len(out) + 1)
            out[pos:pos] = rng.choice(BRACKET_EDITS).encode()
    return bytes(out)


def m_structure(rng, text):
    """Tables where values go and back, unknown/duplicate/nested tables, keys moved."""
    lines = lines_of(text)
    r = rng.random()
    headers = [i for i, l in enumerate(lines) if HEADER.match(l)]
    if r < 0.25 and headers:  # a table header renamed or doubled
        i = rng.choice(headers)
        lines[i] = rng.choice(UNKNOWN_TABLES).encode()
    elif r < 0.45:  # a required table replaced by a value, or by an inline table
        name = rng.choice([b"material", b"domain", b"initial", b"run", b"gas", b"effects", b"gravity",
                           b"time_step"])
        lines.insert(0, name + b" = " + rng.choice([b"1", b'"x"', b"[1, 2]", b"{d = 1e-4}", b"{}"]))
    elif r < 0.65:  # a key moved into another table
        i = pick_kv(rng, lines)
        if i is not None and headers:
            line = lines.pop(i)
            lines.insert(rng.choice(headers) + 1 if rng.random() < 0.8 else 0, line)
    elif r < 0.8:  # dotted keys and a key that is a table
        i = pick_kv(rng, lines)
        if i is not None:
            m = KEY_VALUE.match(lines[i])
            lines[i] = m.group(1) + rng.choice([b"a.", b"material.", b"run.", b""]) + m.group(2) + \
                rng.choice([b".x", b"", b".0"]) + m.group(3) + m.group(4)
    else:  # a value-less or key-less line
        i = pick_kv(rng, lines)
        if i is not None:
            m = KEY_VALUE.match(lines[i])
            lines[i] = rng.choice([m.group(2) + b" =", b"= " + m.group(4), m.group(2), m.group(4)])
    return join(lines)


def m_byte_flip(rng, text):
    out = bytearray(text)
    for _ in range(rng.choice([1, 2, 4, 8])):
        if out:
            out[rng.randrange(len(out))] = rng.randrange(256)
    return bytes(out)


def m_tiny_huge_scale(rng, text):
    """Physically absurd but type-correct scales: every number of one table multiplied."""
    lines = lines_of(text)
    factor = rng.choice([1e300, 1e-300, 1e150, 1e-150, 1e30, 1e-30, -1.0, 1e100])
    num = re.compile(rb"^[-+]?(\d+\.?\d*([eE][-+]?\d+)?|\.\d+)$")
    start = rng.randrange(len(lines))
    for i in range(start, min(len(lines), start + rng.choice([3, 8, 30]))):
        m = KEY_VALUE.match(lines[i])
        if m and num.match(m.group(4)):
            try:
                replace_value(lines, i, repr(float(m.group(4)) * factor).encode())
            except (ValueError, OverflowError):
                pass
    return join(lines)


SCENE_MUTATIONS = {
    "delete_line": m_delete_line,
    "duplicate_line": m_duplicate_line,
    "swap_values": m_swap_values,
    "wrong_type": m_wrong_type,
    "extreme_number": m_extreme_number,
    "integer_overflow": m_integer_overflow,
    "truncate": m_truncate,
    "non_utf8": m_non_utf8,
    "unbalanced": m_unbalanced,
    "structure": m_structure,
    "byte_flip": m_byte_flip,
    "scale": m_tiny_huge_scale,
}

# ---------------------------------------------------------------- particle CSV mutations
# No shipped scene has kind = "file" yet, so this kind turns a scene's [initial] into one
# with a small valid particle list inside its box, then breaks the list.

def as_file_scene(text, csv_name):
    lines = lines_of(text)
    out, in_initial = [], False
    for l in lines:
        if HEADER.match(l):
            in_initial = l.strip() == b"[initial]"
            out.append(l)
            if in_initial:
                out += [b'kind = "file"', b'file = "' + csv_name.encode() + b'"']
            continue
        if in_initial and re.match(rb"^\s*(kind|phi|file)\s*=", l):
            continue
        out.append(l)
    return join(out)


def valid_csv(rng):
    # Metres, inside any shipped box (the smallest is 8 d of 75 um = 600 um).
    rows = [b"x,y,z,r"] if rng.random() < 0.5 else [b"# x,y,z,r,vx,vy,vz"]
    seven = rng.random() < 0.5
    for k in range(rng.randrange(1, 6)):
        p = [rng.uniform(0.0, 5e-4) for _ in range(3)] + [3.75e-5]
        if seven:
            p += [rng.uniform(-0.1, 0.1) for _ in range(3)]
        rows.append(",".join(repr(v) for v in p).encode())
    return rows


CSV_BAD_CELLS = [b"nan", b"NaN", b"inf", b"-inf", b"1e309", b"-1e309", b"abc", b"", b" ", b"0x1p3",
                 b"1e-400", b"--1", b"1,2", b"\xff", b"\"1\"", b"-0", b"1e308", b"-3.75e-5", b"0"]


def mutate_csv(rng, rows):
    rows = list(rows)
    r = rng.random()
    data = [i for i, l in enumerate(rows) if l and not l.startswith(b"#") and not l[:1].isalpha()]
    if r < 0.35 and data:  # one bad cell
        i = rng.choice(data)
        cells = rows[i].split(b",")
        cells[rng.randrange(len(cells))] = rng.choice(CSV_BAD_CELLS)
        rows[i] = b",".join(cells)
    elif r < 0.5 and data:  # a short or long row
        i = rng.choice(data)
        cells = rows[i].split(b",")
        n = rng.choice([0, 1, 2, 3, 5, 6, 8, 20])
        rows[i] = b",".join((cells * 5)[:n])
    elif r < 0.6 and data:  # negative or zero radius
        i = rng.choice(data)
        cells = rows[i].split(b",")
        cells[3] = rng.choice([b"-3.75e-5", b"0", b"-0", b"-1e308"])
        rows[i] = b",".join(cells)
    elif r < 0.68:  # empty list, or only a header
        rows = rows[:1] if rng.random() < 0.5 else []
    elif r < 0.76 and data:  # a particle outside the box, or huge
        i = rng.choice(data)
        cells = rows[i].split(b",")
        cells[rng.randrange(min(len(cells), 4))] = rng.choice([b"1e3", b"-1", b"1e300", b"-1e300", b"10"])
        rows[i] = b",".join(cells)
    elif r < 0.84:  # non-UTF-8 or NUL bytes, CR line ends
        blob = bytearray(b"\n".join(rows))
        pos = rng.randrange(len(blob) + 1)
        blob[pos:pos] = rng.choice(NON_UTF8 + [b"\r", b"\r\n"])
        return bytes(blob)
    elif r < 0.92:  # truncated
        blob = b"\n".join(rows)
        return blob[: rng.randrange(len(blob) + 1)]
    else:  # many identical particles (all overlapping)
        if data:
            rows += [rows[data[0]]] * rng.choice([1, 10, 100])
    return b"\n".join(rows) + (b"\n" if rng.random() < 0.7 else b"")


# ---------------------------------------------------------------- one mutant

KINDS = list(SCENE_MUTATIONS) + ["csv", "stacked"]


def make_mutant(seed, i, scenes, workdir):
    """Writes mutant i under workdir; returns (kind, scene, path, [names it may be named by])."""
    rng = random.Random(f"{seed}:{i}")
    # The first len(scenes) "mutants" are the shipped scenes themselves: the baseline.
    kind = "original" if i < len(scenes) else KINDS[i % len(KINDS)]
    src = scenes[i] if i < len(scenes) else scenes[rng.randrange(len(scenes))]
    if kind == "csv" and "paper" in src.parts:
        # Not the paper-size boxes: for a handful of particles in a 240 x 240 x 960 d box
        # `cgcm info` builds the DEM's full cell grid (6.6 GB, 13 s for d = 300 um), a cost of
        # the DEM system that is known and outside what this fuzzer tests.
        small = [p for p in scenes if "paper" not in p.parts]
        src = small[rng.randrange(len(small))]
    text = src.read_bytes()
    d = Path(workdir) / f"m{i:05d}"
    d.mkdir()
    stem = f"{src.stem}_m{i:05d}"
    path = d / f"{stem}.toml"
    names = [path.name]
    # Particle lists the original references travel with it.
    for m in re.finditer(rb'^\s*file\s*=\s*"([^"]+)"', text, re.M):
        ref = src.parent / m.group(1).decode(errors="replace")
        if ref.is_file():
            shutil.copy(ref, d / ref.name)
    if kind == "csv":
        csv_name = f"{stem}.csv"
        text = as_file_scene(text, csv_name)
        rows = valid_csv(rng)
        (d / csv_name).write_bytes(mutate_csv(rng, rows) if rng.random() < 0.85 else b"\n".join(rows) + b"\n")
        names.append(csv_name)
    elif kind == "original":
        pass
    elif kind == "stacked":
        for _ in range(rng.randrange(2, 5)):
            text = SCENE_MUTATIONS[rng.choice(list(SCENE_MUTATIONS))](rng, text)
    else:
        text = SCENE_MUTATIONS[kind](rng, text)
    path.write_bytes(text)
    return kind, src, path, names


SANITIZER_MARKERS = ("AddressSanitizer", "LeakSanitizer", "runtime error:", "UndefinedBehaviorSanitizer")


def check_mutant(cgcm, seed, i, scenes, workdir, timeout):
    kind, src, path, names = make_mutant(seed, i, scenes, workdir)
    for attempt in range(20):
        t0 = time.monotonic()
        try:
            p = subprocess.run([cgcm, "info", str(path)], capture_output=True, timeout=timeout,
                               stdin=subprocess.DEVNULL)
            break
        except subprocess.TimeoutExpired:
            return i, kind, src, path, "hang", f"no answer within {timeout} s", time.monotonic() - t0
        except OSError as e:
            # The binary cannot be started (being relinked in a shared build tree, or missing):
            # not a finding about this mutant; wait for it, then give up.
            if attempt == 19:
                return i, kind, src, path, "crash", f"cannot run {cgcm}: {e}", time.monotonic() - t0
            time.sleep(0.5)
    dt = time.monotonic() - t0
    out = p.stdout.decode(errors="replace")
    err = p.stderr.decode(errors="replace")
    if any(s in err for s in SANITIZER_MARKERS):
        return i, kind, src, path, "crash", f"sanitizer report (exit {p.returncode}):\n{err}", dt
    if p.returncode == 0:
        if not out.startswith("scene ") or "time step" not in out:
            return i, kind, src, path, "bad-accept", f"exit 0 without the report:\n{out}\n{err}", dt
        return i, kind, src, path, "accepted", "", dt
    if p.returncode == 2:
        if not err.strip():
            return i, kind, src, path, "bad-reject", "exit 2 with nothing on stderr", dt
        if not any(n in err for n in names):
            return i, kind, src, path, "bad-reject", f"exit 2, but stderr does not name {names[0]}:\n{err}", dt
        return i, kind, src, path, "rejected", "", dt
    what = f"signal {-p.returncode}" if p.returncode < 0 else f"exit status {p.returncode}"
    return i, kind, src, path, "crash", f"{what}:\n{err[-4000:]}", dt


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cgcm", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--seed", type=int, default=20190601)
    ap.add_argument("--count", type=int, default=2000)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--keep", help="directory for the failing mutants (default: none kept)")
    ap.add_argument("--only", help="comma-separated mutant numbers to run (reproduce a failure)")
    args = ap.parse_args()

    root = Path(args.source_dir)
    scenes = sorted(set(root.glob("reproduce/scenes/**/*.toml")) | set(root.glob("tests/**/*.toml")))
    if not scenes:
        sys.exit(f"fuzz: no scenes under {root}")
    ids = [int(x) for x in args.only.split(",")] if args.only else list(range(args.count))

    if args.keep and not args.only:
        shutil.rmtree(args.keep, ignore_errors=True)  # only this run's failures
    stats = collections.defaultdict(collections.Counter)
    failures = []
    t_start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="cgcm-fuzz-") as work:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            futures = [pool.submit(check_mutant, args.cgcm, args.seed, i, scenes, work, args.timeout) for i in ids]
            slowest = (0.0, None)
            for f in futures:
                i, kind, src, path, outcome, detail, dt = f.result()
                stats[kind][outcome] += 1
                slowest = max(slowest, (dt, i))
                if outcome not in ("accepted", "rejected"):
                    failures.append((i, kind, src, path, outcome, detail))
                    if args.keep:
                        keep = Path(args.keep) / path.parent.name
                        if keep.exists():
                            shutil.rmtree(keep)
                        shutil.copytree(path.parent, keep)
                shutil.rmtree(path.parent, ignore_errors=True)

    wall = time.monotonic() - t_start
    total = collections.Counter()
    print(f"scene fuzzer: seed {args.seed}, {len(ids)} mutants of {len(scenes)} scenes, "
          f"{wall:.1f} s ({args.jobs} jobs; slowest mutant {slowest[1]}: {slowest[0]:.2f} s)")
    print(f"{'kind':<18}{'tried':>7}{'accepted':>10}{'rejected':>10}{'failed':>8}")
    for kind in ["original"] + KINDS:
        c = stats[kind]
        n = sum(c.values())
        if n == 0:
            continue
        total.update(c)
        print(f"{kind:<18}{n:>7}{c['accepted']:>10}{c['rejected']:>10}{n - c['accepted'] - c['rejected']:>8}")
    n = sum(total.values())
    print(f"{'all':<18}{n:>7}{total['accepted']:>10}{total['rejected']:>10}{n - total['accepted'] - total['rejected']:>8}")
    if failures:
        print(f"\n{len(failures)} mutants broke the contract (accepted -> exit 0 with the report; "
              f"rejected -> exit 2 naming the file):")
        for i, kind, src, path, outcome, detail in failures[:25]:
            print(f"\n--- mutant {i} ({kind} of {src.relative_to(root)}): {outcome}; rerun with --only {i}"
                  + (f"; kept in {args.keep}/{path.parent.name}" if args.keep else ""))
            print(detail.rstrip()[-3000:])
        if len(failures) > 25:
            print(f"\n... and {len(failures) - 25} more:")
            for i, kind, src, path, outcome, detail in failures[25:]:
                last = [l for l in detail.splitlines() if l.strip()][-1:] or [""]
                print(f"  mutant {i} ({kind} of {src.relative_to(root)}): {outcome}: {last[0][:200]}")
        return 1
    # A fuzzer whose mutants all land on one side tests nothing of the other.
    if args.only is None and (total["accepted"] == 0 or total["rejected"] == 0):
        print("fuzz: every mutant had the same outcome; the mutations are not reaching the reader")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
