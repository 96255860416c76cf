#!/usr/bin/env python3
"""Import cycles between the file modules of src/ (stdlib only).

Every `crate::…`, `super::…` and `self::…` path in the code (in `use` declarations, with their
`{…}` groups expanded, and inline in expressions and types), and a `use child::…` of a file's own
child module, is resolved to the file module it names (the longest prefix that is a file:
`src/a/b.rs` or `src/a/b/mod.rs`). Paths inside inline modules (`mod tests { use super::*; }`)
are resolved from that inline module, so a file's own tests are no edge. The strongly connected
components of the resulting graph (Tarjan) with more than one file are the cycles.

Usage: python3 tools/modcycles.py [SRC_DIR]   (default: src next to this script's parent)
Prints one line per cycle and exits 1 if there is any; prints "no cycles" and exits 0 otherwise.
"""

import os
import re
import sys


def strip_comments_and_strings(text):
    """The code with comments, string and char literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == "r" and re.match(r'r#*"', text[i:i + 10]) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'r(#*)"', text[i:])
            end = '"' + m.group(1)
            j = text.find(end, i + len(m.group(0)))
            j = n if j < 0 else j + len(end)
            out.append(' ""' + "\n" * text.count("\n", i, j))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j + 1
        elif c == "'":
            # A char literal ('a', '\n', '\u{..}') or a lifetime ('a).
            m = re.match(r"'(\\.[^']*|[^\\'])'", text[i:])
            if m:
                out.append("' '")
                i += len(m.group(0))
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def expand_use_tree(tree, with_alias=False):
    """`a::{b, c::{d, e as f}}` → ['a::b', 'a::c::d', 'a::c::e'] (globs end the path); with
    `with_alias`, (path, name it is known by) pairs."""
    tree = re.sub(r"\s+", " ", tree).strip()
    i = tree.find("{")
    if i < 0:
        m = re.match(r"(.*?)\s+as\s+([A-Za-z_][A-Za-z0-9_]*)$", tree)
        path, alias = (m.group(1), m.group(2)) if m else (tree, None)
        path = path.replace(" ", "")
        glob = path.endswith("*")
        path = path.rstrip("*").rstrip(":")
        if alias is None:
            alias = "*" if glob else path.split("::")[-1]
        return [(path, alias)] if with_alias else [path]
    prefix = tree[:i]
    # The matching brace of the group.
    depth, j = 0, i
    while j < len(tree):
        if tree[j] == "{":
            depth += 1
        elif tree[j] == "}":
            depth -= 1
            if depth == 0:
                break
        j += 1
    inner = tree[i + 1:j]
    prefix = prefix.replace(" ", "")
    parts, depth, start = [], 0, 0
    for k, ch in enumerate(inner):
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(inner[start:k])
            start = k + 1
    parts.append(inner[start:])
    out = []
    for p in parts:
        if not p:
            continue
        p = p.strip()
        if p == "self" or p.startswith("self "):
            alias = p.split()[-1] if " as " in p else prefix.rstrip(": ").split("::")[-1]
            path = prefix.replace(" ", "").rstrip(":")
            out.append((path, alias) if with_alias else path)
            continue
        out.extend(expand_use_tree(prefix + p, with_alias))
    return out


class Crate:
    def __init__(self, src):
        self.src = src
        self.files = {}  # module path tuple → file
        self._text, self._reexports = {}, {}
        for root, _, names in os.walk(src):
            for name in names:
                if not name.endswith(".rs"):
                    continue
                full = os.path.join(root, name)
                rel = os.path.relpath(full, src)[:-3].split(os.sep)
                if rel in (["lib"], ["main"]):
                    mod = ()
                    if rel == ["main"]:
                        continue  # the binary is its own crate; it uses `railwear::…`
                elif rel[-1] == "mod":
                    mod = tuple(rel[:-1])
                else:
                    mod = tuple(rel)
                self.files[mod] = full
    def file_of(self, path):
        """The file module holding the item at absolute `path` (longest file prefix)."""
        for k in range(len(path), -1, -1):
            if tuple(path[:k]) in self.files:
                return tuple(path[:k])
        return ()

    def text(self, mod):
        if mod not in self._text:
            raw = open(self.files[mod], encoding="utf-8").read()
            self._text[mod] = strip_comments_and_strings(raw)
        return self._text[mod]

    def reexports(self, mod):
        """Names a file module re-exports at its top level (`pub use a::b::C;`, `pub use
        a::b as D;`): name → absolute path of what it names."""
        if mod in self._reexports:
            return self._reexports[mod]
        self._reexports[mod] = {}
        table = {}
        for m in re.finditer(r"(?m)^pub(?:\([^)]*\))?\s+use\s+([^;]+);", self.text(mod)):
            for p, alias in expand_use_tree(m.group(1), with_alias=True):
                path = self.absolute(list(mod), p.split("::"))
                if path is not None and alias and alias != "*":
                    table[alias] = path
        self._reexports[mod] = table
        return table

    def resolve(self, path, depth=0):
        """The file defining the item at absolute `path`, through re-exports."""
        k = self.file_of(path)
        rest = path[len(k):]
        if rest and depth < 20:
            target = self.reexports(k).get(rest[0])
            if target is not None and target != list(path[: len(k) + 1]):
                return self.resolve(target + list(rest[1:]), depth + 1)
        return k

    def edges(self, mod):
        text = self.text(mod)
        found = set()
        # Module path at each offset: inline `mod name {` blocks nest the path.
        scopes = []  # (brace depth at open, name)
        depth = 0
        tokens = re.finditer(
            r"\bmod\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{|[{}]|\buse\s+([^;]+);|"
            r"(?<![:\w])((?:[a-z_][a-z0-9_]*)(?:\s*::\s*[A-Za-z_][A-Za-z0-9_]*)+)",
            text,
        )
        for m in tokens:
            here = list(mod) + [name for _, name in scopes]
            if m.group(1):
                depth += 1
                scopes.append((depth, m.group(1)))
            elif m.group(0) == "{":
                depth += 1
            elif m.group(0) == "}":
                if scopes and scopes[-1][0] == depth:
                    scopes.pop()
                depth -= 1
            elif m.group(2) is not None:
                before = text[max(0, m.start() - 20):m.start()]
                public = re.search(r"\bpub(\([^)]*\))?\s*$", before) is not None
                for p in expand_use_tree(m.group(2)):
                    self.add(found, here, mod, p.split("::"), facade=public)
                # A use declaration's own braces are not blocks.
            elif m.group(3):
                # crate::…, super::…, self::… or a child module's name (others are external).
                self.add(found, here, mod, re.sub(r"\s+", "", m.group(3)).split("::"))
        found.discard(mod)
        return found

    def add(self, found, here, mod, segs, facade=False):
        path = self.absolute(here, segs)
        if path is None:
            return
        target = self.resolve(path)
        if facade and target[: len(mod)] == mod:
            # A parent re-exporting its own descendant: the module tree's facade, no
            # dependency of the parent's code (like its `mod` declaration).
            return
        found.add(target)

    def absolute(self, here, segs):
        """The absolute module path of `segs` written in module `here` (None: external)."""
        segs = [s for s in segs if s]
        if not segs:
            return None
        if segs[0] == "crate":
            path = segs[1:]
        elif segs[0] in ("super", "self"):
            path = list(here)
            while segs and segs[0] in ("super", "self"):
                if segs[0] == "super":
                    path = path[:-1]
                segs = segs[1:]
            path += segs
        elif tuple(list(here) + [segs[0]]) in self.files or any(
            k[: len(here) + 1] == tuple(list(here) + [segs[0]]) for k in self.files
        ):
            path = list(here) + segs  # a child module of this one
        else:
            return None  # an external crate or a prelude name
        return path


def tarjan(graph):
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(comp)

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "src")
    crate = Crate(os.path.normpath(src))
    graph = {m: crate.edges(m) for m in crate.files}
    name = lambda m: os.path.relpath(crate.files[m], crate.src)
    cycles = [sorted(c) for c in tarjan(graph) if len(c) > 1]
    for c in sorted(cycles):
        members = set(c)
        print("cycle: " + " ↔ ".join(name(m) for m in c))
        for m in c:
            for w in sorted(graph[m] & members):
                print(f"    {name(m)} → {name(w)}")
    if cycles:
        return 1
    edges = sum(len(v) for v in graph.values())
    print(f"no cycles ({len(graph)} file modules, {edges} imports between them)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
