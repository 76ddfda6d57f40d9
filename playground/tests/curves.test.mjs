// The curves page: dragging a control point gives the CLI's point at t and its picture; stepping
// shows de Casteljau's (Bézier) and de Boor's (B-spline) rows as the CLI prints them.
import fs from 'node:fs';
import path from 'node:path';
import { currentRow, dragOn, openPage, runNative, sameRow, screenAt, settled, touchDragOn, withSession } from './harness.mjs';

await withSession(async ({ tally, base, browser, scratch }) => {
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
    tally.check(nums.length === 2 && nums.every((v, i) => v === native.points[0][i]), `${kind}: the point at t is the CLI's after the drag`, nums + ' / ' + native.points[0]);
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
  // Hermite: dragging the first tangent's tip (drawn at P0 + T0/3) from (2, 8/3) to (3, 1.5) makes
  // T0 = 3 · ((3, 1.5) − P0) = (9, 4.5); Lagrange: dragging node P2 from (5, 3) to (5.5, 1.25).
  // Each gives the CLI's value at t and the CLI's picture for the new coordinates.
  for (const [kind, url, from, to, key, want, extra] of [
    ['hermite', 'kind=hermite&p=0,0%208,1&tan=6,8%206,-8', [2, 8 / 3], [3, 1.5], 'tan', '9,4.5 6,-8', (q) => ['--points', '0,0 8,1', '--tangents', q.get('tan')]],
    ['lagrange', 'kind=lagrange&p=0,0%202,4%205,3%208,5', [5, 3], [5.5, 1.25], 'p', '0,0 2,4 5.5,1.25 8,5', (q) => ['--points', q.get('p')]]]) {
    const { page, errors } = await openPage(browser, base, `curves.html?${url}&t=0.4&degree=3&step=0`);
    await settled(page);
    const at = await screenAt(page, '#canvas', { c: 44, ox: 60, oy: 360 });
    await dragOn(page, at, from, to);
    await settled(page);
    const q = new URL(page.url()).searchParams;
    tally.check(q.get(key) === want, `${kind}: the drag puts the new ${key === 'tan' ? 'tangent' : 'node'} in the URL`, page.url());
    // Lagrange's t runs over the nodes' x range [0, 8]: x = 3.2 at t = 0.4.
    const atArg = kind === 'lagrange' ? '3.2' : '0.4';
    const out = runNative(['curve', kind, ...extra(q), '--at', atArg, '--json'], scratch).stdout;
    const shown = await page.textContent('#at');
    // (the page shows the numbers as the CLI wrote them)
    const xy = out.match(/"points":\[\[([^,\]]*),([^\]]*)\]/);
    const wantText = kind === 'lagrange' ? `y(3.2) = ${out.match(/"y":([^,}]*)/)[1]}` : `C(0.4) = (${xy[1]}, ${xy[2]})`;
    tally.check(shown === wantText, `${kind}: the value at t after the drag is the CLI's`, `page ${shown} / cli ${wantText}`);
    const png = await page.evaluate(async () => Array.from(await softgfx.readFile('curve.png')));
    runNative(['curve', kind, ...extra(q), '--at', atArg, '--png', path.join(scratch, 'h.png')], scratch);
    tally.check(Buffer.compare(Buffer.from(png), fs.readFileSync(path.join(scratch, 'h.png'))) === 0, `${kind}: the curve's picture after the drag has the native bytes`);
    tally.check(errors.length === 0, `${kind}: no console error`, errors.join('\n'));
    await page.close();
  }

  // The teapot's patches in wireframe, with and without the control nets: the native PNG.
  {
    const { page, errors } = await openPage(browser, base, 'curves.html?kind=bezier&net=0');
    await settled(page);
    for (const net of [false, true]) {
      if (net) {
        await page.check('#net');
        await page.waitForFunction(() => new URL(location.href).searchParams.get('net') === '1');
      }
      // The picture is shown once the CLI wrote it: wait for the command line and the image.
      await page.waitForFunction((n) => document.getElementById('teapotCommand').textContent.includes('--control-polygon') === n &&
        document.getElementById('teapot').complete && document.getElementById('teapot').naturalWidth > 0, net);
      await settled(page);
      const png = await page.evaluate(async () => Array.from(await softgfx.readFile('teapot.png')));
      runNative(['wireframe', 'teapot', '-o', path.join(scratch, 'tp.png'), '--projection', 'isometric', '--width', '480', '--height', '360',
        '--segments', '6', ...(net ? ['--control-polygon'] : [])], scratch);
      tally.check(Buffer.compare(Buffer.from(png), fs.readFileSync(path.join(scratch, 'tp.png'))) === 0,
        `the teapot's patches${net ? ' with their control nets' : ''} are the native wireframe PNG`);
    }
    tally.check(errors.length === 0, 'teapot: no console error', errors.join('\n'));
    await page.close();
  }

  // Touch: one finger drags a Bézier control point as the mouse does (pointer events of type touch).
  {
    const { page, errors } = await openPage(browser, base, `curves.html?kind=bezier&p=${encodeURIComponent('0,0 2,5 6,5 8,1')}&t=0.4&step=0`, { hasTouch: true });
    await settled(page);
    const types = [];
    await page.evaluate(() => document.getElementById('canvas').addEventListener('pointerdown', (e) => { window.lastPointerType = e.pointerType; }));
    const at = await screenAt(page, '#canvas', { c: 44, ox: 60, oy: 360 });
    await touchDragOn(page, at, [6, 5], [7.5, 3.25]);
    await settled(page);
    types.push(await page.evaluate(() => window.lastPointerType));
    const moved = '0,0 2,5 7.5,3.25 8,1';
    tally.check(types[0] === 'touch' && new URL(page.url()).searchParams.get('p') === moved, 'a touch drag moves a control point', `${types} ${page.url()}`);
    const native = JSON.parse(runNative(['curve', 'bezier', '--points', moved, '--at', '0.4', '--json'], scratch).stdout);
    const nums = (await page.textContent('#at')).match(/\(([^)]*)\)$/)[1].split(', ').map(Number);
    tally.check(nums.every((v, i) => v === native.points[0][i]), 'after the touch drag the point at t is the CLI\'s', nums + ' / ' + native.points[0]);
    tally.check(errors.length === 0, 'touch: no console error', errors.join('\n'));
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
});
