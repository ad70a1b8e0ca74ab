"""Writes a generated table to docs/generated/NAME.md, whole (the benches' one writer: bench_spacing.py,
bench_stops.py, compare_laws.py). The hand-written page that shows the table links to that file."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATED = os.path.join(ROOT, "docs", "generated")


def write_generated(name, text, command):
    """Writes docs/generated/NAME.md (creating the directory): a first line, an HTML comment naming
    `command` as its writer and asking not to edit the file by hand, a blank line, then `text`.
    Returns the file's path."""
    if "-->" in command:
        raise ValueError("write_generated: '-->' would end the header comment: %r" % command)
    os.makedirs(GENERATED, exist_ok=True)
    path = os.path.join(GENERATED, name + ".md")
    with open(path, "w") as f:
        f.write("<!-- Written by `%s`; do not edit by hand: rerun the command. -->\n\n%s" % (command, text))
    return path
