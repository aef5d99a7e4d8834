#!/usr/bin/python3
"""Lists the C++ function bodies longer than a limit, with their line counts.

A function is a brace block opened at namespace or class scope after a closing parenthesis
(optionally followed by qualifiers, a trailing return type or a constructor's initializer list).
Its size is counted from the line of its name to its closing brace, inclusive. Lambdas and local
classes count toward the function that holds them.
  scripts/function_sizes.py [--limit N] [PATH ...]     # default: src/ bench/ fuzz/, limit 80
"""
import argparse
import pathlib
import re
import sys


def strip_code(text):
    """Blanks comments, string and character literals, keeping newlines and length."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ")" + m.group(1) + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


SCOPE_OPENER = re.compile(r"\b(namespace|class|struct|union|enum)\b[^;{}()]*$")


def functions(path):
    code = strip_code(path.read_text())
    stack = []  # one entry per open brace: "scope" or ("func", name, start_line) or "block"
    results = []
    last_stop = 0  # index just after the last ';', '{' or '}' at this level
    for i, c in enumerate(code):
        if c == "{":
            head = code[last_stop:i]
            in_function = any(isinstance(s, tuple) for s in stack)
            if in_function:
                stack.append("block")
            elif SCOPE_OPENER.search(head.strip()) or head.strip().endswith("extern \"C\""):
                stack.append("scope")
            elif re.search(r"\)\s*[\w\s:,<>()&*\->\[\]{}]*$", head) and "(" in head and not re.search(r"=\s*$", head.strip()):
                m = re.search(r"([~\w:]+(?:operator\S*)?)\s*\(", head)
                name = m.group(1) if m else "?"
                first = len(head) - len(head.lstrip())
                start_line = code.count("\n", 0, last_stop + first) + 1
                stack.append(("func", name, start_line))
            else:
                stack.append("block")
            last_stop = i + 1
        elif c == "}":
            top = stack.pop() if stack else "block"
            if isinstance(top, tuple):
                end_line = code.count("\n", 0, i) + 1
                results.append((top[1], top[2], end_line - top[2] + 1))
            last_stop = i + 1
        elif c == ";":
            last_stop = i + 1
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("paths", nargs="*", default=["src", "bench", "fuzz"])
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    files = []
    for p in args.paths:
        p = pathlib.Path(p) if pathlib.Path(p).is_absolute() else root / p
        files += sorted(p.rglob("*.cc")) + sorted(p.rglob("*.h")) if p.is_dir() else [p]
    rows = []
    for f in files:
        for name, line, size in functions(f):
            if size > args.limit:
                rows.append((size, f"{f.relative_to(root)}:{line}", name))
    rows.sort(key=lambda r: (-r[0], r[1]))
    for size, where, name in rows:
        print(f"{size:5d}  {where}  {name}")
    print(f"{len(rows)} functions over {args.limit} lines", file=sys.stderr)


if __name__ == "__main__":
    main()
