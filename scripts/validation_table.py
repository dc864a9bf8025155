#!/usr/bin/env python3
# The validation suite's one table: every number the reports state that a command reproduces,
# read back from what scripts/validate.sh ran, against its stated value and tolerance.
#   scripts/validation_table.py [OUT=out/validation]  (rows: scripts/validation_rows.tsv)
# Writes OUT/validation_table.md and prints it; exits 1 when a row is outside its tolerance or
# its run is missing.
#
# A row (tab-separated): report, quantity, source, path, stated, tolerance.
#   source run:NAME     path a dotted path into OUT/NAME/summary.json
#   source diag:NAME    path COLUMN@T: OUT/NAME/diagnostics.csv's column at the output time T
#   source orders:NAME  path CONFIGURATION|ERROR|COLUMN of OUT/studies/NAME/observed_orders.csv
#   source study:NAME   path RUN|COLUMN of OUT/studies/NAME/study.csv
#   source md:FILE      path TITLE|ROW|COLUMN|K of a Markdown table a script printed into OUT/FILE:
#                       the table whose header starts with the cell TITLE and has the cell
#                       COLUMN; its row whose first cells are ROW (comma-separated); the K-th
#                       number (from 0) in that row's COLUMN cell ("0.1340, 1.086", "6.38 at 2.15")
#   path abs(PATH)      the size of the value (a signed error the report states the size of)
#   tolerance  a number (absolute), N% (relative to the stated value), or "digits": half a unit of
#              the stated value's last digit (a number that is bitwise reproducible)
import csv, json, math, os, re, sys

out = sys.argv[1] if len(sys.argv) > 1 else "out/validation"
rows_file = os.path.join(os.path.dirname(os.path.abspath(__file__)), "validation_rows.tsv")


def from_run(name, path):
    value = json.load(open(os.path.join(out, name, "summary.json")))
    for part in path.split("."):
        value = value[part]
    return float(value)


def from_diagnostics(name, path):
    column, t = path.split("@")
    for row in csv.DictReader(open(os.path.join(out, name, "diagnostics.csv"))):
        if abs(float(row["t"]) - float(t)) < 1e-9:
            return float(row[column])
    raise KeyError(f"no output at t = {t}")


def from_table(file, keys, column):
    for row in csv.DictReader(open(file)):
        if all(row[k] == v for k, v in keys.items()):
            return float(row[column])
    raise KeyError("no row " + ", ".join(f"{k} = {v}" for k, v in keys.items()))


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def from_markdown(file, title, row, column, k):
    keys = [c.strip() for c in row.split(",")]
    header = None
    for line in open(file):
        if not line.startswith("|"):
            header = None
            continue
        c = cells(line)
        if header is None:
            header = c if c[0] == title and column in c else []
        elif header and c[: len(keys)] == keys:
            numbers = re.findall(r"[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?", c[header.index(column)])
            return float(numbers[int(k)])
    raise KeyError(f"no row {row} under '{column}' in a table '{title}' of {file}")


def value_of(source, path):
    if path.startswith("abs(") and path.endswith(")"):
        return abs(value_of(source, path[4:-1]))
    kind, name = source.split(":", 1)
    if kind == "run":
        return from_run(name, path)
    if kind == "diag":
        return from_diagnostics(name, path)
    if kind == "md":
        return from_markdown(os.path.join(out, name), *path.split("|"))
    study = os.path.join(out, "studies", name)
    if kind == "orders":
        configuration, error, column = path.split("|")
        return from_table(os.path.join(study, "observed_orders.csv"), {"configuration": configuration, "error": error}, column)
    if kind == "study":
        run, column = path.split("|")
        return from_table(os.path.join(study, "study.csv"), {"run": run}, column)
    raise ValueError(f"unknown source kind '{kind}'")


def allowed(stated, tolerance):
    if tolerance == "digits":
        mantissa = stated.lower().split("e")[0]
        decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
        exponent = int(stated.lower().split("e")[1]) if "e" in stated.lower() else 0
        return 0.5 * 10.0 ** (exponent - decimals)
    if tolerance.endswith("%"):
        return abs(float(stated)) * float(tolerance[:-1]) / 100.0
    return float(tolerance)


lines = ["| report | quantity | stated | tolerance | rerun | |", "|---|---|---|---|---|---|"]
failed = 0
for fields in csv.reader(open(rows_file), delimiter="\t"):
    if not fields or fields[0].startswith("#"):
        continue
    report, quantity, source, path, stated, tolerance = fields
    try:
        value = value_of(source, path)
        ok = math.isfinite(value) and abs(value - float(stated)) <= allowed(stated, tolerance) * (1 + 1e-12)
        rerun = f"{value:.6g}"
    except (OSError, KeyError, ValueError, IndexError) as e:
        ok, rerun = False, f"missing ({e})"
    failed += not ok
    lines.append(f"| {report} | {quantity} | {stated} | {tolerance} | {rerun} | {'ok' if ok else 'FAILING'} |")
lines.append("")
lines.append(f"{len(lines) - 3 - failed} of {len(lines) - 3} rows within their tolerance.")
text = "\n".join(lines) + "\n"
open(os.path.join(out, "validation_table.md"), "w").write(text)
print(text, end="")
sys.exit(1 if failed else 0)
