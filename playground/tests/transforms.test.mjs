// The transforms page: dragging a vertex of the figure shows the CLI's transformed points;
// stepping the product shows, term by term, the CLI's matrix of the terms applied so far; the
// projection picture is the native PNG.
import fs from 'node:fs';
import path from 'node:path';
import { dragOn, openPage, runNative, screenAt, settled, withSession } from './harness.mjs';

const tableOf = (page, sel) => page.$$eval(sel + ' tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
// The CLI's JSON text keeps "1.0"; a cell shows the CLI's digits: compare as numbers.
const sameNumbers = (a, b) => JSON.stringify(a.map(Number)) === JSON.stringify(b.map(Number));

await withSession(async ({ tally, base, browser, scratch }) => {
  const expr = 'translate(4,1) rotate(30) scale(1.5,1)';
  const { page, errors } = await openPage(browser, base, 'transforms.html?e=' + encodeURIComponent(expr) + '&f=0,0%202,0%202,2%201,3%200,2&step=3&proj=isometric');
  await settled(page);
  const at = await screenAt(page, '#canvas', { c: 30, ox: 180, oy: 330 });
  await dragOn(page, at, [2, 0], [3, -1]);
  await settled(page);
  const fig = '0,0 3,-1 2,2 1,3 0,2';
  tally.check(new URL(page.url()).searchParams.get('f') === fig, 'dragging a vertex puts the figure in the URL', page.url());
  const native = JSON.parse(runNative(['transform', expr, '--apply', fig, '--json'], scratch).stdout);
  const shown = (await tableOf(page, '#points table')).slice(1).map((r) => r[2]);
  tally.check(JSON.stringify(shown.map((c) => c.replace(/[()]/g, '').split(', ').map(Number))) === JSON.stringify(native.points),
    "after the drag the page shows the CLI's transformed points", shown.join(' ') + '\ncli ' + JSON.stringify(native.points));
  const terms = ['translate(4,1)', 'rotate(30)', 'scale(1.5,1)'];
  await page.focus('#canvas');
  await page.keyboard.press('Home');
  let ok = true, detail = '';
  for (let k = 1; k <= 3 && ok; ++k) {
    await page.keyboard.press('ArrowRight');
    const want = JSON.parse(runNative(['transform', terms.slice(3 - k).join(' '), '--json'], scratch).stdout).matrix.flat();
    const got = (await tableOf(page, '#partial table')).flat();
    const cur = await page.$eval('#terms tr.current td:nth-child(2)', (td) => td.textContent);
    if (!sameNumbers(got, want) || cur !== terms[3 - k]) { ok = false; detail = `step ${k}: ${got} / ${want} / ${cur}`; }
  }
  tally.check(ok, "stepping the product shows the CLI's matrix of the terms applied so far, last term first", detail);
  const matrixShown = (await tableOf(page, '#matrix table')).flat();
  tally.check(sameNumbers(matrixShown, native.matrix.flat()), "the product's matrix is the CLI's", matrixShown.join(' '));
  const png = await page.evaluate(async () => Array.from(await softgfx.readFile('projected.png')));
  const r = runNative(['wireframe', 'teapot', '-o', path.join(scratch, 'p.png'), '--projection', 'isometric', '--width', '560', '--height', '420', '--json'], scratch);
  tally.check(r.code === 0 && Buffer.compare(Buffer.from(png), fs.readFileSync(path.join(scratch, 'p.png'))) === 0, 'the isometric teapot is the native PNG', r.stderr);
  tally.check(errors.length === 0, 'no console error on the transforms page', errors.join('\n'));
  await page.close();
});
