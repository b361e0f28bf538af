"""Largest difference of two analysis folders' tables, per column relative to the column's largest |value|."""
import sys, os
def rows(p):
    ls=[l.strip().split(',') for l in open(p) if not l.startswith('#') and l.strip()]
    return ls[0], ls[1:]
worst_all=0
for f in sorted(os.listdir(sys.argv[1])):
    if not f.endswith('.csv'): continue
    ha, a = rows(os.path.join(sys.argv[1], f)); hb, b = rows(os.path.join(sys.argv[2], f))
    assert ha == hb and len(a) == len(b), f
    worst = 0
    for c in range(len(ha)):
        try: xa=[float(r[c]) for r in a]; xb=[float(r[c]) for r in b]
        except ValueError: continue
        s=max([abs(v) for v in xa+xb]+[1e-300])
        worst=max([worst]+[abs(x-y)/s for x,y in zip(xa,xb)])
    print(f"{f}: {worst:.2e}")
    worst_all=max(worst_all, worst)
print(f"worst {worst_all:.2e}")
sys.exit(0 if worst_all <= float(sys.argv[3]) else 1)
