# Shared by the mpirun tests (mpirun_test.sh, mpirun_shear_test.sh,
# mpirun_exact_resume_test.sh); sourced, after `fail=0`, in the work folder.
#   check NAME CMD          run CMD; print ok/FAIL NAME; a failure sets fail=1
#   field RUN EXPR          EXPR of summary.json (as s) of RUN, printed
#   close A B [TOL=1e-6]    the final budgets of runs A and B agree to TOL relative (momentum:
#                           of its largest component); prints the largest difference
#   lower_bed SCENE         writes lower.toml/lower.csv: SCENE with its particles gathered as a
#                           bed in the lower part of the box (one process holds them all)
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
field() { python3 -c "import json,sys; s=json.load(open('$1/summary.json')); print(eval(sys.argv[1]))" "$2"; }
close() {
  python3 - "$1" "$2" "${3:-1e-6}" <<'PY'
import json, sys
a, b = (json.load(open(f"{d}/summary.json"))["budget_final"] for d in sys.argv[1:3])
def rel(d, scale):  # d relative to scale; a zero difference of zero values is no difference
    return d / scale if scale else (0.0 if d == 0 else float("inf"))
worst = max(rel(abs(a[k] - b[k]), abs(a[k])) for k in ("kinetic_translational_J", "kinetic_rotational_J", "mass_kg"))
m = max(abs(x) for x in a["momentum_kg_m_s"])
worst = max([worst] + [rel(abs(x - y), m) for x, y in zip(a["momentum_kg_m_s"], b["momentum_kg_m_s"])])
print(f"largest relative difference of the final budgets {worst:.2e}")
sys.exit(0 if worst <= float(sys.argv[3]) else 1)
PY
}
lower_bed() {
  python3 - "$1" <<'PY'
import sys
text = open(sys.argv[1]).read()
head, _, rest = text.partition("[initial]")
rest = rest[rest.index("\n["):] if "\n[" in rest else ""
open("lower.toml", "w").write(head + '[initial]\nkind = "file"\nfile = "lower.csv"\n' + rest)
d = 7.5e-05
with open("lower.csv", "w") as f:
    for k in range(6):
        for j in range(5):
            for i in range(5):
                f.write(f"{(i + 0.5) * 1.6 * d},{(j + 0.5) * 1.6 * d},{(k + 0.5) * 1.6 * d},{d / 2}\n")
PY
}
