"""same.py A.csv B.csv: the two CSV files hold the same header and the same
doubles cell for cell (an empty cell and NaN alike); exit 1 otherwise."""
import csv, math, sys

def rows(p):
    with open(p) as f:
        return [r for r in csv.reader(f) if r]

a, b = rows(sys.argv[1]), rows(sys.argv[2])
if not a and not b:   # no measures and nothing stepped: rows of nothing
    sys.exit(0)
if not a or not b or a[0] != b[0] or len(a) != len(b):
    sys.exit("%s, %s: headers or row counts differ" % (sys.argv[1], sys.argv[2]))
def num(s):
    return float("nan") if s in ("", '""') else float(s)
for i, (x, y) in enumerate(zip(a[1:], b[1:]), 2):
    for u, v in zip(x, y):
        p, q = num(u), num(v)
        if not (p == q or (math.isnan(p) and math.isnan(q))) or len(x) != len(y):
            sys.exit("%s:%d: %s, %s:%d: %s" % (sys.argv[1], i, u, sys.argv[2], i, v))
print("same: %d rows" % (len(a) - 1))
