// The trial viewer and the study report in a real browser: headless chromium driven through the
// DevTools protocol over a WebSocket client of its own (node's net module; node 18 has no
// WebSocket and node 20 only behind a flag), so node >= 18 and chromium are all it needs.
//
//   node tests/view/browser_test.mjs --wearlab BUILD/src/cli/wearlab \
//     --tmp DIR [--chromium /usr/bin/chromium] [--screenshot docs/img/viewer.png]
//
// Writes a two-lap trial's viewer page (wearlab trial --html) and a tiny study's report with its
// best trials' pages (wearlab study, plot, report --trials), then checks in chromium that: each
// page loads with no console error or exception; the 3-D canvas draws a non-blank frame; moving
// the scrubber moves the robot (the canvas's pixels change); the report shows every figure and
// its links reach pages that exist. Prints the viewer page's size and its time to the first
// drawn frame (the best of two loads). Exit 0: passed; 1: failed; 77: skipped (no chromium).

import { spawn, execFileSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const SKIP = 77;
const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const chromium = args.chromium || '/usr/bin/chromium';
const wearlab = args.wearlab;
const tmp = path.resolve(args.tmp || 'browser-test-tmp');

if (!fs.existsSync(chromium)) {
  console.log('SKIP: no chromium at ' + chromium + ' (apt-get install chromium; scripts/install-deps.sh)');
  process.exit(SKIP);
}
if (!wearlab || !fs.existsSync(wearlab)) {
  console.log('FAIL: --wearlab BINARY is required');
  process.exit(1);
}

const failures = [];
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures.push(what);
}

function run(...argv) {
  execFileSync(wearlab, argv, { stdio: ['ignore', 'ignore', 'inherit'] });
}

// the pages under test
fs.rmSync(tmp, { recursive: true, force: true });
fs.mkdirSync(tmp, { recursive: true });
const trialPage = path.join(tmp, 'trial.html');
run('trial', '--preset', 'thesis-gen002', '--seed', '3', '--html', trialPage);
const study = path.join(tmp, 'study');
fs.writeFileSync(path.join(tmp, 'tiny.toml'), [
  '[study]', 'name = "browser"', 'seed = 5', 'seeds = 1', 'budget = 3', 'population = 3', 'rest_s = 5.0',
  '[protocol]', 'laps = 1', 'box_gap_m = 0.9', '[[learner]]', 'name = "hill-climbing"', '',
].join('\n'));
run('study', path.join(tmp, 'tiny.toml'), '--out', study, '--no-plot');
run('plot', study, '--formats', 'svg');
const reportPage = path.join(study, 'report.html');
run('report', study, '--trials');
const figureFiles = fs.readdirSync(study).filter((f) => /\.(svg|png)$/.test(f));
const figureNames = new Set(figureFiles.map((f) => f.replace(/\.(svg|png)$/, '')));

// chromium, headless, on a free port; its DevTools endpoint comes on stderr
const profile = path.join(tmp, 'profile');
const browser = spawn(chromium, [
  '--headless=new', '--no-sandbox', '--no-first-run', '--no-default-browser-check', '--disable-extensions',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,900',
  '--remote-debugging-port=0', '--user-data-dir=' + profile, 'about:blank',
], { stdio: ['ignore', 'ignore', 'pipe'], detached: true });
// /usr/bin/chromium is a wrapper script: the browser is its child, so its whole process group
// is ended, on every way out
process.on('exit', () => { try { process.kill(-browser.pid, 'SIGKILL'); } catch { /* gone already */ } });
process.on('uncaughtException', (e) => { console.log('FAIL ' + (e && e.stack ? e.stack : e)); process.exit(1); });
process.on('unhandledRejection', (e) => { console.log('FAIL ' + (e && e.stack ? e.stack : e)); process.exit(1); });
const endpoint = await new Promise((resolve, reject) => {
  let text = '';
  const timer = setTimeout(() => reject(new Error('chromium gave no DevTools endpoint in 20 s:\n' + text)), 20000);
  browser.stderr.on('data', (chunk) => {
    text += chunk;
    const m = text.match(/DevTools listening on (ws:\/\/\S+)/);
    if (m) { clearTimeout(timer); resolve(m[1]); }
  });
  browser.on('exit', (code) => reject(new Error('chromium exited (' + code + '):\n' + text)));
});

// a WebSocket client (RFC 6455) for text messages: the handshake, masked frames out, unmasked
// (possibly fragmented, up to 64-bit long) frames in, pings answered
function openWebSocket(url, onText) {
  const u = new URL(url);
  const sock = net.connect(Number(u.port), u.hostname);
  const key = crypto.randomBytes(16).toString('base64');
  let buffer = Buffer.alloc(0);
  let open = false;
  let fragments = [];
  function frame(opcode, payload) {
    const mask = crypto.randomBytes(4);
    const n = payload.length;
    const head = n < 126 ? Buffer.from([0x80 | opcode, 0x80 | n])
      : n < 65536 ? Buffer.from([0x80 | opcode, 0x80 | 126, n >> 8, n & 255])
      : Buffer.concat([Buffer.from([0x80 | opcode, 0x80 | 127]), (() => { const b = Buffer.alloc(8); b.writeBigUInt64BE(BigInt(n)); return b; })()]);
    const body = Buffer.from(payload);
    for (let i = 0; i < body.length; ++i) body[i] ^= mask[i & 3];
    sock.write(Buffer.concat([head, mask, body]));
  }
  return new Promise((resolve, reject) => {
    sock.on('error', reject);
    sock.on('connect', () => sock.write('GET ' + u.pathname + ' HTTP/1.1\r\nHost: ' + u.host +
      '\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: ' + key +
      '\r\nSec-WebSocket-Version: 13\r\n\r\n'));
    sock.on('data', (chunk) => {
      buffer = Buffer.concat([buffer, chunk]);
      if (!open) {
        const end = buffer.indexOf('\r\n\r\n');
        if (end < 0) return;
        const head = buffer.subarray(0, end).toString();
        if (!/^HTTP\/1\.1 101/.test(head)) { reject(new Error('WebSocket handshake refused: ' + head)); return; }
        buffer = buffer.subarray(end + 4);
        open = true;
        resolve({ send: (text) => frame(1, Buffer.from(text)), close: () => sock.destroy() });
      }
      while (buffer.length >= 2) {
        const opcode = buffer[0] & 0x0f;
        const fin = (buffer[0] & 0x80) !== 0;
        let n = buffer[1] & 0x7f;
        let at = 2;
        if (n === 126) { if (buffer.length < 4) return; n = buffer.readUInt16BE(2); at = 4; }
        if (n === 127) { if (buffer.length < 10) return; n = Number(buffer.readBigUInt64BE(2)); at = 10; }
        if (buffer.length < at + n) return;
        const payload = buffer.subarray(at, at + n);
        buffer = buffer.subarray(at + n);
        if (opcode === 9) frame(10, payload);
        if (opcode === 8) sock.destroy();
        if (opcode === 1 || opcode === 0) {
          fragments.push(Buffer.from(payload));
          if (fin) { onText(Buffer.concat(fragments).toString('utf8')); fragments = []; }
        }
      }
    });
  });
}

let nextId = 1;
const pending = new Map();
const listeners = [];
const socket = await openWebSocket(endpoint, (text) => {
  const msg = JSON.parse(text);
  if (msg.id && pending.has(msg.id)) {
    const { resolve, reject } = pending.get(msg.id);
    pending.delete(msg.id);
    if (msg.error) reject(new Error(JSON.stringify(msg.error))); else resolve(msg.result);
  } else if (msg.method) {
    for (const l of listeners) l(msg);
  }
});
function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  socket.send(JSON.stringify({ id, method, params, sessionId }));
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject }));
}

const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
const page = (method, params) => send(method, params, sessionId);
const errors = [];
listeners.push((msg) => {
  if (msg.sessionId !== sessionId) return;
  if (msg.method === 'Runtime.exceptionThrown') errors.push('exception: ' + msg.params.exceptionDetails.text + ' ' + JSON.stringify(msg.params.exceptionDetails.exception?.description ?? ''));
  if (msg.method === 'Runtime.consoleAPICalled' && msg.params.type === 'error') errors.push('console.error: ' + msg.params.args.map((a) => a.value ?? a.description).join(' '));
  if (msg.method === 'Log.entryAdded' && msg.params.entry.level === 'error') errors.push('log: ' + msg.params.entry.text);
});
await page('Runtime.enable');
await page('Log.enable');
await page('Page.enable');
await page('Emulation.setDeviceMetricsOverride', { width: 1280, height: 900, deviceScaleFactor: 1, mobile: false });

async function evaluate(expression) {
  const r = await page('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true });
  if (r.exceptionDetails) throw new Error('evaluate: ' + JSON.stringify(r.exceptionDetails));
  return r.result.value;
}
async function waitFor(expression, timeoutMs) {
  const start = Date.now();
  while (Date.now() - start < timeoutMs) {
    if (await evaluate(expression)) return true;
    await new Promise((r) => setTimeout(r, 10));
  }
  return false;
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// navigates to a file by way of about:blank, so that nothing is read from the page before
async function open(file) {
  await page('Page.navigate', { url: 'about:blank' });
  await waitFor(`location.href === 'about:blank'`, 20000);
  const url = pathToFileURL(file).href;
  await page('Page.navigate', { url });
  return waitFor(`location.href === ${JSON.stringify(url)}`, 20000);
}
const VIEWER_DONE = 'Boolean(window.wearlab && (window.wearlab.ready || window.wearlab.error))';

// the viewer page of the two-lap trial
const sizeBytes = fs.statSync(trialPage).size;
console.log('viewer page: ' + (sizeBytes / 1e6).toFixed(2) + ' MB (' + sizeBytes + ' bytes)');
check(sizeBytes <= 3e6, 'the two-lap trial page is at most 3 MB');
// opened twice: the first load also starts chromium's GPU process (SwiftShader) and compiles
// its shaders; the second is what a user of a running browser sees. The time is the page's own
// performance.now() at its first drawn frame, counted from navigation start.
const openMs = [];
for (let load = 0; load < 2; ++load) {
  const ready = (await open(trialPage)) && (await waitFor(VIEWER_DONE, 30000));
  check(ready && !(await evaluate('window.wearlab.error')), 'the viewer page loads and draws its first frame (load ' + (load + 1) + ')');
  if (!ready) break;
  const t = await evaluate('window.wearlab.timings_ms');
  openMs.push(t.first_frame);
  console.log('viewer page load ' + (load + 1) + ': script ' + t.script.toFixed(0) + ' ms, three.js imported ' +
    t.three.toFixed(0) + ' ms, scene built ' + t.scene.toFixed(0) + ' ms, first frame ' + t.first_frame.toFixed(0) + ' ms after navigation start');
}
// the target is under 2 s (docs/viewer.md has the measurement); a loaded test machine can take
// longer, so the test fails only when the page is far off it
console.log('viewer page: opens in ' + Math.min(...openMs).toFixed(0) + ' ms (target: under 2000 ms)');
check(Math.min(...openMs) < 10000, 'the viewer page opens in under 10 s');

// canvas pixels: how many differ from the background, and from the last snapshot
const SNAPSHOT = `(() => {
  const c = document.querySelector('#view3d canvas');
  const o = document.createElement('canvas');
  o.width = c.width; o.height = c.height;
  const g = o.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, o.width, o.height).data;
  const bg = [0xdd, 0xe3, 0xe8];
  let drawn = 0, changed = 0;
  const last = window.__snapshot;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 12) ++drawn;
    if (last && last.length === d.length && Math.abs(d[i] - last[i]) + Math.abs(d[i + 1] - last[i + 1]) + Math.abs(d[i + 2] - last[i + 2]) > 12) ++changed;
  }
  window.__snapshot = d;
  return { pixels: d.length / 4, drawn, changed, frames: window.wearlab.frames, frame: window.wearlab.frame };
})()`;
const first = await evaluate(SNAPSHOT);
console.log('frame 0: ' + first.drawn + ' of ' + first.pixels + ' pixels drawn over the background');
check(first.pixels > 0 && first.drawn > 0.2 * first.pixels, 'the canvas draws a non-blank frame');
await evaluate(`(() => { const s = document.getElementById('scrubber'); s.value = String(Math.floor(${first.frames} / 2)); s.dispatchEvent(new Event('input')); })()`);
await sleep(100);
const moved = await evaluate(SNAPSHOT);
console.log('scrubber to frame ' + moved.frame + ': ' + moved.changed + ' pixels changed');
check(moved.frame === Math.floor(first.frames / 2), 'the scrubber sets the frame');
check(moved.changed > 0.01 * moved.pixels, 'moving the scrubber moves the robot (pixels change)');
await evaluate(`(() => { document.getElementById('colour').value = 'life'; document.getElementById('colour').dispatchEvent(new Event('change')); })()`);
await sleep(100);
const recoloured = await evaluate(SNAPSHOT);
check(recoloured.changed > 0, 'colouring by life used recolours the servos');
await evaluate(`(() => { document.getElementById('colour').value = 'winding'; document.getElementById('colour').dispatchEvent(new Event('change')); })()`);
await evaluate(`document.getElementById('play').click()`);
await sleep(400);
const played = await evaluate('window.wearlab.frame');
check(played > moved.frame, 'play advances the frames');
await evaluate(`document.getElementById('play').click()`);
if (args.screenshot) {
  await evaluate('window.wearlab.setFrame(Math.floor(window.wearlab.frames * 0.3))');
  await sleep(100);
  const shot = await page('Page.captureScreenshot', { format: 'png' });
  fs.mkdirSync(path.dirname(path.resolve(args.screenshot)), { recursive: true });
  fs.writeFileSync(args.screenshot, Buffer.from(shot.data, 'base64'));
  console.log('screenshot: ' + args.screenshot);
}
check(errors.length === 0, 'the viewer page logs no console error' + (errors.length ? ': ' + errors.join('; ') : ''));

// the study report
errors.length = 0;
const loaded = (await open(reportPage)) && await waitFor(`document.readyState === 'complete' && Array.from(document.images).every((i) => i.complete)`, 20000);
check(loaded, 'the report page loads');
const report = await evaluate(`(() => {
  const figures = Array.from(document.querySelectorAll('img.figure'));
  return { figures: figures.length, shown: figures.filter((i) => i.naturalWidth > 0 && i.getBoundingClientRect().width > 0).length,
           links: Array.from(document.querySelectorAll('a.trial')).map((a) => a.getAttribute('href')) };
})()`);
console.log('report: ' + report.shown + ' of ' + report.figures + ' figures shown; ' + figureNames.size + ' figures in the folder; ' + report.links.length + ' trial links');
check(report.figures === figureNames.size && report.shown === figureNames.size && figureNames.size > 0, 'the report page shows every figure');
check(report.links.length > 0 && report.links.every((l) => fs.existsSync(path.join(study, l))), 'every run links to its best trial\'s viewer page');
check(errors.length === 0, 'the report page logs no console error' + (errors.length ? ': ' + errors.join('; ') : ''));

// a best trial's page from the report opens too
errors.length = 0;
const trialReady = report.links.length > 0 && (await open(path.join(study, report.links[0]))) && (await waitFor(VIEWER_DONE, 30000));
check(trialReady && !(await evaluate('window.wearlab.error')) && errors.length === 0, 'the best trial\'s page from the report opens without error');

await Promise.race([send('Browser.close').catch(() => {}), sleep(2000)]);
socket.close();
console.log(failures.length ? failures.length + ' check(s) failed' : 'all checks passed');
process.exit(failures.length ? 1 : 0);
