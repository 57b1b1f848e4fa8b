#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The replay page (interpreter/export/ReplayPage.html) in a real browser.

Drives headless Chromium through chromedriver with the W3C WebDriver protocol
over HTTP (urllib only; no selenium, no pip packages). See README.md here.

  replay_browser_test.py --btsynth CLI --samples DIR --golden DIR --out DIR [--update]

Exit status: 0 all checks passed, 1 a check failed, 77 chromium or
chromedriver missing (CTest's skip), 2 usage.
"""
import argparse
import base64
import json
import os
import re
import random
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
import zlib

CHROMIUM_CANDIDATES = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome']
CHROMEDRIVER_CANDIDATES = ['/usr/bin/chromedriver']
CHROME_ARGS = ['--headless=new', '--no-sandbox', '--disable-gpu', '--window-size=1280,900',
               '--force-device-scale-factor=1', '--hide-scrollbars', '--disable-extensions',
               '--disable-background-networking', '--disable-dev-shm-usage', '--mute-audio',
               '--font-render-hinting=none', '--allow-file-access-from-files']

# The two samples whose pictures and node states are pinned, and the ticks they are looked at.
PINNED = {
    '03_reaction': [0, 45, 130, 260, 442],
    'paper_scenario1': [0, 57, 150, 300],
}
PIXEL_TOLERANCE = 2       # as the snapshot goldens (render/ImageCompare.h): a channel off by more than 2
DIFF_FRACTION = 0.001     # ... on more than 0.1 % of the pixels fails the picture
BIG_READY_LIMIT_MS = 2000

results = []  # (ok, name, detail)


def report(ok, name, detail=''):
    results.append((ok, name, detail))
    print('%s  %s%s' % ('ok  ' if ok else 'FAIL', name, (': ' + detail) if detail else ''), flush=True)
    return ok


# ---------------------------------------------------------------- PNG (pure python)

def png_decode(data):
    """-> (width, height, bytes RGBA). 8-bit RGB/RGBA/gray/gray+alpha, non-interlaced."""
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError('not a PNG')
    pos, idat, w = 8, [], None
    while pos < len(data):
        ln, = struct.unpack('>I', data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + ln]
        pos += 12 + ln
        if kind == b'IHDR':
            w, h, depth, ctype, _, _, interlace = struct.unpack('>IIBBBBB', body)
            if depth != 8 or interlace != 0 or ctype not in (0, 2, 4, 6):
                raise ValueError('unsupported PNG (depth %d, colour type %d, interlace %d)' % (depth, ctype, interlace))
        elif kind == b'IDAT':
            idat.append(body)
        elif kind == b'IEND':
            break
    if w is None:
        raise ValueError('PNG without IHDR')
    bpp = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(b''.join(idat))
    stride = w * bpp
    out = bytearray(h * stride)
    prev = bytearray(stride)
    p = 0
    for y in range(h):
        f = raw[p]
        line = bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        if f == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif f == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif f == 3:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((a + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        elif f != 0:
            raise ValueError('bad PNG filter type %d' % f)
        out[y * stride:(y + 1) * stride] = line
        prev = line
    if bpp == 4:
        return w, h, bytes(out)
    rgba = bytearray(w * h * 4)
    for i in range(w * h):
        if bpp == 3:
            rgba[4 * i:4 * i + 3] = out[3 * i:3 * i + 3]
            rgba[4 * i + 3] = 255
        elif bpp == 1:
            rgba[4 * i:4 * i + 3] = bytes([out[i]]) * 3
            rgba[4 * i + 3] = 255
        else:
            rgba[4 * i:4 * i + 3] = bytes([out[2 * i]]) * 3
            rgba[4 * i + 3] = out[2 * i + 1]
    return w, h, bytes(rgba)


def png_encode(w, h, rgba):
    raw = b''.join(b'\x00' + rgba[y * w * 4:(y + 1) * w * 4] for y in range(h))

    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 6, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))


def png_compare(received_png, golden_path, update):
    """-> (ok, detail). Writes GOLDEN.received.png next to the golden on failure."""
    received_path = golden_path[:-4] + '.received.png'
    if update:
        w, h, px = png_decode(received_png)
        with open(golden_path, 'wb') as f:
            f.write(png_encode(w, h, px))
        if os.path.exists(received_path):
            os.unlink(received_path)
        return True, 'golden written: %s' % golden_path
    if not os.path.exists(golden_path):
        with open(received_path, 'wb') as f:
            f.write(received_png)
        return False, 'no golden %s (run with --update); received picture in %s' % (golden_path, received_path)
    gw, gh, gpx = png_decode(open(golden_path, 'rb').read())
    rw, rh, rpx = png_decode(received_png)
    if (gw, gh) != (rw, rh):
        with open(received_path, 'wb') as f:
            f.write(received_png)
        return False, 'size %dx%d, golden %dx%d; received picture in %s' % (rw, rh, gw, gh, received_path)
    n = gw * gh
    diff = 0
    for i in range(0, 4 * n, 4):
        if (abs(gpx[i] - rpx[i]) > PIXEL_TOLERANCE or abs(gpx[i + 1] - rpx[i + 1]) > PIXEL_TOLERANCE or
                abs(gpx[i + 2] - rpx[i + 2]) > PIXEL_TOLERANCE or abs(gpx[i + 3] - rpx[i + 3]) > PIXEL_TOLERANCE):
            diff += 1
    frac = diff / n if n else 0.0
    if frac > DIFF_FRACTION:
        with open(received_path, 'wb') as f:
            f.write(received_png)
        return False, '%.2f%% of %d pixels differ (limit %.0f%%); received picture in %s' % (
            100 * frac, n, 100 * DIFF_FRACTION, received_path)
    if os.path.exists(received_path):
        os.unlink(received_path)
    return True, '%.3f%% of pixels differ' % (100 * frac)


# ---------------------------------------------------------------- WebDriver (W3C, over HTTP)

class WebDriverError(Exception):
    pass


class Browser:
    def __init__(self, chromedriver, chromium, logdir):
        s = socket.socket()
        s.bind(('127.0.0.1', 0))
        self.port = s.getsockname()[1]
        s.close()
        self.log = open(os.path.join(logdir, 'chromedriver.log'), 'w')
        self.proc = subprocess.Popen([chromedriver, '--port=%d' % self.port], stdout=self.log, stderr=subprocess.STDOUT)
        self.base = 'http://127.0.0.1:%d' % self.port
        deadline = time.time() + 20
        while True:
            try:
                st = self._http('GET', '/status')
                if st.get('value', {}).get('ready', True):
                    break
            except (OSError, WebDriverError):
                pass
            if time.time() > deadline or self.proc.poll() is not None:
                raise WebDriverError('chromedriver did not start (see %s)' % self.log.name)
            time.sleep(0.1)
        caps = {'capabilities': {'alwaysMatch': {
            'browserName': 'chrome',
            'goog:chromeOptions': {'binary': chromium, 'args': CHROME_ARGS},
            'goog:loggingPrefs': {'browser': 'ALL'},
            'timeouts': {'script': 60000, 'pageLoad': 60000},
        }}}
        v = self._http('POST', '/session', caps)['value']
        self.sid = v['sessionId']
        self.cdp_ok = True

    def _http(self, method, path, body=None, timeout=120):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={'Content-Type': 'application/json'})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read().decode() or '{}')
        except urllib.error.HTTPError as e:
            try:
                v = json.loads(e.read().decode()).get('value', {})
                msg = '%s: %s' % (v.get('error'), (v.get('message') or '').split('\n')[0])
            except ValueError:
                msg = str(e)
            raise WebDriverError('%s %s: %s' % (method, path, msg))

    def cmd(self, method, path, body=None):
        return self._http(method, '/session/%s%s' % (self.sid, path), body).get('value')

    def cdp(self, command, params):
        """Chromium's CDP pass-through (a chromedriver extension); None when not there."""
        if not self.cdp_ok:
            return None
        try:
            return self.cmd('POST', '/goog/cdp/execute', {'cmd': command, 'params': params})
        except WebDriverError:
            self.cdp_ok = False
            return None

    def navigate(self, url):
        self.cmd('POST', '/url', {'url': url})

    def js(self, script, *args):
        return self.cmd('POST', '/execute/sync', {'script': script, 'args': list(args)})

    def find(self, css):
        v = self.cmd('POST', '/element', {'using': 'css selector', 'value': css})
        return next(iter(v.values()))

    def click(self, elem):
        self.cmd('POST', '/element/%s/click' % elem, {})

    def send_keys(self, elem, text):
        self.cmd('POST', '/element/%s/value' % elem, {'text': text})

    def screenshot(self, elem):
        return base64.b64decode(self.cmd('GET', '/element/%s/screenshot' % elem))

    def browser_log(self):
        """Console messages since the last call ([] when the endpoint is not there)."""
        for path in ('/se/log', '/log'):
            try:
                return self.cmd('POST', path, {'type': 'browser'}) or []
            except WebDriverError:
                continue
        return []

    def quit(self):
        try:
            self._http('DELETE', '/session/%s' % self.sid, timeout=20)
        except Exception:
            pass
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        self.log.close()


EARLY_HOOK = """
window.__testErrors = [];
window.addEventListener('error', function (e) { window.__testErrors.push(String(e.message) + ' @' + e.lineno); });
window.addEventListener('unhandledrejection', function (e) { window.__testErrors.push('rejection: ' + e.reason); });
"""


def load_page(b, html_path, timeout=30):
    """Navigates to the page and waits for body[data-ready]; -> (ok, info dict)."""
    b.cdp('Page.addScriptToEvaluateOnNewDocument', {'source': EARLY_HOOK})
    b.browser_log()  # drop older messages
    t0 = time.time()
    b.navigate('file://' + os.path.abspath(html_path))
    state = None
    while time.time() - t0 < timeout:
        state = b.js('return document.body ? document.body.dataset.ready || null : null;')
        if state in ('1', 'error'):
            break
        time.sleep(0.02)
    wall_ms = (time.time() - t0) * 1000
    info = b.js("""return {ready: document.body.dataset.ready || null,
        errors: (window.btsynthErrors || []).concat(window.__testErrors || []),
        loadMs: window.btsynthReplay ? window.btsynthReplay.loadMs : null,
        ticks: window.btsynthReplay ? window.btsynthReplay.ticks : null};""")
    info['wall_ms'] = wall_ms
    logs = [e for e in b.browser_log() if e.get('level') in ('SEVERE', 'ERROR')]
    info['errors'] += ['console: ' + e.get('message', '') for e in logs]
    ok = info['ready'] == '1' and not info['errors']
    return ok, info


# ---------------------------------------------------------------- the trace, independently

def read_trace(path):
    lines = []
    with open(path, encoding='utf-8') as f:
        for ln in f:
            ln = ln.strip()
            if not ln:
                continue
            try:
                o = json.loads(ln)
            except ValueError:
                continue
            if isinstance(o, dict) and isinstance(o.get('ev'), str) and isinstance(o.get('t'), (int, float)):
                lines.append(o)
    return lines


def tick_length(trace):
    for o in trace:
        if o['ev'] == 'world':
            t = o.get('tick', 0.1)
            return t if isinstance(t, (int, float)) and t > 0 else 0.1
    return 0.1


def node_states_at(trace, tick):
    """mission -> [status per node id]: the tree/nodes lines with round(t/TICK) <= tick, replayed."""
    T = tick_length(trace)
    states = {}
    for o in trace:
        if round(o['t'] / T) > tick:
            break
        if o['ev'] == 'tree' and isinstance(o.get('nodes'), list):
            states[o['mission']] = ['idle'] * len(o['nodes'])
        elif o['ev'] == 'nodes' and o.get('mission') in states:
            st = states[o['mission']]
            for nid, s in o.get('set', []):
                if 0 <= nid < len(st):
                    st[nid] = s
    return states


def last_tick(trace):
    T = tick_length(trace)
    return max([round(o['t'] / T) for o in trace] + [0])


# ---------------------------------------------------------------- the checks

def run(cmd, cwd, timeout=60):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout, text=True)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return None, '', 'timed out after %d s' % timeout


def make_page(args, repo, script, name, timeout=60, with_winning=False):
    """btsynth --trace-nodes --trace OUT/NAME.jsonl SCRIPT, then the page: with_winning,
    the session's own `export replay "OUT/NAME.html" with winning M` (M: the script's first
    mission), else btsynth --replay OUT/NAME.jsonl -o OUT/NAME.html.
    -> (trace path, html path, None) or (None, None, why)."""
    trace = os.path.join(args.out, name + '.jsonl')
    html = os.path.join(args.out, name + '.html')
    for p in (trace, html):
        if os.path.exists(p):
            os.unlink(p)
    cmd = [args.btsynth, '--trace-nodes', '--trace', trace, script]
    if with_winning:
        with open(script, encoding='utf-8') as f:
            m = re.search(r'^\s*mission\s+([A-Za-z_][A-Za-z0-9_]*)\s*:', f.read(), re.M)
        if not m:
            return None, None, 'no mission in ' + script
        cmd += ['-e', 'export replay "%s" with winning %s' % (html, m.group(1))]
    rc, out, err = run(cmd, repo, timeout)
    if rc is None:
        return None, None, err
    if not os.path.exists(trace) or os.path.getsize(trace) == 0:
        return None, None, 'no trace (exit %s): %s' % (rc, (err.strip().split('\n') or [''])[-1][:200])
    if with_winning:
        if rc != 0 or not os.path.exists(html):
            return trace, None, 'export replay failed (exit %s): %s' % (rc, err.strip()[:300])
        return trace, html, None
    rc2, out2, err2 = run([args.btsynth, '--replay', trace, '-o', html], repo, timeout)
    if rc2 != 0 or not os.path.exists(html):
        return trace, None, '--replay failed (exit %s): %s' % (rc2, err2.strip()[:300])
    return trace, html, None


def page_state(b):
    wait_frame(b)
    return b.js("""return {value: document.getElementById('scrubber').value,
        time: document.getElementById('time').textContent,
        play: document.getElementById('play').textContent,
        current: (function () { var c = document.querySelector('#events li.current'); return c ? c.getAttribute('data-t') : null; })(),
        pastMax: (function () { var a = document.querySelectorAll('#events li.past'); return a.length ? a[a.length - 1].getAttribute('data-t') : null; })(),
        nodes: Array.prototype.map.call(document.querySelectorAll('g.bt-node'), function (g) {
          return [g.getAttribute('data-mission'), +g.getAttribute('data-node-id'), g.getAttribute('data-status')]; })};""")


def wait_frame(b):
    """Returns after the page has drawn two more frames."""
    b.cmd('POST', '/execute/async', {'script': 'var d = arguments[arguments.length - 1]; '
          'requestAnimationFrame(function () { requestAnimationFrame(function () { d(1); }); });', 'args': []})


def go_to_tick(b, tick):
    """Moves the scrubber through the page's controls: the Home key, then right arrows, sent to the range."""
    scr = b.find('#scrubber')
    b.send_keys(scr, '\ue011' + '\ue014' * tick)  # Home, then ArrowRight x tick
    wait_frame(b)
    return page_state(b)


def check_controls(b, name, trace):
    """Buttons, keyboard and the event list, at a few places."""
    T = tick_length(trace)
    last = last_tick(trace)
    st = go_to_tick(b, min(10, last))
    want = min(10, last)
    ok = st['value'] == str(want) and st['time'] == 't = %.1f s' % (want * T)
    fwd = b.find('#step-forward')
    b.click(fwd)
    b.click(fwd)
    st2 = page_state(b)
    ok = ok and st2['value'] == str(min(want + 2, last))
    b.click(b.find('#step-back'))
    st3 = page_state(b)
    ok = ok and st3['value'] == str(max(0, min(want + 2, last) - 1))
    detail = 'scrubber %s -> %s -> %s, time %r' % (st['value'], st2['value'], st3['value'], st['time'])
    # the current event is the last one at or before the time
    ev_ts = b.js("return Array.prototype.map.call(document.querySelectorAll('#events li'), function (l) { return l.getAttribute('data-t'); });")
    cur_t = int(st3['value'])
    before = [t for t in ev_ts if round(float(t) / T) <= cur_t]
    ok = ok and (st3['current'] == (before[-1] if before else None))
    # clicking an event moves the scrubber to its time
    if ev_ts:
        pick = len(ev_ts) // 2
        li = b.cmd('POST', '/elements', {'using': 'css selector', 'value': '#events li'})[pick]
        b.js('arguments[0].scrollIntoView({block: "center"});', li)
        b.click(next(iter(li.values())))
        st4 = page_state(b)
        ok = ok and st4['value'] == str(round(float(ev_ts[pick]) / T))
        detail += ', event %d at %s s -> scrubber %s' % (pick, ev_ts[pick], st4['value'])
    # play runs and pauses; space toggles it too
    if last > 0:
        b.send_keys(b.find('#scrubber'), '\ue011')
        b.click(b.find('#play'))
        time.sleep(0.4)
        st5 = page_state(b)
        b.click(b.find('#play'))
        st6 = page_state(b)
        played = st5['play'] == 'Pause' and st6['play'] == 'Play' and int(st6['value']) > 0
        b.send_keys(b.find('#scrubber'), ' ')
        time.sleep(0.2)
        st7 = page_state(b)
        b.send_keys(b.find('#scrubber'), ' ')
        st8 = page_state(b)
        spaced = st7['play'] == 'Pause' and st8['play'] == 'Play'
        ok = ok and played and spaced
        detail += ', play %s/%s at tick %s, space %s/%s' % (st5['play'], st6['play'], st6['value'], st7['play'], st8['play'])
    return report(ok, '%s: controls' % name, detail)


def check_pinned(b, args, name, trace):
    T = tick_length(trace)
    last = last_tick(trace)
    for tick in PINNED[name]:
        tick = min(tick, last)
        st = go_to_tick(b, tick)
        pos_ok = st['value'] == str(tick) and st['time'] == 't = %.1f s' % (tick * T)
        report(pos_ok, '%s @%d: scrubber' % (name, tick), 'value %s, %r' % (st['value'], st['time']))
        # node states: the DOM against the trace
        bad, nn, want = node_mismatches(st['nodes'], trace, tick)
        report(not bad and (nn > 0 or tick == 0 or not any(o['ev'] == 'tree' for o in trace)),
               '%s @%d: node states' % (name, tick),
               '; '.join(bad[:5]) if bad else '%d nodes of %d trees match the trace' % (nn, len(want)))
        # pictures
        b.js("document.getElementById('world').scrollIntoView({block: 'center'});")
        ok, det = png_compare(b.screenshot(b.find('#world')), os.path.join(args.golden, '%s.%d.world.png' % (name, tick)), args.update)
        report(ok, '%s @%d: world picture' % (name, tick), det)
        blocks = b.js("return Array.prototype.map.call(document.querySelectorAll('#trees .tree-block'), function (d) { return d.getAttribute('data-mission'); });")
        if not blocks:
            ok, det = png_compare(b.screenshot(b.find('#trees')), os.path.join(args.golden, '%s.%d.trees.png' % (name, tick)), args.update)
            report(ok, '%s @%d: tree panel picture' % (name, tick), det)
        for i, m in enumerate(blocks):
            elems = b.cmd('POST', '/elements', {'using': 'css selector', 'value': '#trees .tree-block .tree-scroll'})
            e = elems[i]
            b.js('arguments[0].scrollIntoView({block: "center"});', e)
            ok, det = png_compare(b.screenshot(next(iter(e.values()))),
                                  os.path.join(args.golden, '%s.%d.tree-%s.png' % (name, tick, m)), args.update)
            report(ok, '%s @%d: tree %s picture' % (name, tick, m), det)
    # the winning set drawing once (when the page has one)
    has_win = b.js("return !document.getElementById('show-winning').disabled;")
    if has_win:
        go_to_tick(b, 0)
        b.js('window.scrollTo(0, 0);')
        b.click(b.find('#show-winning'))
        wait_frame(b)
        b.js("document.getElementById('world').scrollIntoView({block: 'center'});")
        ok, det = png_compare(b.screenshot(b.find('#world')), os.path.join(args.golden, '%s.winning.world.png' % name), args.update)
        report(ok, '%s: winning set picture' % name, det)
        b.js('window.scrollTo(0, 0);')
        b.click(b.find('#show-winning'))


def big_world_script(path):
    rnd = random.Random(1000)
    lines = ['# generated by replay_browser_test.py: a 1000 by 1000 world', 'world 1000 by 1000']
    cells = set()
    while len(cells) < 400:
        r, c = rnd.randint(2, 999), rnd.randint(2, 999)
        cells.add((r, c))
    for r, c in sorted(cells):
        lines.append('obstacle (%d,%d)' % (r, c))
    lines += ['region A = (100,100)..(140,180)', 'region B = (600,50)..(700,90)', 'region C = (300,700)..(320,990)',
              'region T = (1000,1000)', 'robot R at (1,1)', 'action MoveTo(p) pre - eff at(R, p)',
              'mission m: F T', 'run']
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def hostile_script(path):
    # strings that would end the data's script element if the page's data were not escaped
    lines = ['world 3 by 4', 'region goal = (3,4)', 'robot R at (1,1)',
             'fact "</script><script>window.__pwned=1</script>"', 'fact "<!--<script>"',
             'action MoveTo(p) pre - eff at(R, p)', 'mission m: F at(R, goal)', 'run']
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def write_jsonl(path, lines):
    with open(path, 'w', encoding='utf-8') as f:
        for o in lines:
            f.write(json.dumps(o, separators=(',', ':'), ensure_ascii=False) + '\n')


def replay_page(args, trace_path, name):
    html = os.path.join(args.out, name + '.html')
    if os.path.exists(html):
        os.unlink(html)
    rc, out, err = run([args.btsynth, '--replay', trace_path, '-o', html], os.path.dirname(args.samples))
    return html if rc == 0 and os.path.exists(html) else None, 'exit %s: %s' % (rc, err.strip()[:300])


def huge_trace(path):
    """1000 by 1000, 10^5 obstacles, a walk of 10^4 ticks, a tree of 300 nodes with a nodes line every tick."""
    rnd = random.Random(5)
    blocked = set()
    while len(blocked) < 100000:
        r, c = rnd.randint(2, 1000), rnd.randint(1, 1000)
        blocked.add((r, c))
    world = {'t': 0.0, 'ev': 'world', 'rows': 1000, 'cols': 1000, 'cell': 1.0, 'moves': 4,
             'blocked': [list(x) for x in sorted(blocked)],
             'regions': {'T': [[1, 1000]], 'Z': [[r, c] for r in range(400, 420) for c in range(10, 200)]},
             'slippery': [[r, c] for r in range(2, 40) for c in range(500, 540) if (r, c) not in blocked],
             'tick': 0.1, 'inputs': [], 'robots': [{'name': 'R', 'radius': 0.3, 'speed': 1.0}]}
    lines = [world, {'t': 0.0, 'ev': 'cell', 'robot': 'R', 'cell': [1, 1]},
             {'t': 0.0, 'ev': 'mission', 'name': 'm', 'formula': 'F at(R, T)', 'status': 'synthesized', 'bt_nodes': 300},
             {'t': 0.0, 'ev': 'winning', 'mission': 'm', 'cells': 900000, 'realizable': True}]
    nodes = [{'id': 0, 'kind': 'ReactiveSequence', 'label': '', 'parent': -1}]
    while len(nodes) < 300:
        i = len(nodes)
        par = rnd.choice([n['id'] for n in nodes if n['kind'] in ('ReactiveSequence', 'Fallback', 'Sequence')])
        kind = rnd.choice(['Sequence', 'Fallback', 'Condition', 'Action', 'Action'])
        nodes.append({'id': i, 'kind': kind, 'label': '' if kind in ('Sequence', 'Fallback') else 'X%d(p%d)' % (i, i), 'parent': par})
    # ids must be in preorder: renumber by a preorder walk
    kids = {n['id']: [] for n in nodes}
    for n in nodes[1:]:
        kids[n['parent']].append(n['id'])
    order, stack = [], [0]
    while stack:
        v = stack.pop()
        order.append(v)
        stack.extend(reversed(kids[v]))
    new = {old: i for i, old in enumerate(order)}
    nodes = [{'id': new[o], 'kind': nodes[o]['kind'], 'label': nodes[o]['label'],
              'parent': new[nodes[o]['parent']] if nodes[o]['parent'] >= 0 else -1} for o in order]
    lines.append({'t': 0.0, 'ev': 'tree', 'mission': 'm', 'nodes': nodes})
    lines.append({'t': 0.0, 'ev': 'start', 'mission': 'm'})
    lines.append({'t': 0.0, 'ev': 'action', 'robot': 'R', 'action': 'MoveTo(T)', 'status': 'start'})
    sts = ['idle', 'running', 'success', 'failure']
    col = 1
    for k in range(0, 9991):
        t = k / 10
        lines.append({'t': t, 'ev': 'nodes', 'mission': 'm',
                      'set': [[rnd.randrange(300), rnd.choice(sts)] for _ in range(rnd.randint(1, 6))]})
        if k % 10 == 0 and col < 1000:
            if k:
                lines.append({'t': t, 'ev': 'cell', 'robot': 'R', 'cell': [1, col]})
            lines.append({'t': t, 'ev': 'move', 'robot': 'R', 'from': [1, col], 'to': [1, col + 1], 'intended': [1, col + 1]})
            col += 1
    lines.append({'t': 999.0, 'ev': 'cell', 'robot': 'R', 'cell': [1, 1000]})
    lines.append({'t': 999.0, 'ev': 'action', 'robot': 'R', 'action': 'MoveTo(T)', 'status': 'success'})
    lines.append({'t': 999.0, 'ev': 'done', 'mission': 'm', 'cycles': 0})
    lines.append({'t': 999.1, 'ev': 'end', 'reason': 'done', 'ticks': 9991})
    write_jsonl(path, lines)


def node_mismatches(page_nodes, trace, tick):
    """The page's [mission, id, status] triples against the trace's states at tick:
    -> (what differs, nodes in the trace's trees, those states by mission)."""
    want = node_states_at(trace, tick)
    got = {}
    for m, nid, s in page_nodes:
        got.setdefault(m, {})[nid] = s
    bad = []
    for m, sts in want.items():
        g = got.get(m, {})
        if len(g) != len(sts):
            bad.append('%s: %d nodes drawn, %d in the tree' % (m, len(g), len(sts)))
            continue
        for i, s in enumerate(sts):
            if g.get(i) != s:
                bad.append('%s node %d: page %s, trace %s' % (m, i, g.get(i), s))
    for m in got:
        if m not in want:
            bad.append('%s: drawn but has no tree at this tick' % m)
    return bad, sum(len(v) for v in want.values()), want


def check_node_dom(b, trace, tick):
    bad, nn, _ = node_mismatches(page_state(b)['nodes'], trace, tick)
    return bad, nn


def check_edges(b, args, repo):
    """Traces at the edges: empty, a world line only, unknown kinds, no tree lines, and a huge one."""
    # empty
    p = os.path.join(args.out, 'edge_empty.jsonl')
    write_jsonl(p, [])
    html, why = replay_page(args, p, 'edge_empty')
    if html:
        ok, info = load_page(b, html)
        txt = b.js("return document.getElementById('messages').textContent + ' ' + document.getElementById('events-wrap').textContent;")
        report(ok and 'empty' in txt, 'edge: empty trace', 'ready %s, says %r%s' % (
            info['ready'], txt.strip()[:60], ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
    else:
        report(False, 'edge: empty trace', '--replay ' + why)
    # a world line only
    p = os.path.join(args.out, 'edge_world_only.jsonl')
    write_jsonl(p, [{'t': 0.0, 'ev': 'world', 'rows': 3, 'cols': 4, 'cell': 1.0, 'moves': 4, 'blocked': [[2, 2]],
                     'regions': {'A': [[1, 4]]}, 'slippery': [[3, 1]], 'tick': 0.1, 'inputs': [], 'robots': []}])
    html, why = replay_page(args, p, 'edge_world_only')
    if html:
        ok, info = load_page(b, html)
        report(ok and info['ticks'] == 0, 'edge: a world line only', 'ready %s, %s ticks%s' % (
            info['ready'], info['ticks'], ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
    else:
        report(False, 'edge: a world line only', '--replay ' + why)
    # a sample without --trace-nodes, with kinds and fields this page does not know
    p = os.path.join(args.out, 'edge_plain.jsonl')
    rc, out, err = run([args.btsynth, '--trace', p, os.path.join(args.samples, '03_reaction.bts')], repo)
    if os.path.exists(p) and os.path.getsize(p):
        lines = read_trace(p)
        known = len(lines)
        mixed = []
        for i, o in enumerate(lines):
            o = dict(o)
            o['future_field'] = {'a': [1, 2, {'b': None}]}
            mixed.append(o)
            if i % 7 == 3:
                mixed.append({'t': o['t'], 'ev': 'future_kind_%d' % i, 'payload': [i, 'x', True]})
        write_jsonl(p, mixed)
        html, why = replay_page(args, p, 'edge_plain')
        if html:
            ok, info = load_page(b, html)
            note = b.js("var n = document.getElementById('no-trees'); return n ? n.textContent : '';")
            listed = b.js("return Array.prototype.map.call(document.querySelectorAll('#events li'), function (l) { return l.getAttribute('data-ev'); });")
            unknown = [e for e in listed if e.startswith('future_kind')]
            report(ok and '--trace-nodes' in note and not unknown and len(listed) > 0,
                   'edge: no tree lines, unknown kinds and fields',
                   'ready %s, %d of %d known lines listed, %d unknown listed, tree panel: %r%s' % (
                       info['ready'], len(listed), known, len(unknown), note[:50],
                       ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
        else:
            report(False, 'edge: no tree lines, unknown kinds and fields', '--replay ' + why)
    else:
        print('skip  edge: no tree lines: the sample gave no trace: %s' % err.strip()[:200])
    # huge: 10^5 obstacles, 10^4 ticks, 300 nodes
    p = os.path.join(args.out, 'edge_huge.jsonl')
    huge_trace(p)
    html, why = replay_page(args, p, 'edge_huge')
    if not html:
        report(False, 'edge: 10^5 obstacles, 10^4 ticks', '--replay ' + why)
        return
    ok, info = load_page(b, html)
    fast = info['loadMs'] is not None and info['loadMs'] < BIG_READY_LIMIT_MS and info['wall_ms'] < BIG_READY_LIMIT_MS
    report(ok and fast, 'edge: 10^5 obstacles, 10^4 ticks, 300 nodes: ready in under %d ms' % BIG_READY_LIMIT_MS,
           'loadMs %s, wall %.0f ms, %s ticks, page %.1f MB%s' % (info['loadMs'], info['wall_ms'], info['ticks'],
                                                                  os.path.getsize(html) / 1e6,
                                                                  ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
    if not ok:
        return
    trace = read_trace(p)
    last = last_tick(trace)
    scr = b.find('#scrubber')
    timings = []
    for keys, want in (('\ue010', last), ('\ue011' + '\ue014' * 1234, 1234), ('\ue012' * 34, 1200)):
        t0 = time.time()
        b.send_keys(scr, keys)
        wait_frame(b)
        timings.append((time.time() - t0) * 1000)
        bad, n = check_node_dom(b, trace, want)
        v = page_state(b)['value']
        report(not bad and v == str(want), 'edge huge: tick %d, node states' % want,
               '; '.join(bad[:3]) if bad else 'scrubber %s, %d nodes match, keys+frame %.0f ms' % (v, n, timings[-1]))
    # one step over a long range: a frame must stay cheap (the press of End, Home)
    t0 = time.time()
    for _ in range(5):
        b.send_keys(scr, '\ue010')
        wait_frame(b)
        b.send_keys(scr, '\ue011')
        wait_frame(b)
    per = (time.time() - t0) * 100
    report(per < 300, 'edge huge: jump start <-> end', '%.0f ms a jump (keys, frame and WebDriver round trips)' % per)
    # zoom with the wheel and pan by dragging, through WebDriver actions
    cv = b.find('#world')
    before = b.js("return document.getElementById('zoom-label').textContent;")
    origin = {'element-6066-11e4-a52e-4f735466cecf': cv}
    t0 = time.time()
    b.cmd('POST', '/actions', {'actions': [{'type': 'wheel', 'id': 'wheel', 'actions': [
        {'type': 'scroll', 'x': 0, 'y': 0, 'deltaX': 0, 'deltaY': -1500, 'origin': origin}]}]})
    wait_frame(b)
    zoomed = b.js("return document.getElementById('zoom-label').textContent;")
    b.cmd('POST', '/actions', {'actions': [{'type': 'pointer', 'id': 'mouse', 'parameters': {'pointerType': 'mouse'}, 'actions': [
        {'type': 'pointerMove', 'x': 0, 'y': 0, 'origin': origin}, {'type': 'pointerDown', 'button': 0},
        {'type': 'pointerMove', 'x': 120, 'y': 80, 'origin': origin, 'duration': 100}, {'type': 'pointerUp', 'button': 0}]}]})
    b.cmd('DELETE', '/actions')
    wait_frame(b)
    ms = (time.time() - t0) * 1000
    errs = b.js('return (window.btsynthErrors || []).concat(window.__testErrors || []);')
    report(zoomed != before and not errs, 'edge huge: wheel zoom and drag pan', '%s -> %s, %.0f ms%s' % (
        before, zoomed, ms, ', errors: ' + ' | '.join(errs[:3]) if errs else ''))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--btsynth', required=True)
    ap.add_argument('--samples', required=True)
    ap.add_argument('--golden', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--update', action='store_true', help='rewrite the golden pictures')
    ap.add_argument('--only', help='only the samples whose name contains this (for debugging)')
    args = ap.parse_args()

    # BTSYNTH_CHROMIUM / BTSYNTH_CHROMEDRIVER name other binaries (a path that is not there: the test skips)
    if os.environ.get('BTSYNTH_CHROMIUM'):
        chromium = os.environ['BTSYNTH_CHROMIUM'] if os.access(os.environ['BTSYNTH_CHROMIUM'], os.X_OK) else None
    else:
        chromium = next((p for p in CHROMIUM_CANDIDATES if os.access(p, os.X_OK)), None) or shutil.which('chromium')
    if os.environ.get('BTSYNTH_CHROMEDRIVER'):
        chromedriver = os.environ['BTSYNTH_CHROMEDRIVER'] if os.access(os.environ['BTSYNTH_CHROMEDRIVER'], os.X_OK) else None
    else:
        chromedriver = next((p for p in CHROMEDRIVER_CANDIDATES if os.access(p, os.X_OK)), None) or shutil.which('chromedriver')
    if not chromium or not chromedriver:
        print('skipped: %s not found (install chromium and chromium-driver)' %
              ' and '.join(n for n, p in (('chromium', chromium), ('chromedriver', chromedriver)) if not p))
        return 77
    if not os.access(args.btsynth, os.X_OK):
        print('FAIL  the CLI %s is not an executable' % args.btsynth)
        return 1
    args.btsynth = os.path.abspath(args.btsynth)
    args.samples = os.path.abspath(args.samples)
    args.golden = os.path.abspath(args.golden)
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.golden, exist_ok=True)
    repo = os.path.dirname(args.samples)

    try:
        b = Browser(chromedriver, chromium, args.out)
    except (WebDriverError, OSError) as e:
        print('FAIL  could not start the browser: %s' % e)
        return 1
    try:
        # 1. every sample
        names = sorted(f[:-4] for f in os.listdir(args.samples) if f.endswith('.bts'))
        if args.only:
            names = [n for n in names if args.only in n]
        pages = {}
        for name in names:
            trace_path, html, why = make_page(args, repo, os.path.join(args.samples, name + '.bts'), name,
                                              with_winning=name in PINNED)
            if why and trace_path is None:
                print('skip  %s: %s' % (name, why))
                if name in PINNED:
                    report(False, '%s: pinned sample has no trace' % name, why)
                continue
            if not html:
                report(False, '%s: page' % name, why)
                continue
            ok, info = load_page(b, html)
            trace = read_trace(trace_path)
            ok = ok and info['ticks'] == last_tick(trace)
            report(ok, '%s: page loads' % name, 'ready %s in %s ms (wall %.0f ms), %s ticks%s' % (
                info['ready'], info['loadMs'], info['wall_ms'], info['ticks'],
                ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
            if ok:
                pages[name] = (html, trace)
        # 2. the pinned samples: controls, node states and pictures
        for name in PINNED:
            if name not in pages:
                if not args.only:
                    report(False, '%s: pinned sample' % name, 'no page (see above)')
                continue
            html, trace = pages[name]
            load_page(b, html)
            check_pinned(b, args, name, trace)
            load_page(b, html)
            check_controls(b, name, trace)
            ok, info = True, None
            errs = b.js('return (window.btsynthErrors || []).concat(window.__testErrors || []);')
            report(not errs, '%s: no script errors while driven' % name, ' | '.join(errs[:3]))
        if not args.only:
            # 3. a 1000 by 1000 world
            script = os.path.join(args.out, 'big_world.bts')
            big_world_script(script)
            trace_path, html, why = make_page(args, repo, script, 'big_world', timeout=300)
            if not html:
                report(False, 'big world: page', why)
            else:
                ok, info = load_page(b, html)
                fast = info['loadMs'] is not None and info['loadMs'] < BIG_READY_LIMIT_MS and info['wall_ms'] < BIG_READY_LIMIT_MS
                report(ok and fast, 'big world: 1000x1000 ready in under %d ms' % BIG_READY_LIMIT_MS,
                       'loadMs %s, wall %.0f ms, %s ticks, page %.1f MB%s' % (
                           info['loadMs'], info['wall_ms'], info['ticks'], os.path.getsize(html) / 1e6,
                           ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
                if ok:
                    trace = read_trace(trace_path)
                    t0 = time.time()
                    st = go_to_tick(b, 0)
                    b.send_keys(b.find('#scrubber'), '\ue010')  # End
                    wait_frame(b)
                    st = page_state(b)
                    ms = (time.time() - t0) * 1000
                    report(st['value'] == str(last_tick(trace)) and ms < 2000, 'big world: scrub to the end',
                           'tick %s in %.0f ms' % (st['value'], ms))
            # 4. traces at the edges
            check_edges(b, args, repo)
            # 5. strings that must not break the page
            script = os.path.join(args.out, 'hostile_strings.bts')
            hostile_script(script)
            trace_path, html, why = make_page(args, repo, script, 'hostile_strings')
            if not html:
                print('skip  hostile strings: %s' % why)
            else:
                ok, info = load_page(b, html)
                pwned = b.js('return !!window.__pwned;')
                n = b.js("return document.querySelectorAll('#events li').length;")
                report(ok and not pwned and n > 0, 'hostile strings: data stays data',
                       'ready %s, %d events, injected script ran: %s%s' % (info['ready'], n, pwned,
                       ', errors: ' + ' | '.join(info['errors'][:3]) if info['errors'] else ''))
    except WebDriverError as e:
        report(False, 'webdriver', str(e))
    finally:
        b.quit()
    failed = [r for r in results if not r[0]]
    print('%d checks, %d failed' % (len(results), len(failed)))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
