"""ctest plot_accuracy: tools/plot_accuracy.py draws the bench's JSON (docs/bench-pocl-2core.json,
a real run) into a PNG with one panel per workload, and refuses a JSON without rows clearly."""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib.image as mpimg
import numpy as np

src = sys.argv[1]
script = os.path.join(src, "tools", "plot_accuracy.py")
data = os.path.join(src, "docs", "bench-pocl-2core.json")
with open(data) as f:
    workloads = sorted({r["workload"] for r in json.load(f)["rows"]})
assert len(workloads) == 6, workloads

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "accuracy.png")
    subprocess.run([sys.executable, script, data, "-o", out], check=True)
    img = mpimg.imread(out)
    h, w = img.shape[:2]
    # 3 columns x 2 rows of 4.2 x 3.4 inches at 110 dpi: 1386 x 748 pixels
    assert (w, h) == (1386, 748), (w, h)
    grey = img[..., :3].mean(axis=2)
    # every panel has ink: axes, ticks, labels and points (a blank panel is all white)
    for row in range(2):
        for col in range(3):
            panel = grey[row * h // 2:(row + 1) * h // 2, col * w // 3:(col + 1) * w // 3]
            dark = float((panel < 0.5).mean())
            assert 0.005 < dark < 0.3, (row, col, dark)
    # the points are drawn in colour (matplotlib's cycle), not only black text
    rgb = img[..., :3]
    coloured = (rgb.max(axis=2) - rgb.min(axis=2)) > 0.3
    assert coloured.sum() > 200, coloured.sum()

    empty = os.path.join(tmp, "empty.json")
    with open(empty, "w") as f:
        json.dump({"rows": []}, f)
    r = subprocess.run([sys.executable, script, empty, "-o", os.path.join(tmp, "x.png")],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "holds no rows" in r.stderr, (r.returncode, r.stderr)
    assert not os.path.exists(os.path.join(tmp, "x.png"))
print("plot_accuracy: ok")
