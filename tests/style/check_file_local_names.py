#!/usr/bin/env python3
"""No two test files of one test program define the same name at namespace scope.

The test files of one program are compiled a few to a file (unity batches, docs/build.md), so a
name that a test file defines for itself (a constant or helper in its anonymous namespace, a
`static` function, a class, a test) is seen by the test files after it in its batch: the same
name twice fails to compile, and an overload of another signature can quietly take the other
file's calls. Shared constants belong in tests/support/ (test_constants.hpp); a helper of one
file gets a name that says what it does.

Reads the files as text: comments and strings are blanked (check_function_length.py), then every
statement at namespace scope is read for the name it defines. Prints each name defined in more
than one file as FILE:LINE: 'NAME' is also defined in FILE:LINE, and exits 1 if there is any.
    check_file_local_names.py [--stamp FILE] [--internal-only] FILE...
The files given are one program's; with --stamp, FILE is touched when none clash (the build's
check runs again only when a test file changes). With --internal-only (a library's files in
src/, whose names in a named namespace are shared by design) only the names a file defines in
an anonymous namespace or as `static` count, and the macros.
"""
import pathlib
import re
import sys

sys.dont_write_bytecode = True  # it runs in the build: nothing written into the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_function_length import blank_literals  # noqa: E402

TOKEN = re.compile(r"[A-Za-z_]\w*|::|->|\d[\w.']*|\S")
GTEST_MACROS = {"TEST", "TEST_F", "TEST_P", "TYPED_TEST", "TYPED_TEST_P"}
INSTANTIATE = {"INSTANTIATE_TEST_SUITE_P", "INSTANTIATE_TYPED_TEST_SUITE_P", "TYPED_TEST_SUITE"}
SKIPPED_STATEMENTS = {"using", "static_assert", "extern", "friend", "namespace"}


def macros_and_code(text):
    """(the names #defined and not #undef'd again, with their lines; the text with the
    preprocessor lines blanked)."""
    defined, lines, out = {}, text.split("\n"), []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.lstrip().startswith("#"):
            directive = line
            while line.endswith("\\") and i + 1 < len(lines):
                out.append("")
                i += 1
                line = lines[i]
                directive += line
            m = re.match(r"\s*#\s*(define|undef)\s+(\w+)", directive)
            if m and m.group(1) == "define":
                defined[m.group(2)] = i + 1
            elif m:
                defined.pop(m.group(2), None)
            out.append("")
        else:
            out.append(line)
        i += 1
    return defined, "\n".join(out)


def tokens_with_lines(code):
    """Every token of the code with its line number."""
    result = []
    for number, line in enumerate(code.split("\n"), start=1):
        result.extend((m.group(0), number) for m in TOKEN.finditer(line))
    return result


def without_template_headers_and_attributes(words):
    """The statement's tokens without `template <...>` and `[[...]]`."""
    out, i = [], 0
    while i < len(words):
        if words[i] == "template" and i + 1 < len(words) and words[i + 1] == "<":
            depth, i = 0, i + 1
            while i < len(words):
                depth += {"<": 1, ">": -1}.get(words[i], 0)
                i += 1
                if depth == 0:
                    break
        elif words[i] == "[" and i + 1 < len(words) and words[i + 1] == "[":
            j = i
            while j + 1 < len(words) and not (words[j] == "]" and words[j + 1] == "]"):
                j += 1
            i = j + 2
        else:
            out.append(words[i])
            i += 1
    return out


def name_before(words, index):
    """The (possibly qualified) name that ends just before words[index]."""
    j = index - 1
    if j >= 1 and words[j - 1] == "operator":
        return "operator" + words[j]
    parts = []
    while j >= 0 and re.match(r"[A-Za-z_]\w*$", words[j]):
        parts.insert(0, words[j])
        if j >= 1 and words[j - 1] == "::":
            j -= 2
        else:
            break
    return "::".join(parts) if parts else None


def first_at_depth_zero(words, wanted):
    """The index of the first token in `wanted` outside brackets and template arguments."""
    depth = 0
    for i, word in enumerate(words):
        if word in wanted and depth == 0:
            return i
        if word in "([<":
            depth += 1
        elif word in ")]>" and depth > 0:
            depth -= 1
    return None


def defined_names(words, opens_body):
    """The names a namespace-scope statement defines; none for a declaration, a using-directive
    or an alias (repeating those is allowed, or fails with the compiler's own clear message)."""
    words = without_template_headers_and_attributes(words)
    if len(words) > 1 and words[0] == "using" and words[1] != "namespace" and "=" not in words:
        return using_declarations(words[1:]) if not opens_body else []
    if not words or words[0] in SKIPPED_STATEMENTS or words[0] == "typedef":
        return []
    if words[0] in GTEST_MACROS and len(words) >= 5:
        return [f"{words[2]}_{words[4]}_Test ({words[0]}({words[2]}, {words[4]}))"]
    if words[0] in INSTANTIATE and len(words) >= 3:
        return [f"{words[0]}({', '.join(w for w in words[2:5] if w != ',')})"]
    if re.match(r"[A-Z][A-Z0-9_]+$", words[0]) and len(words) > 1 and words[1] == "(":
        return []  # another macro's call
    if words[0] in ("struct", "class", "union", "enum"):
        rest = words[2:] if len(words) > 1 and words[1] in ("class", "struct") else words[1:]
        return [rest[0]] if opens_body and rest else []
    end = first_at_depth_zero(words, {"=", "(", "[", "{"})
    if end is None:
        return [name_before(words, len(words))] if not opens_body else []
    if words[end] == "(" and not opens_body:
        return []  # a function's declaration (or a variable built by parentheses)
    if words[end] == "=" and not opens_body:
        return declarators(words)
    return [name_before(words, end)]


def using_declarations(words):
    """`using a::b, c::d;` as [("b", "a::b"), ("d", "c::d")]: the same entity brought in by two
    files is no clash, a name one file defines and another brings in is."""
    result = []
    for part in " ".join(words).split(","):
        target = part.replace(" ", "").removeprefix("::").removeprefix("gyropanel::")
        result.append((target.split("::")[-1], target))
    return result


def declarators(words):
    """The names of `T a = 1, b = 2;`: each one before its `=`."""
    names, start = [], 0
    while start < len(words):
        comma = first_at_depth_zero(words[start:], {","})
        part = words[start:] if comma is None else words[start:start + comma]
        equals = first_at_depth_zero(part, {"=", "[", "{"})
        names.append(name_before(part, len(part) if equals is None else equals))
        start = len(words) if comma is None else start + comma + 1
    return names


def namespace_scope_names(code, internal_only=False):
    """[(name, what a using-declaration names or None, line)] of what the code defines or
    brings in at namespace scope; with internal_only, only what it defines for itself (in an
    anonymous namespace, or `static`)."""
    names, words, first_line = [], [], None
    scopes = []  # "namespace", "anonymous" or "body"; bodies are skipped
    for word, line in tokens_with_lines(code):
        if scopes and scopes[-1] == "body":
            if word == "{":
                scopes.append("body")
            elif word == "}":
                scopes.pop()
            continue
        if word == "}":
            if scopes:
                scopes.pop()
            words = []
        elif word in (";", "{"):
            opens = word == "{"
            if opens and words and words[0] in ("namespace", "extern"):
                scopes.append("anonymous" if words == ["namespace"] else "namespace " + "".join(words[1:]))
            else:
                internal = "anonymous" in scopes or (words and words[0] == "static")
                # In a library, the same name in two named namespaces is two names (one hides the
                # other); in the tests' batches every file's names are compared.
                where = "".join(s[10:] + "::" for s in scopes if s.startswith("namespace ") and internal_only)
                for name in defined_names(words, opens):
                    name, target = name if isinstance(name, tuple) else (name, None)
                    if name and (internal or not internal_only) and not (internal_only and target):
                        names.append((where + name, target, first_line))
                if opens:
                    scopes.append("body")
            words = []
        else:
            if not words:
                first_line = line
            words.append(word)
    return names


def clashes(paths, internal_only=False):
    """Lines 'FILE:LINE: NAME is also defined in FILE:LINE' for each name defined in two files."""
    first_seen, messages = {}, []
    for path in sorted(paths):
        macros, code = macros_and_code(blank_literals(pathlib.Path(path).read_text()))
        found = [(f"macro {name}", None, line) for name, line in macros.items()]
        found += namespace_scope_names(code, internal_only)
        for name, (target, line) in {n: (t, l) for n, t, l in reversed(found)}.items():
            other, other_target, other_line = first_seen.get(name, (path, None, 0))
            if other != path and (target is None or target != other_target):
                messages.append(f"{path}:{line}: '{name}' is also defined in {other}:{other_line}")
            first_seen.setdefault(name, (path, target, line))
    return messages


LIBRARY_ADVICE = ("name(s) defined for itself by two source files of one library; they are compiled "
                  "together (docs/build.md, 'Unity batches'): share one (in the layer's header), or "
                  "give a file's own helper or constant a name that says what it is")
TEST_ADVICE = ("name(s) defined by two test files of one program; they are compiled together "
               "(docs/build.md, 'Unity batches'): move a shared constant to "
               "tests/support/test_constants.hpp, or give a file's own helper a name that says what "
               "it does")


def main(argv):
    stamp, internal_only = None, False
    while argv and argv[0] in ("--stamp", "--internal-only"):
        if argv[0] == "--stamp" and len(argv) >= 2:
            stamp, argv = argv[1], argv[2:]
        else:
            internal_only, argv = True, argv[1:]
    messages = clashes(argv, internal_only)
    for message in messages:
        print(message)
    if messages:
        print(f"{len(messages)} {LIBRARY_ADVICE if internal_only else TEST_ADVICE}", file=sys.stderr)
        return 1
    if stamp:
        pathlib.Path(stamp).touch()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
