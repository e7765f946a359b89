#!/usr/bin/python3
"""The replay page in a real browser (CTest label `browser`).

Headless Chromium (Debian's `chromium`) is driven through its DevTools
protocol over a pipe (--remote-debugging-pipe: NUL-separated JSON on file
descriptors 3 and 4), so Python's standard library is the whole driver: no
npm package, no WebSocket client. One short `gsp simulate` run is opened at
three times given in the URL (#t=...; the first by loading the page, the
others by changing its #t, which the page follows), and for each:

- every leg's two joint centres as the page computes them agree with
  `gsp ik --joints` at that time's poses (read from the run's
  time_series.csv) to 1e-6 m, and at one time of a deck stack's run (the
  M600 on the ship at its lever arm); the times are samples the page holds exactly
  (its decimation keeps every stride-th row), so no interpolation enters;
- the screenshot is not blank, the scene is inside the frame (a bounding
  box of coloured pixels, clear of the edges), and two times where the
  plates moved give different pictures;
- the page logs no console error and makes no network request (every
  request the page's target makes is seen by Network.requestWillBeSent).

Each check is shown to fail where it should: a pose off by 10 um fails the
joint check, and a blank page that logs an error and asks for an image over
HTTP fails the blank, console and network checks.

Exit 77 (CTest's SKIP_RETURN_CODE) without Chromium.
"""
import argparse
import base64
import fcntl
import html
import json
import os
import re
import struct
import subprocess
import sys
import time
import zlib

TOLERANCE = 1e-6  # m, the page's joints against gsp ik's
BACKGROUND = (0xF4, 0xF6, 0xF8)  # the page's clear colour (replay.css, replay.js)
VIEW = (900, 700)  # the window, CSS pixels


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


# ---- The DevTools protocol over --remote-debugging-pipe.
def _pipe_ends_at_3_and_4(read_end, write_end):
    # In the child: Chromium reads the protocol from fd 3 and writes to fd 4.
    high_read, high_write = fcntl.fcntl(read_end, fcntl.F_DUPFD, 100), fcntl.fcntl(write_end, fcntl.F_DUPFD, 100)
    os.dup2(high_read, 3)
    os.dup2(high_write, 4)


class Browser:
    def __init__(self, chromium, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        self.process = subprocess.Popen(
            [chromium, "--headless", "--remote-debugging-pipe", "--no-sandbox", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
             "--user-data-dir=" + profile, "--window-size=%d,%d" % VIEW, "about:blank"],
            pass_fds=(3, 4), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=lambda: _pipe_ends_at_3_and_4(to_browser_r, from_browser_w))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride", width=VIEW[0], height=VIEW[1], deviceScaleFactor=1,
                  mobile=False)

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                fail("Chromium did not answer within 60 s")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                fail("Chromium closed its DevTools pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if self.session:
            message["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.time() + 60
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    fail("%s: %s" % (method, m["error"]))
                return m.get("result", {})
            self.events.append(m)

    def wait_for(self, method):
        deadline = time.time() + 60
        for i, m in enumerate(self.events):
            if m.get("method") == method:
                del self.events[: i + 1]
                return m
        while True:
            m = self._read_message(deadline)
            if m.get("method") == method:
                return m
            self.events.append(m)

    def open(self, url):
        # By about:blank: a URL that differs in its #fragment alone would not load the page again.
        for u in ("about:blank", url):
            self.events = [m for m in self.events if m.get("method") != "Page.loadEventFired"]
            self.call("Page.navigate", url=u)
            self.wait_for("Page.loadEventFired")

    def change_hash(self, url):
        # A same-document navigation: the page's hashchange moves its time.
        self.call("Page.navigate", url=url)

    def evaluate(self, expression, await_promise=False):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=await_promise)
        if "exceptionDetails" in r:
            fail("%s: %s" % (expression, r["exceptionDetails"]))
        return r["result"].get("value")

    # The 3D view (#view, above the panel) as drawn, at half scale, decoded.
    def screenshot(self):
        self.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))", True)
        height = self.evaluate("document.getElementById('view').clientHeight")
        clip = {"x": 0, "y": 0, "width": VIEW[0], "height": height, "scale": 0.5}
        return decode_png(base64.b64decode(self.call("Page.captureScreenshot", format="png", clip=clip)["data"]))

    # What the page did that the checks refuse: console errors, uncaught
    # exceptions, and requests for anything but the page itself.
    def problems(self, page_url):
        found = []
        for m in self.events:
            method, p = m.get("method"), m.get("params", {})
            if method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                found.append("console error: " + " ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
            elif method == "Runtime.exceptionThrown":
                found.append("uncaught: " + json.dumps(p["exceptionDetails"])[:300])
            elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
                found.append("log error: " + p["entry"]["text"])
            elif method == "Network.requestWillBeSent":
                url = p["request"]["url"]
                if url.split("#")[0] != page_url.split("#")[0] and not url.startswith(("data:", "about:blank")):
                    found.append("network request: " + url)
        self.events = []
        return found

    def close(self):
        try:
            self.session = None
            self.call("Browser.close")
        except SystemExit:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


# ---- PNG (8-bit RGB or RGBA, not interlaced, as Chromium writes it) to rows of pixels.
def decode_png(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos: pos + 8])
        body = data[pos + 8: pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, "unexpected PNG format"
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, previous = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1: (y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = previous[x]
            c = previous[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, bpp, rows


# The scene's part of the picture (the 3D view above the panel): the
# bounding box of coloured pixels (plates, legs, axes, the ship: channels
# apart by 40 or more, which the grey grid, the background and text are not).
def scene_box(image):
    width, height, bpp, rows = image
    xs, ys, count = [], [], 0
    for y in range(0, height):
        row = rows[y]
        for x in range(0, width):
            r, g, b = row[x * bpp], row[x * bpp + 1], row[x * bpp + 2]
            if max(r, g, b) - min(r, g, b) >= 40:
                count += 1
                xs.append(x)
                ys.append(y)
    if not xs:
        return None
    return {"pixels": count, "box": (min(xs), min(ys), max(xs), max(ys)), "size": (width, height)}


def scene_problem(box):
    if box is None:
        return "blank: no coloured pixel in the view"
    x0, y0, x1, y1 = box["box"]
    w, h = box["size"]
    if box["pixels"] < 0.002 * w * h:
        return "almost blank: %d coloured pixels" % box["pixels"]
    if x1 - x0 < 0.1 * w or y1 - y0 < 0.1 * h:
        return "the scene is a speck: %s" % (box["box"],)
    if x0 <= 2 or y0 <= 2 or x1 >= w - 3 or y1 >= h - 3:
        return "the scene runs out of the frame: %s in %dx%d" % (box["box"], w, h)
    return None


def pixels_differ(a, b):
    _, height, bpp, ra = a
    rb = b[3]
    return sum(1 for y in range(min(height, b[1])) for x in range(0, min(len(ra[y]), len(rb[y])), bpp)
               if ra[y][x: x + 3] != rb[y][x: x + 3])


# ---- gsp ik --joints: each leg's base and plate joint in the world.
def ik_joints(gsp, robot, pose, base=None, in_world=False, mount=None):
    cmd = [gsp, "ik", "--robot", robot, "--joints", "--pose"] + ["%.17g" % v for v in pose]
    if base is not None:
        cmd += ["--base-pose"] + ["%.17g" % v for v in base]
    if mount is not None:
        cmd += ["--mount"] + ["%.17g" % v for v in mount]
    if in_world:
        cmd.append("--pose-in-world")
    r = subprocess.run(cmd, capture_output=True, text=True)
    legs = re.findall(r"leg (\d) base (\S+) (\S+) (\S+) plate (\S+) (\S+) (\S+)", r.stdout)
    if len(legs) != 6:
        fail("gsp ik printed no joints (exit %d): %s %s" % (r.returncode, r.stdout[-500:], r.stderr[-500:]))
    return [([float(v) for v in l[1:4]], [float(v) for v in l[4:7]]) for l in legs]


def joint_difference(page_stage, reference):
    worst = 0.0
    for leg, (base, top) in zip(page_stage["legs"], reference):
        for a, b in ((leg["base"], base), (leg["top"], top)):
            worst = max(worst, max(abs(x - y) for x, y in zip(a, b)))
    return worst


def simulate(gsp, out, *flags):
    r = subprocess.run([gsp, "simulate", "--duration", "20", "--runs", "computed-torque", "--no-plots", "--out", out,
                        *flags], capture_output=True, text=True)
    if r.returncode != 0:
        fail("gsp simulate: %s" % r.stderr)
    return os.path.join(out, "computed-torque")


def page_data(page):
    text = open(page, encoding="utf-8").read()
    data = json.loads(re.search(r'<script type="application/json" id="gsp-data">(.*?)</script>', text, re.S).group(1))
    return text, data


class TimeSeries:
    """The poses of time_series.csv's rows by their time."""
    COORDS = ["x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"]

    def __init__(self, path):
        with open(path) as f:
            header = f.readline().strip().split(",")
            self.rows = {float(line.split(",", 1)[0]): line.strip().split(",") for line in f}
        self.col = {name: i for i, name in enumerate(header)}

    def poses(self, t):
        if t not in self.rows:
            fail("the page's sample t = %r s is no row of time_series.csv" % t)
        row = self.rows[t]
        return ([float(row[self.col["p1_" + c]]) for c in self.COORDS],
                [float(row[self.col["p2_world_" + c]]) for c in self.COORDS])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gsp", required=True)
    parser.add_argument("--chromium", default="")
    parser.add_argument("--work", required=True)
    parser.add_argument("--fps", action="store_true", help="also measure the frames per second while playing")
    args = parser.parse_args()
    if not args.chromium or not os.access(args.chromium, os.X_OK):
        print("SKIP: no Chromium (Debian's chromium, in tools/debian_packages.txt): the replay page is not tested in "
              "a browser")
        return 77
    started = time.time()
    os.makedirs(args.work, exist_ok=True)
    run = simulate(args.gsp, os.path.join(args.work, "run"))
    page = os.path.join(run, "replay.html")
    text, data = page_data(page)
    times = data["samples"]["t"]
    series = TimeSeries(os.path.join(run, "time_series.csv"))
    poses = series.poses
    # Samples the page holds exactly (every stride-th row of the CSV).
    picks = [times[len(times) // 8], times[len(times) // 2], times[(7 * len(times)) // 8]]
    # The deck stack: the M600 on the ship at its lever arm (the mount).
    lever_arm = [0, 0, 10.5]
    deck_run = simulate(args.gsp, os.path.join(args.work, "deck"), "--mounting", "deck", "--lever-arm",
                        ",".join(str(v) for v in lever_arm), "--sea-state", "3")
    deck_times = page_data(os.path.join(deck_run, "replay.html"))[1]["samples"]["t"]
    deck_t = deck_times[len(deck_times) // 3]
    deck_series = TimeSeries(os.path.join(deck_run, "time_series.csv"))

    browser = Browser(args.chromium, os.path.join(args.work, "profile"))
    url = "file://" + os.path.abspath(page)
    worst, shots, first_check = 0.0, [], None
    try:
        for i, t in enumerate(picks):
            # The first time by loading the page, the others by changing the URL's #t.
            if i == 0:
                browser.open("%s#t=%r" % (url, t))
            else:
                browser.change_hash("%s#t=%r" % (url, t))
            check = json.loads(browser.evaluate(
                "new Promise(done => { const wait = () => { const c = document.getElementById('gsp-check').textContent;"
                " if (JSON.parse(c).requested_t === %r) done(c); else setTimeout(wait, 20); }; wait(); })" % t, True))
            if not check["exact"] or check["sample_t"] != t:
                fail("at #t=%r the page drew t = %r (exact: %s), not its sample" %
                     (t, check["sample_t"], check["exact"]))
            if not check["webgl"]:
                fail("the page got no WebGL in headless Chromium")
            p1, p2 = poses(t)
            stages = {s["stage"]: s for s in check["stages"]}
            d1 = joint_difference(stages[1], ik_joints(args.gsp, "E1500", p1))
            d2 = joint_difference(stages[2], ik_joints(args.gsp, "M600", p2, base=p1, in_world=True))
            worst = max(worst, d1, d2)
            print("t = %.2f s: the page's joints against gsp ik: stage 1 %.3g m, stage 2 %.3g m" % (t, d1, d2))
            first_check = first_check or check
            if len(shots) < 2:  # two pictures: the blank and frame checks, and that they differ
                shots.append(browser.screenshot())
            problems = browser.problems(url)
            if problems:
                fail("at #t=%r: %s" % (t, "; ".join(problems)))
        deck_url = "file://" + os.path.abspath(os.path.join(deck_run, "replay.html"))
        browser.open("%s#t=%r" % (deck_url, deck_t))
        check = json.loads(browser.evaluate("document.getElementById('gsp-check').textContent"))
        ship, p2 = deck_series.poses(deck_t)
        stages = {s["stage"]: s for s in check["stages"]}
        if list(stages) != [2] or not check["exact"]:
            fail("the deck's page at #t=%r: stages %s, exact %s" % (deck_t, list(stages), check["exact"]))
        d2 = joint_difference(stages[2], ik_joints(args.gsp, "M600", p2, base=ship, mount=lever_arm + [0, 0, 0],
                                                   in_world=True))
        worst = max(worst, d2)
        print("deck, t = %.2f s: the page's joints against gsp ik: %.3g m" % (deck_t, d2))
        problems = browser.problems(deck_url)
        if problems:
            fail("the deck's page: %s" % "; ".join(problems))
        if worst > TOLERANCE:
            fail("the page's joints differ from gsp ik's by %.3g m (> %g m)" % (worst, TOLERANCE))
        # The joint check catches a pose off by 10 um.
        p1, p2 = poses(picks[0])
        off = joint_difference({s["stage"]: s for s in first_check["stages"]}[1],
                               ik_joints(args.gsp, "E1500", [p1[0] + 1e-5] + p1[1:]))
        if off <= TOLERANCE:
            fail("the joint check missed a pose off by 10 um (%.3g m)" % off)

        for t, image in zip(picks, shots):
            problem = scene_problem(scene_box(image))
            if problem:
                fail("the screenshot at t = %r s: %s" % (t, problem))
        changed = pixels_differ(shots[0], shots[1])
        if changed < 50:
            fail("the screenshots at t = %r s and %r s are the same picture (%d pixels differ)" %
                 (picks[0], picks[1], changed))
        print("screenshots of the view at half scale: the scene in %s of %dx%d; %d pixels differ between t = %.2f s "
              "and %.2f s" % (scene_box(shots[1])["box"], shots[1][0], shots[1][1], changed, picks[0], picks[1]))

        if args.fps:
            browser.open(url + "#fps")
            time.sleep(4.5)
            fps = json.loads(browser.evaluate("document.getElementById('gsp-check').textContent")).get("fps")
            print("frames per second while playing (headless Chromium, SwiftShader, this machine): %s" % fps)

        # The blank, console and network checks catch a page that fails them.
        bad = os.path.join(args.work, "bad.html")
        with open(bad, "w") as f:
            f.write('<!DOCTYPE html><html><body style="background:#f4f6f8"><div id="view" style="height:600px"></div>'
                    '<img src="http://127.0.0.1:9/missing.png" style="display:none">'
                    '<script>console.error("a deliberate error")</script></body></html>')
        browser.open("file://" + bad)
        if scene_problem(scene_box(browser.screenshot())) is None:
            fail("the blank check passed a blank page")
        problems = browser.problems("file://" + bad)
        if not any(p.startswith("console error") for p in problems) or not any(
                p.startswith("network request") for p in problems):
            fail("the console and network checks missed the bad page's error and request: %s" % problems)
    finally:
        browser.close()
    print("the replay page passed: joints within %.3g m of gsp ik at %d times and one on the deck (tolerance %g m), "
          "%s bytes, "
          "no console error, no network request; %.1f s" % (worst, len(picks), TOLERANCE, len(text.encode()),
                                                           time.time() - started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
