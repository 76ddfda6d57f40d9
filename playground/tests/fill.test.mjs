// The polygon fill page: dragging a vertex paints the CLI's pixels for the new polygon under both
// rules; stepping shows the CLI's scan-line rows; a seed (click) and boundary/pattern fills give
// the native output image byte for byte, and their visiting order row by row.
import fs from 'node:fs';
import path from 'node:path';
import { currentRow, dragOn, openPage, paintedPixels, runNative, sameRow, screenAt, settled, withSession } from './harness.mjs';


// Presses → through every row and compares each highlighted row with the CLI's.
async function stepAll(page, rows, nullText = '') {
  await page.focus('#canvasA');
  await page.keyboard.press('Home');
  for (let k = 1; k <= rows.length; ++k) {
    await page.keyboard.press('ArrowRight');
    const row = await currentRow(page);
    if (!row || Number(row['#']) !== k || !sameRow(row, rows[k - 1], nullText)) return `step ${k}: page ${JSON.stringify(row)} cli ${JSON.stringify(rows[k - 1])}`;
  }
  return '';
}

await withSession(async ({ tally, base, browser, scratch }) => {
  {
    const { page, errors } = await openPage(browser, base, 'fill.html?mode=scan&rule=evenodd&p=2,1%208,14%2014,1%200,9%2016,9&step=0');
    await settled(page);
    const at = await screenAt(page, '#canvasA', JSON.parse(await page.getAttribute('#canvasA', 'data-view')));
    await dragOn(page, at, [8, 14], [10, 12]);
    await settled(page);
    const poly = '2,1 10,12 14,1 0,9 16,9';
    tally.check(new URL(page.url()).searchParams.get('p') === poly, 'dragging a vertex puts the polygon in the URL', page.url());
    const box = { x0: -1, y0: -1, x1: 21, y1: 16 };
    for (const [id, rule] of [['canvasA', 'evenodd'], ['canvasB', 'nonzero']]) {
      const native = JSON.parse(runNative(['fill', 'polygon', poly, '--rule', rule, '--json'], scratch).stdout);
      const want = [];
      for (const [y, x0, x1] of native.spans) for (let x = x0; x <= x1; ++x) want.push(x + ',' + y);
      want.sort();
      const got = await paintedPixels(page, id, box);
      tally.check(JSON.stringify(got) === JSON.stringify(want), `after the drag the ${rule} pane shows the CLI's pixels`, 'page ' + got.join(' ') + '\ncli  ' + want.join(' '));
    }
    const native = JSON.parse(runNative(['fill', 'polygon', poly, '--rule', 'evenodd', '--trace', '--json'], scratch).stdout);
    const detail = await stepAll(page, native.trace);
    tally.check(native.trace.length > 20 && !detail, 'stepping shows each CLI scan-line row (crossings and spans) in turn', detail);
    // Clicking the lattice adds a vertex; undo takes it away.
    await page.mouse.click(...at(18, 14));
    await settled(page);
    tally.check(new URL(page.url()).searchParams.get('p') === poly + ' 18,14', 'clicking the lattice adds a vertex', page.url());
    await page.keyboard.press('Control+z');
    await settled(page);
    tally.check(new URL(page.url()).searchParams.get('p') === poly, 'undo removes the added vertex', page.url());
    tally.check(errors.length === 0, 'no console error on the scan-line fill', errors.join('\n'));
    await page.close();
  }

  // Seed fill (click for the seed), then boundary fill with a pattern: the native bytes.
  {
    const { page, errors } = await openPage(browser, base, 'fill.html?mode=flood&kind=seed&conn=8&paint=color&seed=6,5&step=0');
    await settled(page);
    const v = JSON.parse(await page.getAttribute('#canvasA', 'data-view'));
    // The view's rows go down: pixel (8, 7)'s centre.
    const bb = await (await page.$('#canvasA')).boundingBox();
    const scale = bb.width / 560;
    await page.mouse.click(bb.x + (v.ox + 8.5 * v.c) * scale, bb.y + (v.oy + 7.5 * v.c) * scale);
    await settled(page);
    tally.check(new URL(page.url()).searchParams.get('seed') === '8,7', 'clicking a pixel moves the seed there', page.url());
    const choose = async (id, value) => { await page.selectOption(id, value); await settled(page); };
    for (const [label, change] of [['8-connected seed fill', null],
      ['4-connected seed fill with a pattern', async () => { await choose('#conn', '4'); await choose('#paint', 'checker'); }],
      ['4-connected boundary fill', async () => { await choose('#kind', 'boundary'); }]]) {
      if (change) await change();
      const list = JSON.parse(await page.getAttribute('#commands', 'data-json'));
      const files = await page.evaluate(async (names) => {
        const out = {};
        for (const n of names) out[n] = Array.from(await softgfx.readFile(n));
        return out;
      }, ['fill-outline.svg', 'fill-out.png', ...(list.length === 3 ? ['fill-tile.svg'] : [])]);
      fs.writeFileSync(path.join(scratch, 'fill-outline.svg'), Buffer.from(files['fill-outline.svg']));
      if (files['fill-tile.svg']) fs.writeFileSync(path.join(scratch, 'fill-tile.svg'), Buffer.from(files['fill-tile.svg']));
      let native = null;
      for (const args of list) native = runNative(args, scratch);
      const want = fs.readFileSync(path.join(scratch, 'fill-out.png'));
      tally.check(native.code === 0 && Buffer.compare(Buffer.from(files['fill-out.png']), want) === 0, `the ${label} writes the native PNG bytes`, native.stderr);
      const rows = JSON.parse(native.stdout).trace;
      const detail = await stepAll(page, rows.slice(0, change ? 25 : 60));
      tally.check(rows.length > 10 && !detail, `stepping the ${label} shows the CLI's visiting order`, detail);
    }
    tally.check(errors.length === 0, 'no console error on the seed fill', errors.join('\n'));
    await page.close();
  }
});
