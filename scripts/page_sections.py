"""The sections of a page written anew by scripts/paper_comparison.py that keep their text from the
page as it was: a study whose outputs are not at hand (its section says the script's "Not run yet")
keeps the section the page had, written when they were, rather than losing it to a "not run" line.

A section is a heading line ('#' to '####') and what follows it up to the next heading of its level
or above, its subsections included; it is matched by its heading, the "## " heading above it and
which of equal headings it is. Only the script's own not-run sentences mark a section as not run.
"""
NOT_RUN = ("Not run yet on this machine: `build/gbdvib ", "Not run yet: `build/gbdvib ")


def level(line):
    return len(line) - len(line.lstrip("#")) if line.startswith("#") else 0


def sections(lines):
    """[(key, level, first line, end line)] in page order, a section from its heading to the next
    heading of its level or above; key = (the "## " above, heading, occurrence)."""
    heads, seen, part = [], {}, ""
    for i, line in enumerate(lines):
        if level(line):
            if level(line) == 2:
                part = line
            k = (part, line)
            seen[k] = seen.get(k, 0) + 1
            heads.append(((part, line, seen[k]), level(line), i))
    out = []
    for j, (k, lv, i) in enumerate(heads):
        end = next((h[2] for h in heads[j + 1:] if h[1] <= lv), len(lines))
        out.append((k, lv, i, end))
    return out


def not_run(lines, start, end):
    """Whether the section's own text (before its first subsection) is a not-run sentence."""
    for line in lines[start + 1:end]:
        if level(line):
            return False
        if line.startswith(NOT_RUN):
            return True
    return False


def keep_from(old_lines, new_lines):
    """new_lines with each not-run section (and its subsections) replaced by the old page's section
    of the same key where that one has results; returns (lines, [(the "## " part, heading) of each
    section kept])."""
    old = {k: (s, e) for k, _, s, e in sections(old_lines)}
    merged, kept, at = [], [], 0
    for k, _, s, e in sections(new_lines):
        if s < at:
            continue  # inside a section already replaced
        if not_run(new_lines, s, e) and k in old and not not_run(old_lines, *old[k]):
            merged += new_lines[at:s] + old_lines[old[k][0]:old[k][1]]
            kept.append((k[0].lstrip("# ").strip(), k[1].lstrip("# ").strip()))
            at = e
    return merged + new_lines[at:], kept


def kept_text(kept):
    """The sections kept, by part: '“A”: x, y; “B”: z'."""
    parts = {}
    for part, name in kept:
        parts.setdefault(part, []).append(name)
    return "; ".join(f"“{part}”: " + ", ".join(names) for part, names in parts.items())
