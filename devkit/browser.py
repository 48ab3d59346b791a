"""A headless Chromium for the review page tests and benchmark: Debian's ``chromium`` driven by
Playwright for Python (``executable_path``: no browser download), software WebGL (SwiftShader),
and no network: every request that is not ``file:``, ``data:`` or ``blob:`` is aborted and
recorded, so a test can assert that none was attempted.
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from devkit.clients import require

CHROMIUM = os.environ.get("FACERIG_CHROMIUM", "/usr/bin/chromium")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
)
LOCAL_SCHEMES = ("file:", "data:", "blob:", "about:")


def chromium_path() -> str:
    """The system chromium (skips locally, fails in CI, when it or Playwright is missing)."""
    path = CHROMIUM if Path(CHROMIUM).is_file() else shutil.which("chromium")
    require(path is not None, f"no chromium at {CHROMIUM} (apt-get install chromium; .ci/setup.sh does)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        require(False, "playwright for Python is not installed (pip install playwright; a test extra)")
    return str(path)


@dataclass
class PageLog:
    """What a page did that a test checks: console errors, page errors, blocked requests."""

    console_errors: list = field(default_factory=list)
    page_errors: list = field(default_factory=list)
    blocked: list = field(default_factory=list)

    def problems(self) -> list:
        return [*self.console_errors, *self.page_errors, *(f"network request: {u}" for u in self.blocked)]


@contextmanager
def browser():
    """A launched headless Chromium (Playwright ``Browser``)."""
    from playwright.sync_api import sync_playwright

    path = chromium_path()
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=path, args=list(FLAGS))
        try:
            yield b
        finally:
            b.close()


def open_page(b, url: str, width: int = 1280, height: int = 800, timeout_ms: int = 60000):
    """A new page at ``url`` with the network blocked; returns ``(page, log)``. Waits for
    ``<body data-ready>`` (or ``data-error``, which fails with the page's message)."""
    context = b.new_context(viewport={"width": width, "height": height}, device_scale_factor=1)
    log = PageLog()

    def route(r):
        url_ = r.request.url
        if url_.startswith(LOCAL_SCHEMES):
            r.continue_()
        else:
            log.blocked.append(url_)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("console", lambda m: log.console_errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: log.page_errors.append(str(e)))
    page.goto(url)
    page.wait_for_selector("body[data-ready], body[data-error]", state="attached", timeout=timeout_ms)
    error = page.evaluate("document.body.dataset.error || null")
    if error:
        raise AssertionError(f"the page failed: {error}; {log.problems()}")
    return page, log
