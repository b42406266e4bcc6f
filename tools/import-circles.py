#!/usr/bin/env python3
"""Import circles between the files of a crate: `tools/import-circles.py DIR...`.

DIR is a crate's source root (the folder of its lib.rs or of the root crate's src/).
A file imports another when it names it by path (`crate::a::b`, `super::b`, or a
module inside `use crate::{...}` / `use super::{...}`), when it names an item of its
parent (`super::GaitlabApp`: the parent's file), and when a parent names a child of its
own by the child's name (`panels::UiSettings` in the folder's mod.rs); so a parent and a
child that name each other are a circle. The test modules at the end of a
file (`#[cfg(test)]`) and the tests/ and benches/ folders are left out, and so are the
folders of other crates nested in DIR (a Cargo.toml of their own). Prints each circle
(a strongly connected set of two or more files) and exits 1 when there is one between
siblings (with --strict, also when one runs through a parent and its children).
"""
import os
import re
import sys


def modules(root):
    found = {}
    for dirpath, dirnames, filenames in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        if rel != "." and os.path.exists(os.path.join(dirpath, "Cargo.toml")):
            dirnames[:] = []
            continue
        dirnames[:] = [d for d in dirnames if d not in ("tests", "benches")]
        for f in filenames:
            if f.endswith(".rs"):
                path = os.path.join(dirpath, f)
                name = os.path.relpath(path, root)[:-3].replace(os.sep, "::")
                name = re.sub(r"(^|::)(mod|lib|main)$", "", name)
                text = open(path, encoding="utf-8").read()
                cut = text.find("#[cfg(test)]")
                found[name] = re.sub(r"//.*", "", text if cut < 0 else text[:cut])
    return found


def edges(mods, parents):
    out = {m: set() for m in mods}
    ident = r"[A-Za-z_][A-Za-z0-9_]*"
    for m, text in mods.items():
        parent = "::".join(m.split("::")[:-1])
        # a visibility (`pub(in crate::app)`) says who may see an item, not what is used
        text = re.sub(r"\bpub\(in [^)]*\)", "pub", text)

        def add(path, base):
            parts = path.split("::")
            for k in range(len(parts), 0, -1):
                c = "::".join(([base] if base else []) + parts[:k])
                if c in mods and c != m and c != "":
                    out[m].add(c)
                    return
            # an item of `base` itself (a type, a function, a constant): its file
            if parents and base in mods and base != m and base != "":
                out[m].add(base)

        for p in re.findall(r"\bcrate::(" + ident + r"(?:::" + ident + r")*)", text):
            add(p, "")
        for p in re.findall(r"\bsuper::(" + ident + r"(?:::" + ident + r")*)", text):
            add(p, parent)
        for group in re.findall(r"\bcrate::\{([^}]*)\}", text):
            for p in re.findall(r"\b(" + ident + r")\b", group):
                add(p, "")
        for group in re.findall(r"\bsuper::\{([^}]*)\}", text):
            for p in re.findall(r"\b(" + ident + r")\b", group):
                add(p, parent)
        # a child named by its own name (`child::Item`), not as a path's later part
        names = re.findall(r"(?<![:\w])([a-z_][a-z0-9_]*)::", text) if parents else []
        for name in set(names):
            child = f"{m}::{name}" if m else name
            if child in mods and child != m:
                out[m].add(child)
    return out


def circles(graph):
    index, low, stack, on, found = {}, {}, [], set(), []
    counter = [0]
    sys.setrecursionlimit(10000)

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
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
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in graph:
        if v and v not in index:
            visit(v)
    return found


# --strict: a parent and a child that name each other fail too (they are reported
# either way; the app's rooms, issue 35, untangle them)
strict = "--strict" in sys.argv[1:]
status = 0
for root in [a for a in sys.argv[1:] if a != "--strict"]:
    mods = modules(root)
    found = circles(edges(mods, parents=False))
    for c in found:
        print(f"{root}: circle: {' <-> '.join(c)}")
        status = 1
    nested = [c for c in circles(edges(mods, parents=True)) if c not in found]
    for c in nested:
        print(f"{root}: circle through a parent and its children: {' <-> '.join(c)}")
        if strict:
            status = 1
    if not found and not nested:
        print(f"{root}: no import circle between its {len(mods)} files")
    elif not found:
        print(f"{root}: no circle between sibling files; {len(nested)} through a parent")
sys.exit(status)
