#!/usr/bin/env python3
"""The manual page lists every command and every option the program's --help lists.

    check_manpage.py GYROPANEL MANPAGE(.1 or .1.gz)

Read independently of packaging/make-manpage.py: the commands from `gyropanel --help`, each
command's options and arguments from `gyropanel COMMAND --help`, the cockpit's from
`gyropanel --units aviation --help`; each must appear in the page (a command as a subsection,
an option by its name). Also: the page's version is the program's.
"""
import gzip
import re
import subprocess
import sys


def help_of(exe, *args):
    return subprocess.run([exe, *args, "--help"], check=True, capture_output=True, text=True).stdout


def names(help_text):
    """Every -x / --long option and every UPPER positional named in a help text."""
    options = set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", help_text.split("Options:", 1)[-1]))
    positionals = set()
    if "Positionals:" in help_text:
        block = help_text.split("Positionals:", 1)[1].split("Options:", 1)[0]
        positionals = set(re.findall(r"^  ([A-Z][A-Z_.]*)\b", block, re.MULTILINE))
    return options | positionals


def main():
    exe, man_path = sys.argv[1:3]
    opener = gzip.open if man_path.endswith(".gz") else open
    with opener(man_path, "rt", encoding="utf-8") as f:
        troff = f.read()
    text = troff.replace("\\-", "-").replace("\\fB", "").replace("\\fI", "").replace("\\fR", "")
    problems = []
    top = help_of(exe)
    commands = re.findall(r"^  ([a-z][a-z-]*)\s", top.split("Subcommands:", 1)[1], re.MULTILINE)
    if not commands:
        problems.append("gyropanel --help lists no commands")
    version = subprocess.run([exe, "--version"], check=True, capture_output=True, text=True).stdout.split()[-1]
    if not re.search(r'^\.TH GYROPANEL 1 "[^"]*" "gyropanel %s"' % re.escape(version), troff, re.MULTILINE):
        problems.append("the page's .TH line does not name version " + version)
    checks = [("gyropanel", top.split("Subcommands:", 1)[0]), ("the cockpit", help_of(exe, "--units", "aviation"))]
    for command in commands:
        if not re.search(r"^\.SS %s$" % re.escape(command), troff, re.MULTILINE):
            problems.append("command %s has no subsection" % command)
        section = re.split(r"^\.SS %s$" % re.escape(command), text, flags=re.MULTILINE)
        checks.append((command, help_of(exe, command), section[1].split("\n.SS ")[0] if len(section) > 1 else ""))
    for check in checks:
        where, help_text = check[0], check[1]
        body = check[2] if len(check) > 2 else text
        for name in sorted(names(help_text)):
            if not re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(name), body):
                problems.append("%s: %s is in --help but not in the man page" % (where, name))
    for p in problems:
        print("check_manpage: " + p, file=sys.stderr)
    print("check_manpage: %d commands checked, %d problems" % (len(commands), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
