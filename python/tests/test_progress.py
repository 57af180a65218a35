"""plumbago.batch's progress: a tqdm bar with the time left on a terminal, plain lines (no
carriage returns, no escape codes) when stderr is a file. No dask needed: renders run here."""
import io
import os
import subprocess
import sys

from plumbago import batch


class Terminal(io.StringIO):
    """A stream that says it is a terminal, as sys.stderr on a console does."""

    def isatty(self):
        return True


def result(name, ok=True):
    return batch.Result(name, ok, seconds=0.25)


def test_plain_lines_when_not_a_terminal():
    out = io.StringIO()
    bar = batch._Bar(2, out)
    bar(1, 2, result("a"))
    bar(2, 2, result("b", ok=False))
    bar.close()
    text = out.getvalue()
    assert text == "1/2 a ok (0.25 s)\n2/2 b FAILED (0.25 s)\n"


def test_bar_with_eta_on_a_terminal():
    out = Terminal()
    bar = batch._Bar(4, out)
    for i in range(4):
        bar(i + 1, 4, result(f"view{i}"))
    bar.close()
    text = out.getvalue()
    assert "\r" in text  # redrawn in place
    assert "4/4" in text and "view3 ok" in text
    assert "<00:00" in text or "<?" in text  # tqdm's elapsed<remaining: the ETA
    assert "render/s" in text or "s/render" in text  # the rate


def test_command_line_with_stderr_in_a_file(scenes, tmp_path):
    log = tmp_path / "stderr.txt"
    cmd = [sys.executable, "-m", "plumbago.batch", os.path.join(scenes, "church.json"), "--turntable", "3",
           "--size", "48", "--paper-mm", "8.13", "-o", str(tmp_path / "out")]
    with open(log, "w") as err:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=err, text=True, timeout=300)
    assert p.returncode == 0
    text = log.read_text()
    assert "\r" not in text and "\x1b" not in text
    lines = [line for line in text.splitlines() if line[:1].isdigit()]
    assert [line.split()[0] for line in lines] == ["1/3", "2/3", "3/3"]
    assert all(line.split()[2] == "ok" for line in lines)
