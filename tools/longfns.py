#!/usr/bin/env python3
"""Lists the functions in src/ longer than a limit (default 150 lines, signature to closing
brace) and exits 1 if there is one: the long-function lint of `.ci/lint`.

A function is found by its `fn NAME` line; its end is the brace that closes the first `{`
after it, counted over the code with strings, chars and comments blanked out by modcycles.py's
blanker, so braces in text do not count.
"""
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from modcycles import strip_comments_and_strings as blank  # noqa: E402  (the one Rust blanker)

LIMIT = int(sys.argv[1]) if len(sys.argv) > 1 else 150
FN = re.compile(r"^\s*(pub(\([^)]*\))?\s+)?(const\s+)?(async\s+)?(unsafe\s+)?fn\s+(\w+)")


def long_functions(path: Path):
    code = blank(path.read_text(encoding="utf-8"))
    lines = code.split("\n")
    offsets = [0]
    for line in lines:
        offsets.append(offsets[-1] + len(line) + 1)
    for number, line in enumerate(lines):
        m = FN.match(line)
        if not m:
            continue
        start = offsets[number] + m.end()
        # The body opens at the first `{` after the signature (a `;` first: no body).
        depth, pos, body = 0, start, None
        while pos < len(code):
            ch = code[pos]
            if ch == ";" and body is None and depth == 0:
                break
            if ch == "{":
                depth += 1
                body = body if body is not None else pos
            elif ch == "}":
                depth -= 1
                if depth == 0 and body is not None:
                    break
            pos += 1
        if body is None:
            continue
        end_line = code.count("\n", 0, pos)
        length = end_line - number + 1
        if length > LIMIT:
            yield m.group(6), number + 1, length


def main() -> int:
    root = Path(__file__).resolve().parent.parent / "src"
    found = []
    for path in sorted(root.rglob("*.rs")):
        for name, line, length in long_functions(path):
            found.append(f"{path.relative_to(root.parent)}:{line}: fn {name} has {length} lines")
    for f in found:
        print(f)
    if found:
        print(f"{len(found)} function(s) over {LIMIT} lines: split them (one figure, claim or step each)")
        return 1
    print(f"no function in src/ over {LIMIT} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
