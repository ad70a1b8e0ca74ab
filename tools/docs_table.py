"""Writes a generated table into a docs page between <!-- NAME:begin --> and <!-- NAME:end -->
(the benches' one writer: bench_spacing.py, bench_stops.py, compare_laws.py)."""
import os


def write_between_markers(doc, name, text):
    """Replaces what stands between the two markers of `name` in file `doc` with `text`; returns whether
    it did (False when the file or a marker is missing: nothing is written)."""
    begin, end = "<!-- %s:begin -->" % name, "<!-- %s:end -->" % name
    if not os.path.exists(doc):
        return False
    with open(doc) as f:
        s = f.read()
    if begin not in s or end not in s:
        return False
    s = s[:s.index(begin) + len(begin)] + "\n" + text + s[s.index(end):]
    with open(doc, "w") as f:
        f.write(s)
    return True
