// The curves page: dragging a control point gives the CLI's point at t and its picture; stepping
// shows de Casteljau's (Bézier) and de Boor's (B-spline) rows as the CLI prints them.
import fs from 'node:fs';
import path from 'node:path';
import { Tally, currentRow, nearlySame, dragOn, launch, openPage, requireBuilt, runNative, sameRow, scratchFolder, screenAt, serve, settled } from './harness.mjs';

requireBuilt();
const tally = new Tally();
const server = await serve();
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await launch();
const scratch = scratchFolder();
try {
  for (const [kind, pts, extra] of [['bezier', '0,0 2,5 6,5 8,1', []], ['bspline', '0,0 1,4 4,5 6,1 9,3 10,0', ['--degree', '3']]]) {
    const { page, errors } = await openPage(browser, base, `curves.html?kind=${kind}&p=${encodeURIComponent(pts)}&t=0.4&degree=3&step=0`);
    await settled(page);
    const at = await screenAt(page, '#canvas', { c: 44, ox: 60, oy: 360 });
    const P = pts.split(' ').map((p) => p.split(',').map(Number));
    await dragOn(page, at, P[1], [P[1][0] + 1.25, P[1][1] - 1.5]);
    await settled(page);
    P[1] = [P[1][0] + 1.25, P[1][1] - 1.5];
    const moved = P.map((p) => p.join(',')).join(' ');
    tally.check(new URL(page.url()).searchParams.get('p') === moved, `${kind}: dragging a control point puts it in the URL`, page.url());
    const native = JSON.parse(runNative(['curve', kind, '--points', moved, ...extra, '--at', '0.4', '--trace', '--json'], scratch).stdout);
    const shown = (await page.textContent('#at')).match(/\(([^)]*)\)$|\(([^)]*)\);/);
    const nums = (shown[1] || shown[2]).split(', ').map(Number);
    tally.check(nums.length === 2 && nums.every((v, i) => nearlySame(v, native.points[0][i])), `${kind}: the point at t is the CLI's after the drag`, nums + ' / ' + native.points[0]);
    await page.focus('#canvas');
    let detail = '';
    for (let k = 1; k <= native.trace.length && !detail; ++k) {
      await page.keyboard.press('ArrowRight');
      const row = await currentRow(page);
      if (!sameRow(row, native.trace[k - 1])) detail = `step ${k}: page ${JSON.stringify(row)} cli ${JSON.stringify(native.trace[k - 1])}`;
    }
    tally.check(native.trace.length > 5 && !detail, `${kind}: stepping shows the CLI's construction rows`, detail);
    const png = await page.evaluate(async () => Array.from(await softgfx.readFile('curve.png')));
    runNative(['curve', kind, '--points', moved, ...extra, '--at', '0.4', '--png', path.join(scratch, 'c.png')], scratch);
    tally.check(Buffer.compare(Buffer.from(png), fs.readFileSync(path.join(scratch, 'c.png'))) === 0, `${kind}: the CLI's picture has the native bytes`);
    tally.check(errors.length === 0, `${kind}: no console error`, errors.join('\n'));
    await page.close();
  }
  // The joints of a cubic B-spline with the triple knot 1: C0 only, G1 and C1 by hand (the two
  // Bézier halves' legs at P3); the page shows each as the CLI's --joints gives it.
  const knots = '0,0,0,0,1,1,1,2,2,2,2';
  for (const [pts, want] of [['0,0 1,1 2,1 3,0 4,1 5,1 6,0', 'C0'], ['0,0 1,1 2,0 3,0 5,0 6,1 7,0', 'G1'], ['0,0 1,1 2,0 3,0 4,0 5,0 6,1', 'C1']]) {
    const { page, errors } = await openPage(browser, base, `curves.html?kind=bspline&p=${encodeURIComponent(pts)}&t=0.4&degree=3&knots=${knots}&step=0`);
    await settled(page);
    const out = runNative(['curve', 'bspline', '--points', pts, '--degree', '3', '--knots', knots, '--samples', '2', '--joints', '--json'], scratch).stdout;
    const native = JSON.parse(out);
    const j = native.joints[0];
    // The numbers as the CLI wrote them (the page shows the CLI's text, e.g. 1.0).
    const written = (key) => out.match(new RegExp(`"${key}":([^,}\\]]*)`))[1];
    const text = await page.textContent('#joints');
    tally.check(native.joints.length === 1 && j.continuity === want, `joints: the CLI finds ${want} at the triple knot`, JSON.stringify(native.joints));
    tally.check(text === `Joints: t = ${written('t')} (multiplicity ${j.multiplicity}): ${j.continuity}, tangent angle ${written('tangent_angle')}°`,
      `joints: the page shows the CLI's ${want} joint`, text);
    tally.check(errors.length === 0, `joints ${want}: no console error`, errors.join('\n'));
    await page.close();
  }
} finally {
  await browser.close();
  server.close();
  fs.rmSync(scratch, { recursive: true, force: true });
}
tally.close();
