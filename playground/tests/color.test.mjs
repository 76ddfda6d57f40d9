// The colour page: a typed value and a dragged slider make their model the source, and every other
// model shows the CLI's conversion of it.
import fs from 'node:fs';
import { openPage, runNative, settled, withSession } from './harness.mjs';

const MODELS = ['rgb', 'cmy', 'cmyk', 'yiq', 'hsv', 'hls'];

// Every model's line on the page against the CLI's conversion of the page's source colour.
async function allModelsMatch(page, scratch) {
  const q = new URL(page.url()).searchParams;
  const src = q.get('sp') + ':' + q.get('v');
  for (const to of MODELS) {
    const want = JSON.parse(runNative(['color', src, '--to', to, '--json'], scratch).stdout).values;
    const shown = (await page.textContent(`#${to}-cli`)).replace(/^[a-z]+:/, '').split(',').map(Number);
    if (shown.length !== want.length || !shown.every((v, i) => v === want[i])) return `${to}: page ${shown} cli ${want} (from ${src})`;
  }
  const hex = JSON.parse(runNative(['color', src, '--to', 'hex', '--json'], scratch).stdout).values[0];
  if ((await page.textContent('#hex')) !== hex) return 'hex ' + (await page.textContent('#hex')) + ' / ' + hex;
  return '';
}

await withSession(async ({ tally, base, browser, scratch }) => {
  const { page, errors } = await openPage(browser, base, 'color.html?sp=hsv&v=210,0.5,0.6');
  await settled(page);
  let d = await allModelsMatch(page, scratch);
  tally.check(!d, 'every model shows the CLI\'s conversion of hsv:210,0.5,0.6', d);
  await page.fill('#cmyk-3-n', '0.1');
  await page.press('#cmyk-3-n', 'Enter');
  await settled(page);
  const q = new URL(page.url()).searchParams;
  tally.check(q.get('sp') === 'cmyk' && q.get('v').endsWith(',0.1'), 'a typed CMYK value makes CMYK the source', page.url());
  d = await allModelsMatch(page, scratch);
  tally.check(!d, 'after typing K, every model shows the CLI\'s conversion', d);
  // Dragging the HSV hue slider's thumb to the right.
  const bb = await (await page.$('#hsv-0')).boundingBox();
  const hue = Number(await page.inputValue('#hsv-0'));
  await page.mouse.move(bb.x + bb.width * hue / 360, bb.y + bb.height / 2);
  await page.mouse.down();
  await page.mouse.move(bb.x + bb.width * 0.9, bb.y + bb.height / 2, { steps: 5 });
  await page.mouse.up();
  await settled(page);
  tally.check(new URL(page.url()).searchParams.get('sp') === 'hsv', 'dragging the hue slider makes HSV the source', page.url());
  d = await allModelsMatch(page, scratch);
  tally.check(!d, 'after the drag, every model shows the CLI\'s conversion', d);
  await page.keyboard.press('Control+z');
  await settled(page);
  tally.check(new URL(page.url()).searchParams.get('sp') === 'cmyk', 'undo brings back the typed CMYK colour', page.url());
  tally.check(errors.length === 0, 'no console error on the colour page', errors.join('\n'));
  await page.close();
});
