"""The sections of a page written anew by scripts/paper_comparison.py that keep their text from the
page as it was: a study whose outputs are not at hand (its section says "Not run yet") keeps the
section the page had, written when they were, rather than losing it to a "not run" line.

A section is a heading line (one starting with '#') and the lines after it up to the next heading;
it is matched by its heading, the "## " heading above it and which of equal headings it is.
"""
NOT_RUN = "Not run yet"


def sections(lines):
    """[(key, heading, body lines)] in page order; key = (the "## " above, heading, occurrence)."""
    out, seen, part = [], {}, ""
    heading, body = None, []
    for line in lines + ["# end"]:
        if line.startswith("#"):
            if heading is not None or body:
                k = (part, heading)
                seen[k] = seen.get(k, 0) + 1
                out.append(((part, heading, seen[k]), heading, body))
            heading, body = line, []
            if line.startswith("## "):
                part = line
        else:
            body.append(line)
    return out


def not_run(body):
    return any(line.startswith(NOT_RUN) for line in body)


def keep_from(old_lines, new_lines):
    """new_lines with each not-run section replaced by the old page's section of the same key where
    that one has results; returns (lines, [(the "## " part, heading) of each section kept])."""
    old = {k: body for k, _, body in sections(old_lines)}
    merged, kept = [], []
    for k, heading, body in sections(new_lines):
        if not_run(body) and k in old and not not_run(old[k]):
            body = old[k]
            kept.append((k[0].lstrip("# ").strip(), heading.lstrip("# ").strip()))
        merged += ([heading] if heading is not None else []) + body
    return merged, kept


def kept_text(kept):
    """The sections kept, by part: 'A: x, y; B: z'."""
    parts = {}
    for part, name in kept:
        parts.setdefault(part, []).append(name)
    return "; ".join(f"“{part}”: " + ", ".join(names) for part, names in parts.items())
