#!/usr/bin/env python3
"""Records tests/data/golden/<matrix>.golden from a matrix output folder (cells/*.json, *.trace.csv).

Usage: record_golden.py OUT_DIR GOLDEN_FILE. Only for an intended, explained change of the numbers:
the file was first recorded from main at fb696d5 (before the open controller API), and
golden_matrix_test.cpp checks every later build against it. One line per fact:
  <cell id> outcome <outcome>            <cell id> end_time_s <number>
  <cell id> sample_count <n>             <cell id> metric <key> <status> <number or ->
  <cell id> column <trace column> <FNV-1a 64 of the column's cells joined by newlines, hex>
"""
import json, pathlib, sys

def fnv1a64(text: str) -> str:
    h = 0xcbf29ce484222325
    for b in text.encode():
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"

out, golden = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
lines = []
for cell in sorted((out / "cells").glob("*.json")):
    d = json.loads(cell.read_text())
    cid = d["id"]
    lines.append(f"{cid} outcome {d['outcome']}")
    lines.append(f"{cid} end_time_s {d['end_time_s']!r}")
    lines.append(f"{cid} sample_count {d['sample_count']}")
    for key, m in d["metrics"].items():
        value = repr(float(m["value"])) if "value" in m and m["value"] is not None else "-"
        lines.append(f"{cid} metric {key} {m['status']} {value}")
    trace = out / "cells" / (cell.name[: -len(".json")] + ".trace.csv")
    if trace.exists():
        rows = trace.read_text().splitlines()
        header = rows[0].split(",")
        columns = list(zip(*(r.split(",") for r in rows[1:])))
        for name, col in zip(header, columns):
            lines.append(f"{cid} column {name} {fnv1a64(chr(10).join(col))}")
golden.write_text("\n".join(lines) + "\n")
