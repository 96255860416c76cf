#!/usr/bin/env python3
"""Writes the `StudyAxis` schema of api/openapi.yaml from the document's own field schemas.

A study axis names a job-spec field by its path (`StudyPath`) and lists the values it takes.
What a value must be depends on the field (a tuning in Hz within 100–5000, a train by name, a
whole number of bays), so one schema per path says it exactly: the values' items are a `$ref`
to that field's own schema inside `JobSpec`, never a copy. This script walks each documented
`StudyPath` through `JobSpec` (properties, `$ref`s, array items) to that schema and rewrites
the block between the two marker lines of `StudyAxis`.

    python3 tools/study_axes.py          # rewrite api/openapi.yaml
    python3 tools/study_axes.py --check  # exit 1 if the block is out of date

The contract tests check the result: one variant per `StudyPath`, and the default spec's value
of every field valid against its variant.
"""
import re
import sys
from pathlib import Path

import yaml

DOC = Path(__file__).resolve().parent.parent / "api" / "openapi.yaml"
BEGIN = "        # BEGIN per-path variants (written by tools/study_axes.py; do not edit by hand)\n"
END = "        # END per-path variants\n"


def resolve(doc, pointer):
    node = doc
    for part in pointer.lstrip("#/").split("/"):
        key = part.replace("~1", "/").replace("~0", "~")
        node = node[int(key)] if isinstance(node, list) else node[key]
    return node


def follow(doc, pointer):
    """Follows `$ref`s and `oneOf` branches to the schemas themselves (one per branch)."""
    node = resolve(doc, pointer)
    if "$ref" in node:
        return follow(doc, node["$ref"])
    branches = node.get("oneOf")
    if branches and "properties" not in node and "items" not in node:
        found = []
        for i, b in enumerate(branches):
            if b != {"type": "null"}:
                found += follow(doc, f"{pointer}/oneOf/{i}")
        return found
    return [(pointer, node)]


# Paths that are no field of `JobSpec` but a change of the spec as a whole, each with its own
# schema (the freight share scales every entry of the traffic).
VIRTUAL = {"traffic.freight_share": "#/components/schemas/FreightShare"}


def field_pointers(doc, path):
    """The schemas of one field: one, or one per branch of a `oneOf` the path passes through."""
    if path in VIRTUAL:
        return [VIRTUAL[path]]
    pointers = ["#/components/schemas/JobSpec"]
    for name, index in re.findall(r"([a-z_0-9]+)(?:\[(\d+)\])?", path):
        step = []
        for pointer in pointers:
            for at, node in follow(doc, pointer):
                if name in node.get("properties", {}):
                    step.append(f"{at}/properties/{name}")
        if not step:
            sys.exit(f"study_axes.py: {path}: no field {name}")
        if index:
            step = [f"{at}/items" for p in step for at, node in follow(doc, p) if "items" in node]
            if not step:
                sys.exit(f"study_axes.py: {path}: {name} is not an array")
        pointers = step
    return pointers


def block(doc):
    schemas = doc["components"]["schemas"]
    lines = [BEGIN]
    for path in schemas["StudyPath"]["enum"]:
        refs = [f"{{ $ref: '{p}' }}" for p in field_pointers(doc, path)]
        items = refs[0] if len(refs) == 1 else f"{{ anyOf: [ {', '.join(refs)} ] }}"
        lines.append(
            "        - { type: object, additionalProperties: false, required: [path, values], "
            f"properties: {{ path: {{ const: '{path}' }}, values: {{ type: array, minItems: 1, "
            f"maxItems: 1000, items: {items} }}, range: {{ type: 'null' }} }} }}\n"
        )
    # A range's ends are values of the field (a number: a nullable field's null is no end).
    for path in schemas["RangeStudyPath"]["enum"]:
        (pointer,) = field_pointers(doc, path)
        end = f"{{ allOf: [ {{ $ref: '{pointer}' }}, {{ type: number }} ] }}"
        lines.append(
            "        - { type: object, additionalProperties: false, required: [path, range], "
            f"properties: {{ path: {{ const: '{path}' }}, values: {{ type: 'null' }}, range: "
            "{ type: object, additionalProperties: false, required: [start, stop, steps], "
            f"properties: {{ start: {end}, stop: {end}, steps: {{ $ref: '#/components/schemas/RangeSteps' }}, "
            "scale: { type: string, enum: [linear, log] } } } } }\n"
        )
    lines.append(END)
    return "".join(lines)


def main():
    text = DOC.read_text()
    doc = yaml.safe_load(text)
    start, stop = text.find(BEGIN), text.find(END)
    if start < 0 or stop < start:
        sys.exit("study_axes.py: the marker lines are missing from StudyAxis")
    new = text[:start] + block(doc) + text[stop + len(END):]
    if "--check" in sys.argv:
        if new != text:
            sys.exit("study_axes.py: StudyAxis is out of date (run python3 tools/study_axes.py)")
        return
    DOC.write_text(new)


if __name__ == "__main__":
    main()
