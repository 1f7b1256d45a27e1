"""Screenshots of a run's report and viewer for docs/run.md, taken with the browser the tests use
(headless Debian Chromium through tests/browser.py).

    python bench/screenshots.py demo_out   # -> docs/img/run_report.png, docs/img/run_viewer.png
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
import browser  # noqa: E402


def main(run: Path, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with browser.chromium() as d:
        d.set_window_size(1100, 760)
        d.get((run / "viewer.html").resolve().as_uri())
        browser.wait_for(d, "window.pano4dViewer && window.pano4dViewer.drawn > 2")
        n = d.execute_script("return window.pano4dViewer.nFrames")
        d.execute_script(f"window.pano4dViewer.setFrame({n // 2})")
        d.execute_script("document.getElementById('scan').click()")  # the input scan beside the decoded frame
        time.sleep(1.5)
        d.save_screenshot(str(out / "run_viewer.png"))
        d.get((run / "report.html").resolve().as_uri())
        browser.wait_for(d, "document.readyState === 'complete'")
        h = d.execute_script("return document.body.scrollHeight")
        d.set_window_size(1100, min(int(h) + 40, 6000))
        time.sleep(0.5)
        d.save_screenshot(str(out / "run_report.png"))
    print(f"wrote {out / 'run_viewer.png'}, {out / 'run_report.png'}")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "demo_out"), ROOT / "docs" / "img")
