#!/usr/bin/env python3
"""Broken links and missing images of the user guide and the README:
`tools/check-book.py [ROOT]` (default: the repository).

Every relative link and image of docs/src/**/*.md and README.md must name a file that
exists, and a `#fragment` must name a heading of that file (GitHub's and mdBook's
anchor rule: lower case, spaces to hyphens, punctuation dropped). Every chapter of
docs/src must be listed in SUMMARY.md, and every file SUMMARY.md lists must exist.
External links (http:, https:, mailto:) are not checked. Prints each problem and
exits 1 when there is one.
"""
import os
import re
import sys

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^(```|~~~)")


def anchor(heading):
    text = re.sub(r"`", "", heading.strip()).lower()
    text = re.sub(r"[^\w\- ]", "", text, flags=re.UNICODE)
    return text.replace(" ", "-")


def prose(path):
    """The file's lines outside code fences."""
    out, fenced = [], False
    for line in open(path, encoding="utf-8"):
        if FENCE.match(line.strip()):
            fenced = not fenced
            continue
        if not fenced:
            out.append(line)
    return out


def anchors(path):
    found = set()
    for line in prose(path):
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            found.add(anchor(m.group(2)))
    return found


def check(root):
    problems = []
    src = os.path.join(root, "docs", "src")
    files = [os.path.join(root, "README.md")]
    for dirpath, _, names in os.walk(src):
        files += [os.path.join(dirpath, n) for n in names if n.endswith(".md")]
    for path in sorted(files):
        for lineno, line in enumerate(prose(path), 1):
            # inline code is not a link
            for target in LINK.findall(re.sub(r"`[^`]*`", "", line)):
                if re.match(r"^(https?:|mailto:)", target):
                    continue
                name, _, frag = target.partition("#")
                dest = path if not name else os.path.normpath(
                    os.path.join(os.path.dirname(path), name))
                rel = os.path.relpath(path, root)
                if not os.path.exists(dest):
                    problems.append(f"{rel}: {target}: no such file")
                elif frag and dest.endswith(".md") and frag not in anchors(dest):
                    problems.append(f"{rel}: {target}: no heading #{frag}")
    summary = os.path.join(src, "SUMMARY.md")
    listed = set()
    for target in LINK.findall("".join(prose(summary))):
        listed.add(os.path.normpath(os.path.join(src, target.partition("#")[0])))
    for path in files:
        if path.startswith(src) and path != summary and os.path.normpath(path) not in listed:
            problems.append(f"{os.path.relpath(path, root)}: not listed in SUMMARY.md")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    print("the guide and the README: every link and image found")


if __name__ == "__main__":
    main()
