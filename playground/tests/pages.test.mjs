// The pages: each loads with no console error (and leaves a screenshot in docs/images); on the
// lines page, dragging an endpoint shows the CLI's pixels for the new coordinates, and stepping
// highlights the CLI's trace rows.
import fs from 'node:fs';
import path from 'node:path';
import { currentRow, dragOn, openPage, paintedPixels, runNative, sameRow, screenAt, settled, sourceDir, withSession } from './harness.mjs';

// Each page with the state its screenshot shows (docs/images/playground-NAME.png).
const pages = ['index.html?cmd=draw%20line%200%200%207%203%20--trace', 'lines.html?primitive=line&a=bresenham&b=dda&p=0,0,12,5&step=6&zoom=28',
               'clipping.html?mode=line&algo=cyrus-beck&c=0,0%206,0%208,4%203,7%20-1,4&s=-2,1%209,6&step=3',
               'fill.html?mode=scan&rule=evenodd&p=2,1%208,14%2014,1%200,9%2016,9&step=24',
               'transforms.html?e=translate(4,1)%20rotate(30)%20scale(1.5,1)&f=0,0%202,0%202,2%201,3%200,2&step=2&proj=perspective&vp=1&fov=70&angle=45&from=1,1.1,1.3',
               'curves.html?kind=bspline&p=0,0%201,4%204,5%206,1%209,3%2010,0&t=0.4&degree=3&step=7',
               'color.html?sp=hsv&v=210,0.5,0.6',
               'render.html?scene=file:spheres.json&method=raster&vis=zbuffer&shade=phong&size=320x240&az=20&el=10',
               'meshes.html?mesh=examples/meshes/open_box.obj&proj=perspective&from=1.1,0.75,2&normals=0.4'];

const shots = process.env.SOFTGFX_SCREENSHOTS || path.join(sourceDir, 'build-wasm/screenshots');
fs.mkdirSync(shots, { recursive: true });
await withSession(async ({ tally, base, browser, scratch }) => {
  for (const name of pages) {
    const { page, errors } = await openPage(browser, base, name);
    if (name !== 'index.html') await settled(page);
    if (name.startsWith('index')) { await page.click('#console button[type=submit]'); await page.waitForSelector('#stdout:not(:empty)'); }
    await page.screenshot({ path: path.join(shots, 'playground-' + name.replace(/\.html.*$/, '.png')) });
    tally.check(errors.length === 0, name.replace(/\?.*$/, '') + ' loads with no console error', errors.join('\n'));
    await page.close();
  }

  // Dragging the second endpoint of a line from (12,5) to (9,-4).
  {
    const { page, errors } = await openPage(browser, base, 'lines.html?primitive=line&a=bresenham&b=dda&p=0,0,12,5&step=0&zoom=20');
    await settled(page);
    const canvas = await page.$('#canvasA');
    const bb = await canvas.boundingBox();
    const v = JSON.parse(await canvas.getAttribute('data-view'));
    const scale = bb.width / 560;
    const at = (x, y) => [bb.x + (v.ox + x * v.c) * scale, bb.y + (v.oy - y * v.c) * scale];
    await page.mouse.move(...at(12, 5));
    await page.mouse.down();
    await page.mouse.move(...at(11, 1), { steps: 4 });
    await page.mouse.move(...at(9, -4), { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const url = new URL(page.url());
    tally.check(url.searchParams.get('p') === '0,0,9,-4', 'dragging the endpoint puts the new coordinates in the URL', page.url());
    const box = { x0: -3, y0: -8, x1: 14, y1: 8 };
    for (const [id, algo] of [['canvasA', 'bresenham'], ['canvasB', 'dda']]) {
      const native = JSON.parse(runNative(['draw', 'line', '0', '0', '9', '-4', '--algo', algo, '--json'], scratch).stdout);
      const want = native.pixels.map((p) => p.join(',')).sort();
      const got = await paintedPixels(page, id, box);
      tally.check(JSON.stringify(got) === JSON.stringify(want), `after the drag the ${algo} pane shows the CLI's pixels`,
        'page ' + got.join(' ') + '\ncli  ' + want.join(' '));
    }
    // Undo brings back the first line.
    await page.keyboard.press('Control+z');
    await settled(page);
    tally.check(new URL(page.url()).searchParams.get('p') === '0,0,12,5', 'undo restores the line before the drag', page.url());
    await page.keyboard.press('Control+y');
    await settled(page);
    tally.check(new URL(page.url()).searchParams.get('p') === '0,0,9,-4', 'redo restores the drag', page.url());
    tally.check(errors.length === 0, 'no console error while dragging', errors.join('\n'));
    await page.close();
  }

  // Clipping: dragging the segment's end point shows the CLI's visible part for the new segment.
  {
    const { page, errors } = await openPage(browser, base, 'clipping.html?mode=line&algo=liang-barsky&w=0,0,6,5&s=-2,1%209,6&step=0');
    await settled(page);
    const bb = await (await page.$('#canvas')).boundingBox();
    const scale = bb.width / 640;
    const at = (x, y) => [bb.x + (160 + x * 40) * scale, bb.y + (360 - y * 40) * scale];
    await page.mouse.move(...at(9, 6));
    await page.mouse.down();
    await page.mouse.move(...at(7, 2), { steps: 5 });
    await page.mouse.up();
    await settled(page);
    const native = JSON.parse(runNative(['clip', 'line', '-2', '1', '7', '2', '--window', '0', '0', '6', '5', '--algo', 'liang-barsky', '--trace', '--json'], scratch).stdout);
    await page.keyboard.press('End');
    const shown = await page.textContent('#result');
    const want = 'visible: (' + native.segment.slice(0, 2).join(', ') + ') → (' + native.segment.slice(2).join(', ') + ')';
    const shownNumbers = (shown.match(/-?[0-9][0-9.e+-]*/g) || []).map(Number);
    tally.check(new URL(page.url()).searchParams.get('s') === '-2,1 7,2' && shown.startsWith('visible: (') &&
                JSON.stringify(shownNumbers) === JSON.stringify(native.segment),
      "dragging the segment's end point shows the CLI's visible part", `page ${shown} / ${page.url()}\ncli  ${want}`);
    const rows = await page.$$eval('#table table tr', (trs) => trs.length - 1);
    tally.check(rows === native.trace.length, 'the clipping trace has the CLI\'s rows', `${rows} vs ${native.trace.length}`);
    tally.check(errors.length === 0, 'no console error while clipping', errors.join('\n'));
    await page.close();
  }

  // Cyrus–Beck: dragging a vertex of the convex clip polygon gives the CLI's segment, and each
  // step shows the CLI's row (edge, normal, numerator, denominator, PE/PL, t).
  {
    const { page, errors } = await openPage(browser, base, 'clipping.html?mode=line&algo=cyrus-beck&c=0,0%206,0%208,4%203,7%20-1,4&s=-2,1%209,6&step=0');
    await settled(page);
    const at = await screenAt(page, '#canvas', { c: 40, ox: 160, oy: 360 });
    await dragOn(page, at, [8, 4], [7, 2]);
    await settled(page);
    const poly = '0,0 6,0 7,2 3,7 -1,4';
    const native = JSON.parse(runNative(['clip', 'line', '-2', '1', '9', '6', '--polygon', poly, '--algo', 'cyrus-beck', '--trace', '--json'], scratch).stdout);
    const url = new URL(page.url());
    tally.check(url.searchParams.get('c') === poly, 'dragging a clip polygon vertex puts it in the URL', page.url());
    await page.focus('#canvas');
    let ok = native.trace.length === 5, detail = '';
    for (let k = 1; k <= native.trace.length && ok; ++k) {
      await page.keyboard.press('ArrowRight');
      const row = await currentRow(page);
      if (!sameRow(row, native.trace[k - 1])) { ok = false; detail = `step ${k}: page ${JSON.stringify(row)} cli ${JSON.stringify(native.trace[k - 1])}`; }
    }
    tally.check(ok, 'stepping Cyrus–Beck shows the CLI\'s rows (PE/PL, t)', detail);
    const shown = (await page.textContent('#result')).match(/-?[0-9][0-9.e+-]*/g).map(Number);
    const t = (await page.textContent('#tvalues')).match(/-?[0-9][0-9.e+-]*/g).map(Number);
    const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
    tally.check(same(shown, native.segment) && same(t, [native.t_enter, native.t_leave]),
      'the Cyrus–Beck result and t entering/leaving are the CLI\'s', JSON.stringify([shown, t, native]));
    tally.check(errors.length === 0, 'no console error with Cyrus–Beck', errors.join('\n'));
    await page.close();
  }

  // Stepping: each step highlights the CLI's trace row, for a circle and an ellipse.
  for (const [prim, p, algo] of [['circle', '0,0,7', 'midpoint'], ['ellipse', '1,-1,8,5', 'midpoint'], ['line', '2,1,-9,6', 'dda']]) {
    const { page, errors } = await openPage(browser, base, `lines.html?primitive=${prim}&a=${algo}&b=(none)&p=${p}&step=0&zoom=16`);
    await settled(page);
    const native = JSON.parse(runNative(['draw', prim, ...p.split(','), '--algo', algo, '--trace', '--json'], scratch).stdout);
    let ok = native.trace.length > 0;
    let detail = '';
    await page.focus('#canvasA');
    for (let k = 1; k <= native.trace.length && ok; ++k) {
      await page.keyboard.press('ArrowRight');
      const row = await page.evaluate(() => {
        const table = document.querySelector('#table table');
        const head = [...table.rows[0].cells].map((c) => c.textContent);
        const cur = table.querySelector('tr.current');
        return cur ? Object.fromEntries([...cur.cells].map((c, i) => [head[i], c.textContent])) : null;
      });
      const want = native.trace[k - 1];
      const same = row && Number(row['#']) === k && Object.entries(want).every(([key, val]) =>
        val === null ? row[key] === '-' : typeof val === 'number' ? Number(row[key]) === val : row[key] === String(val));
      if (!same) { ok = false; detail = `step ${k}: page ${JSON.stringify(row)} cli ${JSON.stringify(want)}`; }
    }
    tally.check(ok, `stepping the ${algo} ${prim} highlights each CLI trace row in turn`, detail);
    await page.keyboard.press('ArrowLeft');
    const step = new URL(page.url()).searchParams.get('step');
    tally.check(step === String(native.trace.length - 1), `stepping back from the last ${prim} step goes one row up`, step);
    tally.check(errors.length === 0, `no console error while stepping the ${prim}`, errors.join('\n'));
    await page.close();
  }
});
