#!/usr/bin/env python3
"""Load report/index.html in headless Chromium and fail unless every figure rendered.

The page is self-contained (figures inlined as data: URIs), so it is opened from a copy with one
script added: after the load event the script writes, into the page, each image's alt text and
naturalWidth (0 for an image that did not decode) and every in-page link without a target.
`chromium --headless --dump-dom` prints that page, and this script reads it back. It also checks,
without the browser, that the page names no external resource and that every data file it links
exists beside it, and that report.md has no paragraph over 600 characters.

Usage: python3 tests/browser/check_report.py [REPORT_DIR] [--chromium PATH] [--screenshot PNG]
(REPORT_DIR defaults to report/; build one quickly with `fvk-sce report --quick --only ...`).
Exit code 0 when everything holds, 1 with one line per problem otherwise, 2 if no browser.
"""

import argparse
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PROBE = """
<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.map.call(document.images, function (im) {
    return {alt: im.alt, width: im.naturalWidth, complete: im.complete};
  });
  var dangling = [];
  document.querySelectorAll('a[href^="#"]').forEach(function (a) {
    var id = decodeURIComponent(a.getAttribute('href').slice(1));
    if (!document.getElementById(id)) dangling.push(id);
  });
  var pre = document.createElement('pre');
  pre.id = 'fvk-probe';
  pre.textContent = JSON.stringify({images: imgs, dangling: dangling});
  document.body.appendChild(pre);
});
</script>
"""

FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         "--allow-file-access-from-files", "--virtual-time-budget=10000"]


class Refs(html.parser.HTMLParser):
    """Every src= and href= of the page."""

    def __init__(self):
        super().__init__()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("src", "href") and v is not None:
                self.refs.append((tag, k, v))


def browser(explicit):
    for name in [explicit, os.environ.get("CHROMIUM"), "chromium", "chromium-browser",
                 "google-chrome", "google-chrome-stable"]:
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def static_checks(report, page):
    problems = []
    refs = Refs()
    refs.feed(page)
    images = 0
    for tag, attr, v in refs.refs:
        if tag == "img":
            images += 1
            if not v.startswith("data:"):
                problems.append(f"image {v[:60]} is not inlined")
        elif re.match(r"^[a-z]+://", v) and tag in ("script", "link"):
            problems.append(f"external resource {v}")
        elif tag == "a" and not v.startswith(("#", "http://", "https://", "mailto:")):
            if not os.path.exists(os.path.join(report, v)):
                problems.append(f"link {v}: no such file beside the page")
    if images == 0:
        problems.append("the page has no figures")
    md = os.path.join(report, "report.md")
    if os.path.exists(md):
        for block in open(md, encoding="utf-8").read().split("\n\n"):
            b = block.strip()
            if b.startswith(("|", "#", "![", "```")):
                continue
            for item in (b.split("\n- ") if b.startswith("- ") else [b]):
                if len(item) > 600:
                    problems.append(f"report.md: a paragraph of {len(item)} characters: {item[:60]}...")
    return images, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("report", nargs="?", default="report")
    ap.add_argument("--chromium")
    ap.add_argument("--screenshot", help="also write a full-page screenshot to this PNG")
    a = ap.parse_args()
    index = os.path.join(a.report, "index.html")
    page = open(index, encoding="utf-8").read()
    images, problems = static_checks(a.report, page)
    exe = browser(a.chromium)
    if exe is None:
        print("no chromium found (apt-get install -y chromium, or --chromium PATH)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="fvk-browser-") as tmp:
        probe = os.path.join(tmp, "index.html")
        with open(probe, "w", encoding="utf-8") as f:
            f.write(page.replace("</body>", PROBE + "</body>", 1))
        env = dict(os.environ, HOME=tmp)  # a profile of its own
        out = subprocess.run([exe, *FLAGS, f"--user-data-dir={tmp}/profile", "--dump-dom",
                              "file://" + os.path.abspath(probe)],
                             capture_output=True, text=True, timeout=120, env=env)
        m = re.search(r'<pre id="fvk-probe">(.*?)</pre>', out.stdout, re.S)
        if not m:
            print(f"the browser printed no probe (exit {out.returncode}): {out.stderr[-400:]}",
                  file=sys.stderr)
            return 1
        seen = json.loads(html.unescape(m.group(1)))
        if a.screenshot:
            subprocess.run([exe, *FLAGS, f"--user-data-dir={tmp}/profile2",
                            "--window-size=1280,4000", f"--screenshot={os.path.abspath(a.screenshot)}",
                            "file://" + os.path.abspath(index)],
                           capture_output=True, timeout=120, env=env)
    for im in seen["images"]:
        if not (im["complete"] and im["width"] > 0):
            problems.append(f"figure {im['alt']!r} did not render (naturalWidth {im['width']})")
    for d in seen["dangling"]:
        problems.append(f"in-page link #{d} has no target")
    if len(seen["images"]) != images:
        problems.append(f"the browser saw {len(seen['images'])} images, the page has {images}")
    for p in problems:
        print(p)
    ok = not problems
    print(f"{index}: {len(seen['images'])} figures, "
          f"{sum(1 for i in seen['images'] if i['width'] > 0)} rendered; "
          f"{'ok' if ok else f'{len(problems)} problem(s)'}", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
