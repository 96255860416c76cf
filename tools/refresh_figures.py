#!/usr/bin/env python3
"""Carry regenerated figures into the prose that quotes them (docs/figures.json).

After a regeneration, `cargo test --release --test engine docs::every_quoted_figure` fails
with one line per registered passage whose document no longer says what its sources give:

    DOC does not say (from its sources): PASSAGE

This script reads those lines (from a file or standard input), finds the registry entry each
belongs to, finds the passage's old wording in DOC (the entry's template with its figures as
wildcards, any white space matching any white space, so wrapped lines are found) and puts
the new figures in place, leaving the wrapping and everything else as it was. A passage whose
old wording is not found exactly once is listed and left alone, for a human.

The figures change; the words around them do not. Whether the sentence still says something
true with its new figures is for whoever runs this to read (the list it prints is the list
of passages to re-read).

Usage: cargo test --release --test engine docs::every_quoted_figure 2>&1 | python3 tools/refresh_figures.py [--dry-run]
"""
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINE = re.compile(r"^(\S+) does not say \(from its sources\): (.*)$")
NUMBER = r"[−\-+±~≈]?\d(?:[\d.,]*\d)?(?:[eE×][−\-+]?\d+)?"


def fold(text):
    return " ".join(text.split())


def pattern(template, shapes, anchored):
    """The template as a regex: literal text with any white space as `\\s+`, each `{}` a
    group of the shape of its new value (a number, or any short text)."""
    parts = template.split("{}")
    out = ["^" if anchored else ""]
    for i, part in enumerate(parts):
        words = part.split()
        lit = r"\s+".join(re.escape(w) for w in words)
        if part[:1].isspace() and i > 0:
            lit = r"\s+" + lit if lit else r"\s+"
        if part[-1:].isspace() and i < len(parts) - 1 and words:
            lit = lit + r"\s+"
        out.append(lit)
        if i < len(parts) - 1:
            out.append("(" + (NUMBER if shapes[i] else r"[^\n]{1,80}?") + ")")
    if anchored:
        out.append("$")
    return "".join(out)


def values_of(template, passage):
    """The figures of a rendered passage, by its template (None if it is not one of it)."""
    loose = pattern(template, [False] * template.count("{}"), True)
    m = re.match(loose, passage)
    return list(m.groups()) if m else None


def main():
    dry = "--dry-run" in sys.argv
    args = [a for a in sys.argv[1:] if a != "--dry-run"]
    text = open(args[0]).read() if args else sys.stdin.read()
    with open(os.path.join(ROOT, "docs/figures.json")) as f:
        entries = json.load(f)
    docs, done, left = {}, 0, []
    for line in text.splitlines():
        m = LINE.match(line.strip())
        if not m:
            continue
        doc, passage = m.group(1), m.group(2)
        hit = None
        for e in entries:
            if e["doc"] == doc:
                vals = values_of(fold(e["text"]), passage)
                if vals is not None:
                    hit = (e, vals)
                    break
        if hit is None:
            left.append(f"{doc}: no entry renders {passage!r}")
            continue
        entry, new = hit
        if doc not in docs:
            with open(os.path.join(ROOT, doc)) as f:
                docs[doc] = f.read()
        shapes = [re.fullmatch(NUMBER, v) is not None for v in new]
        rx = re.compile(pattern(entry["text"], shapes, False))
        found = list(rx.finditer(docs[doc]))
        if len(found) != 1:
            left.append(f"{doc}: the old wording of {passage!r} found {len(found)} times")
            continue
        old = found[0]
        body = docs[doc]
        for k in reversed(range(len(new))):
            body = body[: old.start(k + 1)] + new[k] + body[old.end(k + 1) :]
        docs[doc] = body
        print(f"{doc}: {fold(old.group(0))}\n    -> {passage}")
        done += 1
    if not dry:
        for doc, body in docs.items():
            with open(os.path.join(ROOT, doc), "w") as f:
                f.write(body)
    for l in left:
        print("LEFT " + l)
    print(f"{done} passages refreshed, {len(left)} left for a human" + (" (dry run)" if dry else ""))
    return 1 if left else 0


if __name__ == "__main__":
    sys.exit(main())
