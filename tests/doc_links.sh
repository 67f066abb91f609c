#!/usr/bin/env bash
# Every internal link of the project's Markdown (README.md, ARCHITECTURE.md, docs/, scale/, …)
# points at a file that exists and, for `page.md#anchor`, at a heading of that page (GitHub's
# anchors: lower case, punctuation dropped, spaces as hyphens). Links to http(s)/mailto are not
# followed. Also checks that every page in docs/ is linked from the README. Exits 1 naming
# each broken link as FILE:LINE: TARGET.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 - <<'EOF'
import os, re, subprocess, sys

files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "*.md"],
                       capture_output=True, text=True, check=True).stdout.split()
files = [f for f in files if os.path.isfile(f) and "node_modules" not in f]

LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
CODE = re.compile(r"`[^`]*`")


def slug(heading):
    """GitHub's anchor for a heading."""
    h = CODE.sub(lambda m: m.group(0)[1:-1], heading.strip()).lower()
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def lines_outside_code(path):
    fenced = False
    with open(path, encoding="utf-8") as f:
        for no, line in enumerate(f, 1):
            if FENCE.match(line):
                fenced = not fenced
                continue
            if not fenced:
                yield no, line


anchors = {}


def anchors_of(path):
    if path not in anchors:
        seen = {}
        out = set()
        for _, line in lines_outside_code(path):
            m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                s = slug(m.group(1))
                n = seen.get(s, 0)
                seen[s] = n + 1
                out.add(s if n == 0 else f"{s}-{n}")
        anchors[path] = out
    return anchors[path]


bad = []
checked = 0
for f in files:
    for no, line in lines_outside_code(f):
        for target in LINK.findall(CODE.sub("", line)):
            if re.match(r"^[a-z]+:", target):
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
            if not os.path.exists(dest):
                bad.append(f"{f}:{no}: {target} (no such file {dest})")
            elif anchor and dest.endswith(".md") and anchor not in anchors_of(dest):
                bad.append(f"{f}:{no}: {target} (no heading #{anchor} in {dest})")

readme = open("README.md", encoding="utf-8").read()
for page in sorted(os.listdir("docs")):
    if page.endswith(".md") and f"(docs/{page})" not in readme:
        bad.append(f"README.md: docs/{page} is not linked from the README")

for b in bad:
    print(b, file=sys.stderr)
if bad:
    sys.exit(f"doc_links: {len(bad)} broken of {checked} links")
print(f"doc_links: {checked} internal links in {len(files)} Markdown files, all valid")
EOF
