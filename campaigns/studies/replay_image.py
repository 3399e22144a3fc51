"""A picture of a Meshcat replay: headless Chromium renders replay.html (no
network: the page is self-contained) and takes a screenshot."""

import shutil
import subprocess
import tempfile
from pathlib import Path

BROWSERS = ("chromium-headless-shell", "chromium")


def chromium() -> str | None:
    """The headless browser on this machine (Debian's chromium-headless-shell
    or chromium), or None."""
    for name in BROWSERS:
        if shutil.which(name):
            return shutil.which(name)
    return None


def screenshot(html: Path, png: Path, size=(640, 480), budget_ms=20000) -> Path:
    """Render `html` (a replay.html) into `png`, software-rendered WebGL, after
    `budget_ms` of the page's virtual time (the replay's animation runs).
    Raises RuntimeError without a browser."""
    browser = chromium()
    if browser is None:
        raise RuntimeError("no headless Chromium: apt-get install chromium-headless-shell")
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run([browser, "--no-sandbox", "--enable-unsafe-swiftshader",
                        "--use-angle=swiftshader", "--disable-gpu", "--no-first-run",
                        "--disable-background-networking", "--disable-component-update",
                        "--disable-sync", f"--user-data-dir={profile}",
                        f"--window-size={size[0]},{size[1]}",
                        f"--virtual-time-budget={budget_ms}", f"--screenshot={png}",
                        Path(html).resolve().as_uri()],
                       check=True, capture_output=True, timeout=180)
    return Path(png)
