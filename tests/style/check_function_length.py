#!/usr/bin/env python3
"""No function in src/, include/ or bench/ is longer than 80 lines (docs/architecture.md).

Reads the C++ sources as text: strings, characters and comments are blanked, then every brace
that opens at namespace or class level after a parameter list is a function body, and its
length is the lines from its opening line to its closing one. Prints each one over the limit
as FILE:LINE: NAME is N lines, and exits 1 if there is any.
    check_function_length.py SOURCE_DIR [--limit N]
"""
import pathlib
import re
import sys

LIMIT = 80
FOLDERS = ("src", "include", "bench")


def blank_literals(text):
    """Comments, strings and character literals replaced by spaces (line breaks kept)."""
    out, i, n = [], 0, len(text)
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
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == '_')):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # a digit separator: 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(path, limit):
    text = blank_literals(path.read_text(encoding="utf-8", errors="replace"))
    text = re.sub(r"^\s*#.*$", "", text, flags=re.M)  # preprocessor lines
    stack = []  # for each open brace: is it a function body (or inside one)?
    last_stop = 0
    for m in re.finditer(r"[{};]", text):
        ch, pos = m.group(), m.start()
        if ch == "{":
            inside = any(kind != "scope" for kind, _, _ in stack)
            head = text[last_stop:pos].strip()
            is_function = (not inside and "(" in head and not head.endswith("=")
                           and not re.match(r"^(namespace|class|struct|union|enum|extern)\b", head)
                           and not re.search(r"\b(class|struct|union|enum)\s+\w+[^()]*$", head))
            kind = "inner" if inside else ("function" if is_function else "scope")
            name = ""
            if kind == "function":
                names = re.findall(r"([~\w:]+|operator\s*\S+)\s*\(", head)
                name = names[0] if names else head[:40]
            stack.append((kind, pos, name))
            last_stop = pos + 1
        elif ch == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    first = text.count("\n", 0, start) + 1
                    last = text.count("\n", 0, pos) + 1
                    if last - first + 1 > limit:
                        yield first, name, last - first + 1
            last_stop = pos + 1
        else:
            if not any(kind != "scope" for kind, _, _ in stack):
                last_stop = pos + 1


def main(argv):
    root = pathlib.Path(argv[1])
    limit = int(argv[argv.index("--limit") + 1]) if "--limit" in argv else LIMIT
    found = 0
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h"):
                continue
            for line, name, length in long_functions(path, limit):
                print(f"{path.relative_to(root)}:{line}: {name} is {length} lines (at most {limit})")
                found += 1
    if found:
        print(f"{found} function(s) over {limit} lines")
        return 1
    print(f"no function over {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
