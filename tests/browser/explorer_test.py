# SPDX-License-Identifier: LGPL-3.0-or-later
"""The explorer page of `ponyx serve` in a real browser: headless Chromium
(Debian's), driven over the Chrome DevTools protocol (python3-websocket).

Loads the page, drags the fast robot of Example 4.2 with mouse events,
checks that the certified T and case shown are what `ponyx solve` says for
the robot's new position, measures the drag-to-redraw latency and keeps a
screenshot (OUT_DIR/explorer.png).

    explorer_test.py PONYX OUT_DIR        exit 0 pass, 1 fail, 77 skipped
"""
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def main():
    ponyx, out_dir = sys.argv[1], sys.argv[2]
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    try:
        import websocket  # noqa: F401  (python3-websocket)
    except ImportError:
        print("explorer_test: SKIPPED: python3-websocket is not installed")
        return SKIP
    if not chromium:
        print("explorer_test: SKIPPED: chromium is not installed")
        return SKIP
    os.makedirs(out_dir, exist_ok=True)
    server = subprocess.Popen([ponyx, "serve", "--port", "0"], stderr=subprocess.PIPE, text=True)
    browser = None
    profile = tempfile.mkdtemp(prefix="ponyx-chromium-")
    try:
        line = server.stderr.readline()
        port = int(line.rsplit(":", 1)[1].strip(" /\n"))
        base = f"http://127.0.0.1:{port}/"
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            devtools = s.getsockname()[1]
        browser = subprocess.Popen([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                                    f"--remote-debugging-port={devtools}", f"--user-data-dir={profile}",
                                    "--window-size=1200,800", "about:blank"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        page = None
        for _ in range(100):
            try:
                targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{devtools}/json/list", timeout=1))
                page = next(t for t in targets if t["type"] == "page")
                break
            except Exception:
                time.sleep(0.1)
        if page is None:
            print("explorer_test: FAIL: chromium's DevTools did not answer")
            return 1
        return drive(page["webSocketDebuggerUrl"], base, ponyx, out_dir)
    finally:
        if browser:
            browser.kill()
            browser.wait()
        server.kill()
        server.wait()
        shutil.rmtree(profile, ignore_errors=True)


def drive(ws_url, base, ponyx, out_dir):
    import websocket
    ws = websocket.create_connection(ws_url, timeout=30)
    ids = iter(range(1, 1 << 30))

    def call(method, **params):
        i = next(ids)
        ws.send(json.dumps({"id": i, "method": method, "params": params}))
        while True:
            m = json.loads(ws.recv())
            if m.get("id") == i:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})

    def js(expr):
        r = call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expr}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def settled(previous=None, timeout=10):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            state = js("JSON.stringify({busy: inFlight || pending, lower: $('answer').dataset.lower || null,"
                       " case: $('answer').dataset.case || null, error: $('error').textContent})")
            state = json.loads(state)
            if not state["busy"] and state["lower"] and state["lower"] != previous:
                return state
            time.sleep(0.05)
        raise RuntimeError("the page did not show an answer in time: %r" % state)

    call("Page.enable")
    call("Page.navigate", url=base)
    end = time.monotonic() + 10
    while js("typeof inFlight === 'undefined' || document.readyState !== 'complete'"):
        if time.monotonic() > end:
            raise RuntimeError("the page did not load")
        time.sleep(0.05)
    first = settled()
    drawn = js("[document.querySelectorAll('.boundary-F').length, document.querySelectorAll('.ellipse').length]")
    if drawn != [1, 1]:
        raise RuntimeError(f"the boundary of F and the tangent ellipse are not drawn: {drawn}")
    expected_first = cli_solve(ponyx, json.loads(js("JSON.stringify(inst)")))
    check(first, expected_first, "on load")

    # Drag the fast robot (a circle with data-id="fast") up and left, in steps.
    box = json.loads(js("JSON.stringify(document.querySelector('circle[data-id=\"fast\"]').getBoundingClientRect())"))
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
    for k in range(1, 11):
        call("Input.dispatchMouseEvent", type="mouseMoved", x=x - 12 * k, y=y - 20 * k, button="left")
        time.sleep(0.03)
    call("Input.dispatchMouseEvent", type="mouseReleased", x=x - 120, y=y - 200, button="left", clickCount=1)
    after = settled(previous=first["lower"])
    instance = json.loads(js("JSON.stringify(inst)"))
    moved = next(r for r in instance["robots"] if r["id"] == "fast")["position"]
    if moved == ["1.414213562373095048801688724209698", "0"]:
        print("explorer_test: FAIL: the drag did not move the robot")
        return 1
    expected = cli_solve(ponyx, instance)
    check(after, expected, "after the drag")
    latency = js("$('latency').textContent")
    import base64
    shot = call("Page.captureScreenshot", format="png")["data"]
    with open(os.path.join(out_dir, "explorer.png"), "wb") as f:
        f.write(base64.b64decode(shot))

    # The paper-style picture (the picture of ponyx plot) downloaded as SVG
    # and PNG: the files must be what /plot draws for the instance shown.
    downloads = os.path.join(out_dir, "downloads")
    shutil.rmtree(downloads, ignore_errors=True)
    os.makedirs(downloads)
    call("Browser.setDownloadBehavior", behavior="allow", downloadPath=downloads)
    js("$('papersvg').click(); $('paperpng').click()")
    paper_svg, paper_png = os.path.join(downloads, "ponyx-paper.svg"), os.path.join(downloads, "ponyx-paper.png")
    end = time.monotonic() + 10
    while not (os.path.exists(paper_svg) and os.path.exists(paper_png)) or \
            any(f.endswith(".crdownload") for f in os.listdir(downloads)):
        if time.monotonic() > end:
            raise RuntimeError(f"the paper-style downloads did not arrive: {os.listdir(downloads)}")
        time.sleep(0.1)
    time.sleep(0.2)
    plot = subprocess.run([ponyx, "plot", "-", "-o", "-"], input=json.dumps(instance), capture_output=True,
                          text=True, check=True).stdout
    with open(paper_svg, encoding="utf-8") as f:
        if f.read() != plot:
            raise RuntimeError("the paper-style SVG download is not what ponyx plot draws")
    with open(paper_png, "rb") as f:
        png = f.read()
    if not png.startswith(b"\x89PNG") or len(png) < 2000:
        raise RuntimeError(f"the paper-style PNG download is no picture ({len(png)} bytes)")

    # Eight robots (the page's "add a robot" button), method exact: drag one
    # and check again; the latency is measured for this size too.
    for _ in range(6):
        js("$('add').click()")
        settled(previous="none")
    js("$('method').value = 'exact'; $('method').onchange()")
    before = settled(previous="none")
    box = json.loads(js("JSON.stringify(document.querySelector('circle[data-id=\"r4\"]').getBoundingClientRect())"))
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
    for k in range(1, 6):
        call("Input.dispatchMouseEvent", type="mouseMoved", x=x + 15 * k, y=y + 10 * k, button="left")
        time.sleep(0.05)
    call("Input.dispatchMouseEvent", type="mouseReleased", x=x + 75, y=y + 50, button="left", clickCount=1)
    time.sleep(0.3)
    eight = settled(previous="none")
    instance8 = json.loads(js("JSON.stringify(inst)"))
    if len(instance8["robots"]) != 8:
        raise RuntimeError(f"expected 8 robots on the page, got {len(instance8['robots'])}")
    expected8 = json.loads(subprocess.run([ponyx, "solve", "-", "--method", "exact", "--algebraic", "none"],
                                          input=json.dumps(instance8), capture_output=True, text=True,
                                          check=True).stdout)
    check(eight, expected8, "8 robots after a drag")
    latency8 = js("$('latency').textContent")
    print(f"explorer_test: ok: on load {first['case']} T >= {first['lower']}; after dragging fast to {moved}: "
          f"{after['case']} T >= {after['lower']} (as ponyx solve); drag-to-redraw latency {latency} (2 robots), "
          f"{latency8} (8 robots, exact: {eight['case']}); screenshot {os.path.join(out_dir, 'explorer.png')}")
    ws.close()
    return 0


def cli_solve(ponyx, instance):
    p = subprocess.run([ponyx, "solve", "-", "--algebraic", "none"], input=json.dumps(instance),
                       capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def check(shown, expected, when):
    if shown["error"]:
        raise RuntimeError(f"{when}: the page shows an error: {shown['error']}")
    if shown["lower"] != expected["delivery_time"]["lower"] or shown["case"] != expected["case"]:
        raise RuntimeError(f"{when}: the page shows {shown}, ponyx solve says "
                           f"{expected['case']} {expected['delivery_time']['lower']}")


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as e:
        print(f"explorer_test: FAIL: {e}")
        sys.exit(1)
