#!/usr/bin/env python3
"""Writes gyropanel's manual page (troff) from the program's own --help output.

    make-manpage.py GYROPANEL OUT.1 VERSION DATE

Every command is read from the SUBCOMMANDS list of `gyropanel --help`, and every command's
arguments and options from `gyropanel COMMAND --help`; the cockpit's (no command) from
`gyropanel --units aviation --help`. The man page therefore lists what the parser knows and
nothing else (tests/packaging/check_manpage.py checks it again against an installed program).
"""
import re
import subprocess
import sys

ENTRY_COLUMN = 30  # CLI11 puts an option's description in column 30


def run_help(exe, args):
    out = subprocess.run([exe, *args, "--help"], check=True, capture_output=True, text=True).stdout
    return out.splitlines()


def esc(text):
    """Running text for troff: a dash that starts a word (an option's name) is a minus sign."""
    text = text.replace("\\", "\\e")
    text = re.sub(r"(^|[\s,(\[{=|])(-+)", lambda m: m.group(1) + "\\-" * len(m.group(2)), text)
    if text.startswith((".", "'")):
        text = "\\&" + text
    return text


def esc_option(text):
    return text.replace("\\", "\\e").replace("-", "\\-")


def sections(lines):
    """The help text's sections: [(title, [lines])], the first one untitled."""
    out = [("", [])]
    for line in lines:
        m = re.match(r"^(Positionals|Options|Subcommands):$", line, re.IGNORECASE)
        if m:
            out.append((m.group(1).capitalize(), []))
        else:
            out[-1][1].append(line)
    return out


def entries(lines):
    """(name and type, description) pairs of a Positionals or Options section."""
    result = []
    for line in lines:
        if not line.strip():
            continue
        if line.startswith(" " * ENTRY_COLUMN) and result:
            name, desc = result[-1]
            result[-1] = (name, (desc + " " + line.strip()).strip())
            continue
        head, desc = line[:ENTRY_COLUMN].strip(), line[ENTRY_COLUMN:].strip()
        if len(line.strip()) > ENTRY_COLUMN - 2 and not line[ENTRY_COLUMN - 2 : ENTRY_COLUMN].isspace():
            head, desc = line.strip(), ""
        result.append((head, desc))
    return result


def entry_troff(head, desc):
    name, _, kind = head.partition(" ")
    text = [".TP", "\\fB" + esc_option(name) + "\\fR" + (" \\fI" + esc(kind) + "\\fR" if kind else "")]
    text.append(esc(desc) if desc else "")
    return text


def block_troff(lines):
    """A command's help without its first line and usage, as troff."""
    text = []
    for title, body in sections(lines):
        if not title:
            usage = [l for l in body if l.startswith("Usage:")]
            text += [".PP", esc(usage[0][len("Usage: ") :]) if usage else ""]
            continue
        text += [".PP", "\\fI" + title + ":\\fR", ".RS"]
        for head, desc in entries(body):
            text += entry_troff(head, desc)
        text.append(".RE")
    return text


def main():
    exe, out_path, version, date = sys.argv[1:5]
    top = run_help(exe, [])
    commands = entries(dict(sections(top)).get("Subcommands", []))
    page = [
        '.TH GYROPANEL 1 "%s" "gyropanel %s" "User Commands"' % (date, version),
        ".SH NAME",
        "gyropanel \\- replay a flight on animated aircraft instruments",
        ".SH SYNOPSIS",
        ".B gyropanel",
        "[\\fIFLIGHT\\fR] [\\fIOPTIONS\\fR]",
        ".br",
        ".B gyropanel",
        "\\fICOMMAND\\fR [\\fIOPTIONS\\fR] [\\fIARGUMENTS\\fR]",
        ".br",
        ".B gyropanel",
        "\\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR",
        ".SH DESCRIPTION",
        "gyropanel replays a flight from a maneuver table (CSV), or from a recorded track it fits"
        " one to, on the animated instruments of a light aircraft.",
        "Without a command it opens the cockpit window; the commands below run headless.",
        ".SH OPTIONS",
    ]
    for head, desc in entries(dict(sections(top)).get("Options", [])):
        page += entry_troff(head, desc)
    page += [".SH COCKPIT", "The window, when no command is given."]
    page += block_troff(run_help(exe, ["--units", "aviation"]))
    page.append(".SH COMMANDS")
    for name, desc in commands:
        page += [".SS " + esc(name), esc(desc)]
        page += block_troff(run_help(exe, [name]))
    page += [
        ".SH FILES",
        ".TP",
        ".I PREFIX/share/gyropanel/",
        "The bundled flights (\\fIflights/\\fR), aircraft profiles (\\fIaircraft/\\fR) and lessons"
        " (\\fIlessons/\\fR), found relative to the program;"
        " \\fBgyropanel lesson check NAME\\fR takes a bundled lesson by name.",
        ".SH ENVIRONMENT",
        ".TP",
        ".B GYROPANEL_DATA_DIR",
        "A folder to use instead of the bundled data's.",
        ".SH EXIT STATUS",
        "0 on success, 1 when an input file is wrong (with FILE:LINE:COL messages), 2 on a usage error.",
    ]
    with open(out_path, "w", encoding="utf-8") as f:
        f.write("\n".join(page) + "\n")


if __name__ == "__main__":
    main()
