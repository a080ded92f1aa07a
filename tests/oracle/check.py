"""ctest's run of the independent reading of the method (README.md here): the hand-made
edge scenes of edge.py (exact thresholds, brush boundaries), after 1 and 5 steps, with both
steppers of `waterpaint-cli simulate` (WPCLI). Exits 1 unless every run agrees bit for bit."""
import os
import runpy
import shutil
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
work = tempfile.mkdtemp(prefix="waterpaint-oracle-")
try:
    os.chdir(work)
    runpy.run_path(os.path.join(here, "edge.py"), run_name="__main__")
    import compare

    names = sorted(f[: -len(".brush.json")] for f in os.listdir("scenes") if f.endswith(".brush.json"))
    ok, total = compare.main(names, steps=(1, 5))
    sys.exit(0 if total > 0 and ok == total else 1)
finally:
    os.chdir(here)
    shutil.rmtree(work, ignore_errors=True)
