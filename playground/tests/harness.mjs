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

// A page of the site with every console error and uncaught exception collected.
export async function openPage(browser, base, name) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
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
