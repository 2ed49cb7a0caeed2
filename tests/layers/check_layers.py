#!/usr/bin/env python3
"""Checks that every include line in src/ and include/ names its layer and follows the arrows
of docs/architecture.md, and that each outside library stays in the files that use it.

Usage: check_layers.py SOURCE_DIR. Prints one line per violation (FILE:LINE: ...) and exits 1
when there is any.
"""
import pathlib
import re
import sys

# Which layers each layer may include (its own is always allowed).
ALLOWED = {
    "model": set(),
    "document": {"model"},
    "interop": {"model"},
    "lesson": {"model"},
    "session": {"lesson", "document", "model"},  # lesson: the lesson flow (lesson_run)
    "cli": {"interop", "lesson", "document", "model"},  # document: its atomic save, for export and import
    "gauges": {"model"},
    "views": {"model"},
    "render": {"gauges", "views", "session", "document", "interop", "lesson", "model", "cli"},
    "window": {"render", "gauges", "views", "session", "document", "interop", "lesson", "model", "cli"},
    "main": {"cli", "render", "window"},  # render and window: in gui_module.cpp only
}
# What render and window may take from cli: the requests and exit codes, never the parser.
# render also takes the lesson where a flight goes (lesson_inputs.hpp), as simulate and trace do.
CLI_FOR_OTHERS = {"gyropanel/cli/cli.hpp", "gyropanel/cli/exit_codes.hpp", "gyropanel/cli/requests.hpp",
                  "gyropanel/cli/lesson_inputs.hpp"}
# Outside libraries: the header's pattern and the layers (or files) allowed to include it.
LIBRARIES = [
    (re.compile(r"^SDL"), {"render", "window"}, "SDL"),
    (re.compile(r"^imgui"), {"gauges", "views", "render", "window"}, "Dear ImGui"),
    (re.compile(r"^Eigen/"), {"src/views/camera.cpp", "src/views/path_view_3d.cpp",
                              "include/gyropanel/views/projection_3d.hpp"}, "Eigen"),
    (re.compile(r"^CLI/"), {"src/cli/parser.cpp"}, "CLI11"),
    (re.compile(r"^GeographicLib/"), {"interop", "src/model/magnetic_field.cpp", "src/model/magnetic_field_path.cpp"},
     "GeographicLib"),
    (re.compile(r"^expat"), {"interop"}, "expat"),
    (re.compile(r"^toml\+\+/"), {"src/model/aircraft_profile.cpp", "src/lesson/lesson_reader.cpp"}, "toml++"),
]
INCLUDE = re.compile(r'^\s*#\s*include\s+([<"])([^>"]+)[>"]')


def layer_of(rel: pathlib.PurePosixPath):
    parts = rel.parts
    if parts[0] == "src":
        return parts[1]
    if parts[0] == "include" and len(parts) > 2 and parts[1] == "gyropanel":
        return parts[2]
    return None


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    files = sorted(list((root / "src").rglob("*.[ch]pp")) + list((root / "include").rglob("*.hpp")))
    if not files:
        print(f"{root}: no sources found", file=sys.stderr)
        return 1
    for path in files:
        rel = pathlib.PurePosixPath(path.relative_to(root).as_posix())
        layer = layer_of(rel)
        if layer not in ALLOWED:
            problems.append(f"{rel}:1: not in a known layer folder")
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            where = f"{rel}:{number}"
            if kind == '"':
                hm = re.match(r"^gyropanel/([a-z_]+)/[A-Za-z0-9_/]+\.hpp$", name)
                if not hm:
                    problems.append(f'{where}: "{name}" does not name its layer (gyropanel/<layer>/...)')
                    continue
                target = hm.group(1)
                if target not in ALLOWED:
                    problems.append(f'{where}: "{name}" is in no known layer')
                elif target != layer and target not in ALLOWED[layer]:
                    problems.append(f'{where}: {layer} may not include {target} ("{name}")')
                elif target == "cli" and layer in ("render", "window") and name not in CLI_FOR_OTHERS:
                    problems.append(f'{where}: {layer} may take only requests and exit codes from cli ("{name}")')
            else:
                for pattern, allowed, what in LIBRARIES:
                    if pattern.match(name) and layer not in allowed and str(rel) not in allowed:
                        problems.append(f"{where}: {what} (<{name}>) is not used in {layer}")
    for p in problems:
        print(p)
    print(f"{len(files)} files checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
