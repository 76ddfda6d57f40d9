// Shared pieces of the browser tests: a static file server for build-wasm/playground, Debian's
// Chromium through playwright-core, the native CLI, and a small pass/fail counter whose closing
// line is "N passed, N failed".
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const sourceDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const siteDir = process.env.SOFTGFX_PLAYGROUND || path.join(sourceDir, 'build-wasm/playground');
export const nativeCli = process.env.SOFTGFX_NATIVE || path.join(sourceDir, 'build/softgfx');
export const chromiumPath = process.env.SOFTGFX_CHROMIUM || '/usr/bin/chromium';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm',
                '.png': 'image/png', '.json': 'application/json', '.svg': 'image/svg+xml' };

export function serve() {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://x');
    const file = path.join(siteDir, path.normalize(decodeURIComponent(url.pathname)).replace(/^\/+/, '') || 'index.html');
    if (!file.startsWith(siteDir) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404);
      res.end();
      return;
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

export async function launch() {
  const { chromium } = await import('playwright-core');
  return chromium.launch({ executablePath: chromiumPath, args: ['--no-sandbox', '--disable-gpu'] });
}

// A page of the site with every console error and uncaught exception collected (`options`:
// more of the page's context options, e.g. hasTouch).
export async function openPage(browser, base, name, options = {}) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, ...options });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(base + name);
  await page.evaluate(() => window.softgfx.ready);
  return { page, errors };
}

// The native CLI run in a scratch folder that mirrors the page's /work (docs/scenes, examples).
export function scratchFolder() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'softgfx-playground-'));
  fs.mkdirSync(path.join(dir, 'docs'));
  fs.symlinkSync(path.join(sourceDir, 'docs/scenes'), path.join(dir, 'docs/scenes'));
  fs.symlinkSync(path.join(sourceDir, 'examples'), path.join(dir, 'examples'));
  return dir;
}

export function runNative(args, cwd) {
  const r = spawnSync(nativeCli, args, { cwd, encoding: 'buffer', maxBuffer: 1 << 28 });
  return { code: r.status, stdout: r.stdout.toString('utf8'), stderr: r.stderr.toString('utf8') };
}

// What may differ between two runs of one command: timings and the thread count.
export function withoutTimings(text) {
  return text
    .replace(/"time_ms":\{[^}]*\}/g, '"time_ms":{}')
    .replace(/"([a-z_]*_ms)":[0-9.e+-]+/g, '"$1":T')
    .replace(/-?[0-9][0-9.e+-]* ms\b/g, 'T ms')
    .replace(/"threads":[0-9]+/g, '"threads":N');
}

export class Tally {
  constructor() { this.passed = 0; this.failed = 0; }
  check(ok, name, detail) {
    if (ok) {
      ++this.passed;
      console.log('ok   ' + name);
    } else {
      ++this.failed;
      console.log('FAIL ' + name + (detail ? '\n     ' + String(detail).split('\n').join('\n     ') : ''));
    }
  }
  close() {
    console.log(`${this.passed} passed, ${this.failed} failed`);
    process.exitCode = this.failed ? 1 : 0;
  }
}

// Skips the whole test (ctest's SKIP_RETURN_CODE) when a part it needs is not built.
export function requireBuilt() {
  const needed = [path.join(siteDir, 'softgfx.wasm'), nativeCli, chromiumPath,
                  path.join(sourceDir, 'playground/tests/node_modules/playwright-core')];
  // CI sets SOFTGFX_PLAYGROUND_REQUIRED=1: there a missing build is a failure, not a skip.
  const required = process.env.SOFTGFX_PLAYGROUND_REQUIRED === '1';
  for (const f of needed) {
    if (!fs.existsSync(f)) {
      console.log((required ? 'failed: ' : 'skipped: ') + f +
                  ' is missing (scripts/bootstrap --wasm; cmake --build --preset wasm; npm ci in playground/tests)');
      process.exit(required ? 1 : 77);
    }
  }
}

// One test's session: the built pieces checked (requireBuilt), a Tally, the static server (`base`
// is its address), Chromium and a scratch folder for the native CLI, all torn down after `body`
// however it ends; the tally's closing line and exit status last.
export async function withSession(body) {
  requireBuilt();
  const tally = new Tally();
  const server = await serve();
  const base = `http://127.0.0.1:${server.address().port}/`;
  const browser = await launch();
  const scratch = scratchFolder();
  try {
    await body({ tally, base, browser, scratch });
  } finally {
    await browser.close();
    server.close();
    fs.rmSync(scratch, { recursive: true, force: true });
  }
  tally.close();
}

// Waits until the page has no command in flight (body[data-busy] cleared).
export async function settled(page) {
  await page.waitForFunction(() => !document.body.dataset.busy, null, { timeout: 60000 });
  await page.waitForTimeout(50);
}

// The highlighted row of the trace table in `selector`, as {column: text}.
export async function currentRow(page, selector = '#table table') {
  return page.evaluate((sel) => {
    const table = document.querySelector(sel);
    if (!table) return null;
    const head = [...table.rows[0].cells].map((c) => c.textContent);
    const cur = table.querySelector('tr.current');
    return cur ? Object.fromEntries([...cur.cells].map((c, i) => [head[i], c.textContent])) : null;
  }, selector);
}

// Two numbers printed by the page's build and the native one, equal up to the last digits where
// glibc's libm and musl's round differently (docs/playground.md, "Known differences"): only for
// the radiosity numbers, whose form factors call exp, sinh, cosh and atan2.
export const nearlySame = (a, b) => a === b || Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(b));

// Whether a table row shown by a page (text cells) says what the CLI's JSON row says: numbers
// equal as numbers (`same`: exactly, unless told), arrays as "(a, b)", strings as they are;
// nulls as `nullText`.
export function sameRow(shown, want, nullText = '', same = (a, b) => a === b) {
  if (!shown) return false;
  const text = (v) => (Array.isArray(v) ? '(' + v.map(text).join(', ') + ')' : String(v));
  return Object.entries(want).every(([key, val]) => {
    if (val === null) return shown[key] === nullText;
    if (typeof val === 'number') return shown[key] !== '' && same(Number(shown[key]), val);
    if (Array.isArray(val)) {
      const flat = val.flat(Infinity);
      const cells = (shown[key] || '').replace(/[()]/g, '').split(',').map((x) => x.trim());
      return cells.length === flat.length && flat.every((v, i) => (typeof v === 'number' ? same(Number(cells[i]), v) : cells[i] === String(v)));
    }
    if (typeof val === 'object') return shown[key] === JSON.stringify(val);
    return shown[key] === String(val);
  });
}

// Screen position (page coordinates) of world point (x, y) on a canvas whose view is {c, ox, oy}.
export async function screenAt(page, canvasSelector, view) {
  const canvas = await page.$(canvasSelector);
  const bb = await canvas.boundingBox();
  const width = await canvas.evaluate((c) => c.width);
  const scale = bb.width / width;
  return (x, y) => [bb.x + (view.ox + x * view.c) * scale, bb.y + (view.oy - y * view.c) * scale];
}

// Drags from world point a to world point b on a canvas.
export async function dragOn(page, at, a, b, steps = 6) {
  await page.mouse.move(...at(...a));
  await page.mouse.down();
  await page.mouse.move(...at(...b), { steps });
  await page.mouse.up();
}

// The same drag with one finger: touch events through Chromium's DevTools protocol, which the
// page receives as pointer events of type "touch" (the page must be opened with hasTouch).
export async function touchDragOn(page, at, a, b, steps = 6) {
  const cdp = await page.context().newCDPSession(page);
  const [x0, y0] = at(...a), [x1, y1] = at(...b);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
  for (let k = 1; k <= steps; ++k) {
    const f = k / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + (x1 - x0) * f, y: y0 + (y1 - y0) * f }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

// The lattice points painted as pixels (blue cells) on a canvas whose data-view is {c, ox, oy},
// within box {x0, y0, x1, y1}: four samples inside each cell, away from its outline, the handles
// and any line drawn through it.
export async function paintedPixels(page, canvasId, box) {
  return page.evaluate(([id, b]) => {
    const canvas = document.getElementById(id);
    const v = JSON.parse(canvas.dataset.view);
    const g = canvas.getContext('2d');
    const on = [];
    for (let y = b.y0; y <= b.y1; ++y) {
      for (let x = b.x0; x <= b.x1; ++x) {
        let blue = false;
        for (const [dx, dy] of [[1, 1], [1, -1], [-1, 1], [-1, -1]]) {
          const sx = Math.round(v.ox + x * v.c + dx * v.c / 4), sy = Math.round(v.oy - y * v.c + dy * v.c / 4);
          if (sx < 0 || sy < 0 || sx >= canvas.width || sy >= canvas.height) continue;
          const [r, , bl] = g.getImageData(sx, sy, 1, 1).data;
          blue = blue || (bl > 150 && r < 220 && bl - r > 20);
        }
        if (blue) on.push(x + ',' + y);
      }
    }
    return on.sort();
  }, [canvasId, box]);
}
