"""Smoke test of the frame benchmark and the profiling script.

Documentation/profile/frame_ratios.py prints the frame-speed figures of
Documentation/performance.md, and profile_filter.py is the profiling command
it gives; nothing else runs them. Both run here at a tiny size with one
frame, and their output must have every line with its numbers (the figures
themselves are not asserted: performance is measured, not tested).

Run by ctest with /usr/bin/python3, the build's PYTHONPATH and
PIECEWISE_DATA_DIR, under an X server (./run test uses xvfb-run).
"""
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
profile = os.path.join(here, "..", "..", "Documentation", "profile")
data = os.environ["PIECEWISE_DATA_DIR"]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


def run(script, *args):
    result = subprocess.run([sys.executable, os.path.join(profile, script)] + list(args),
                            capture_output=True, text=True, timeout=600)
    check(result.returncode == 0, "%s %s exits with 0 (%d): %s" % (
        script, " ".join(args), result.returncode, result.stderr[-2000:]))
    return result.stdout


number = r"[0-9]+(?:\.[0-9]+)?"
out = run("frame_ratios.py", data, "24", "1")
paths = ["RC mapper, Bunyk + VTK Homogeneous", "RC mapper, Bunyk + Piecewise Adaptive",
         "RC mapper, Piecewise function + Adaptive", "vtkPiecewiseRayCastImageFilter + Adaptive"]
for scene in ["generated", "post.vtk", "disk_out_ref.ex2"]:
    block = out.split(scene + " (", 1)
    check(len(block) == 2, "frame_ratios.py prints scene %s" % scene)
    if len(block) != 2:
        continue
    lines = block[1].splitlines()
    check(re.match(r"[0-9]+ tets\), 24x24, 1 rounds$", lines[0]) is not None,
          "%s: its header (%r)" % (scene, lines[0]))
    for p, label in enumerate(paths):
        line = lines[1 + p] if len(lines) > 1 + p else ""
        match = re.match(r"\s+%s\s+first\s+(%s) ms\s+frame\s+(%s) ms\s+(%s)x$" % (
            re.escape(label), number, number, number), line)
        check(match is not None, "%s: the line of %s (%r)" % (scene, label, line))
        if match and p == 0:
            check(float(match.group(3)) == 1.0, "%s: VTK's path is the ratios' unit" % scene)
    line = lines[5] if len(lines) > 5 else ""
    check(re.match(r"\s+filter on 1 and [0-9]+ threads: (%s) and (%s) ms, (%s)x$" % (
        number, number, number), line) is not None, "%s: the threads line (%r)" % (scene, line))

out = run("profile_filter.py", os.path.join(data, "post.vtk"), "24", "1")
check(re.match(r"post\.vtk 24\^2 Adaptive: %s ms/frame, [1-9][0-9]* segments, %s ns/segment, "
               r"8750 tets$" % (number, number), out.strip()) is not None,
      "profile_filter.py's line (%r)" % out.strip())

if failures:
    print("%d failure(s)" % len(failures), file=sys.stderr)
    sys.exit(1)
print("profile scripts: ok")
