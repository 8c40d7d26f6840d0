"""The README's snippets run verbatim and produce something.

Every ```python block of README.md runs in a fresh directory that has the
repository's Testing/ (so "Testing/Data/post.vtk" resolves as it does in a
clone); a block that writes PNG files must leave images that are not one
flat colour. Every ```sh block that calls /usr/bin/python3 runs with bash
from the repository's root. Run by ctest with the build's PYTHONPATH.
"""
import os
import re
import subprocess
import sys
import tempfile

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
text = open(os.path.join(root, "README.md"), encoding="utf-8").read()
blocks = re.findall(r"^```(\w+)\n(.*?)^```", text, flags=re.S | re.M)
failures = []


def png_is_flat(path):
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    return scalars is None or all(
        scalars.GetRange(c)[0] == scalars.GetRange(c)[1]
        for c in range(min(3, scalars.GetNumberOfComponents())))


ran = 0
for language, code in blocks:
    if language == "python":
        with tempfile.TemporaryDirectory() as work:
            os.symlink(os.path.join(root, "Testing"), os.path.join(work, "Testing"))
            result = subprocess.run([sys.executable, "-c", code], cwd=work,
                                    capture_output=True, text=True)
            pngs = [f for f in os.listdir(work) if f.endswith(".png")]
            flat = [f for f in pngs if png_is_flat(os.path.join(work, f))]
    elif language == "sh" and "/usr/bin/python3" in code:
        result = subprocess.run(["bash", "-e", "-c", code], cwd=root, capture_output=True,
                                text=True)
        flat = []
    else:
        continue
    ran += 1
    first = code.strip().splitlines()[0]
    if result.returncode != 0:
        failures.append("%s block '%s...' failed (%d):\n%s%s" % (
            language, first, result.returncode, result.stdout, result.stderr))
    elif flat:
        failures.append("%s block '%s...' wrote flat images: %s" % (language, first, flat))
    else:
        print("ok: %s block '%s...'" % (language, first))

if ran < 2:
    failures.append("expected the README's Python and shell snippets, found %d" % ran)
for f in failures:
    print("FAIL:", f, file=sys.stderr)
sys.exit(1 if failures else 0)
