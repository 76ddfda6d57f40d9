// The rendering page: its pictures are the native PNG bytes (a built-in scene, a pipeline stage, a
// scene file after an orbit drag); an error in the edited JSON shows the CLI's message and selects
// the place it names; a long render can be cancelled.
import fs from 'node:fs';
import path from 'node:path';
import { nearlySame, openPage, runNative, settled, withSession } from './harness.mjs';

const pageFile = (page, name) => page.evaluate(async (n) => Array.from(await softgfx.readFile(n)), name);
const samePng = (bytes, file) => Buffer.compare(Buffer.from(bytes), fs.readFileSync(file)) === 0;

await withSession(async ({ tally, base, browser, scratch }) => {
  const { page, errors } = await openPage(browser, base, 'render.html?scene=builtin:cornell&method=raster&vis=zbuffer&shade=gouraud&size=160x120');
  await settled(page);
  const opts = ['--width', '160', '--height', '120', '--method', 'raster', '--visibility', 'zbuffer', '--shading', 'gouraud'];
  runNative(['render', '--scene', 'cornell', '-o', path.join(scratch, 'a.png'), ...opts], scratch);
  tally.check(samePng(await pageFile(page, 'render-out.png'), path.join(scratch, 'a.png')), 'the built-in Cornell box is the native PNG');
  await page.selectOption('#stage', 'depth');
  await settled(page);
  runNative(['render', '--scene', 'cornell', '-o', path.join(scratch, 'd.png'), ...opts, '--stage', 'depth'], scratch);
  tally.check(samePng(await pageFile(page, 'render-out.png'), path.join(scratch, 'd.png')), 'the depth stage is the native PNG');
  const frame = await page.textContent('#info');
  tally.check(/frame time \(render\)[0-9.]+ ms/.test(frame), 'the frame time is shown', frame);

  // Orbit: drag the picture of a scene file; the page's scene (the camera turned) renders natively
  // to the same bytes.
  await page.selectOption('#stage', '');
  await settled(page);
  await page.selectOption('#scene', 'file:spheres.json');
  await settled(page);
  const bb = await (await page.$('#picture')).boundingBox();
  await page.mouse.move(bb.x + bb.width / 2, bb.y + bb.height / 2);
  await page.mouse.down();
  await page.mouse.move(bb.x + bb.width / 2 - 60, bb.y + bb.height / 2 + 20, { steps: 5 });
  await page.mouse.up();
  await settled(page);
  const q = new URL(page.url()).searchParams;
  tally.check(Number(q.get('az')) > 0 && Number(q.get('el')) > 0, 'dragging the picture turns the camera (az, el in the URL)', page.url());
  fs.writeFileSync(path.join(scratch, 'view.json'), Buffer.from(await pageFile(page, 'docs/scenes/playground-view.json')));
  const view = JSON.parse(fs.readFileSync(path.join(scratch, 'view.json'), 'utf8'));
  tally.check(view.camera.eye[0] !== 0, 'the orbit moved the JSON camera', JSON.stringify(view.camera));
  runNative(['render', 'view.json', '-o', path.join(scratch, 'o.png'), ...opts], scratch);
  fs.writeFileSync(path.join(scratch, 'o-page.png'), Buffer.from(await pageFile(page, 'render-out.png')));
  const cmp = JSON.parse(runNative(['compare', 'o-page.png', 'o.png', '--json'], scratch).stdout);
  // The turned camera has no round coordinates; the spheres' tessellation (portable sin and cos)
  // and everything after it give the native bits.
  tally.check(Buffer.compare(fs.readFileSync(path.join(scratch, 'o-page.png')), fs.readFileSync(path.join(scratch, 'o.png'))) === 0,
    'after the orbit the picture is the native render of the turned scene (the same PNG bytes)', JSON.stringify(cmp));
  await page.keyboard.press('Control+z');
  await settled(page);
  tally.check(new URL(page.url()).searchParams.get('az') === '0', 'undo brings the camera back', page.url());

  // Pinch: two touch pointers moving apart zoom in about the picture's centre (zoom = the fingers'
  // first spread over their last, the URL's state); the picture is the native --view-turn render.
  {
    const pz = await openPage(browser, base, 'render.html?scene=builtin:teapot&method=raster&vis=zbuffer&shade=gouraud&size=160x120', { hasTouch: true });
    await settled(pz.page);
    const box = await (await pz.page.$('#picture')).boundingBox();
    const cx = Math.round(box.x + box.width / 2), cy = Math.round(box.y + box.height / 2);
    const cdp = await pz.page.context().newCDPSession(pz.page);
    const fingers = (d) => [{ x: cx - d, y: cy, id: 1 }, { x: cx + d, y: cy, id: 2 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(20) });
    for (const d of [25, 30, 35, 40]) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(d) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
    await settled(pz.page);
    const pq = new URL(pz.page.url()).searchParams;
    // Spread 40 px, then 80 px: zoom 40/80 = 0.5, the midpoint unmoved (no pan), no orbit.
    tally.check(pq.get('zoom') === '0.5' && Number(pq.get('px')) === 0 && Number(pq.get('py')) === 0 && Number(pq.get('az')) === 0,
      'a pinch zooms the built-in scene by the fingers\' spread ratio (zoom 0.5 in the URL)', pz.page.url());
    runNative(['render', '--scene', 'teapot', '-o', path.join(scratch, 'pz.png'), ...opts, '--view-turn', '0,0,0.5,0,0'], scratch);
    fs.writeFileSync(path.join(scratch, 'pz-page.png'), Buffer.from(await pageFile(pz.page, 'render-out.png')));
    tally.check(Buffer.compare(fs.readFileSync(path.join(scratch, 'pz-page.png')), fs.readFileSync(path.join(scratch, 'pz.png'))) === 0,
      'after the pinch the picture is the native render --view-turn 0,0,0.5,0,0');
    tally.check(pz.errors.length === 0, 'no console error after a pinch', pz.errors.join('\n'));
    await pz.page.close();
  }

  // Orbit of a built-in scene: the page passes the turn to the CLI (--view-turn), and the picture is
  // the native render with the same options (the same PNG bytes).
  {
    const bt = await openPage(browser, base, 'render.html?scene=builtin:teapot&method=raster&vis=zbuffer&shade=gouraud&size=160x120');
    await settled(bt.page);
    const box = await (await bt.page.$('#picture')).boundingBox();
    await bt.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await bt.page.mouse.down();
    await bt.page.mouse.move(box.x + box.width / 2 - 50, box.y + box.height / 2 + 16, { steps: 5 });
    await bt.page.mouse.up();
    await settled(bt.page);
    await bt.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await bt.page.mouse.wheel(0, 100);
    await settled(bt.page);
    const bq = new URL(bt.page.url()).searchParams;
    const turn = ['az', 'el', 'zoom', 'px', 'py'].map((k) => bq.get(k));
    tally.check(Number(turn[0]) > 0 && Number(turn[2]) !== 1, 'dragging and zooming a built-in scene turns its camera', bt.page.url());
    runNative(['render', '--scene', 'teapot', '-o', path.join(scratch, 'bt.png'), ...opts, '--view-turn', turn.join(',')], scratch);
    runNative(['render', '--scene', 'teapot', '-o', path.join(scratch, 'bt0.png'), ...opts], scratch);
    fs.writeFileSync(path.join(scratch, 'bt-page.png'), Buffer.from(await pageFile(bt.page, 'render-out.png')));
    const bcmp = JSON.parse(runNative(['compare', 'bt-page.png', 'bt.png', '--json'], scratch).stdout);
    const moved = JSON.parse(runNative(['compare', 'bt-page.png', 'bt0.png', '--json'], scratch).stdout);
    tally.check(Buffer.compare(fs.readFileSync(path.join(scratch, 'bt-page.png')), fs.readFileSync(path.join(scratch, 'bt.png'))) === 0 && moved.differing_pixels > 0.05 * 160 * 120,
      'an orbited built-in scene is the native render --view-turn with the same options', JSON.stringify(bcmp) + ' ' + JSON.stringify(moved));
    tally.check(bt.errors.length === 0, 'no console error after orbiting a built-in scene', bt.errors.join('\n'));
    await bt.page.close();
  }

  // An error in the edited JSON: the CLI's message, the place selected.
  const broken = fs.readFileSync(path.join(scratch, 'view.json'), 'utf8').replace('"radius": 0.8', '"radius": -1');
  await page.fill('#json', broken);
  await page.click('#apply');
  await settled(page);
  fs.writeFileSync(path.join(scratch, 'broken.json'), broken);
  const native = runNative(['render', 'broken.json', '-o', path.join(scratch, 'x.png')], scratch);
  const shown = await page.textContent('#error');
  const tail = (m) => m.slice(m.indexOf('.json:') + 6).trim();
  const selected = await page.$eval('#json', (t) => t.value.slice(t.selectionStart, t.selectionEnd));
  tally.check(native.code === 2 && tail(shown) === tail(native.stderr), 'an error in the edited scene is the CLI\'s message', shown + '\n' + native.stderr);
  tally.check(selected === '"radius"', 'the key the error names is selected in the editor', selected);

  // Radiosity: the iterations table is the CLI's radiosity_trace.
  {
    const rad = await openPage(browser, base, 'render.html?scene=builtin:cornell&method=radiosity&iter=3&hemi=32&patch=80&size=160x120');
    await settled(rad.page);
    const want = JSON.parse(runNative(['render', '--scene', 'cornell', '-o', path.join(scratch, 'r.png'), '--width', '160', '--height', '120', '--method', 'radiosity',
      '--iterations', '3', '--hemicube-resolution', '32', '--patch-size', '80', '--radiosity-trace', '--json'], scratch).stdout).radiosity_trace;
    const rows = await rad.page.$$eval('#table table tr', (trs) => trs.slice(1).map((tr) => [...tr.cells].slice(1).map((c) => c.textContent)));
    const head = await rad.page.$$eval('#table table tr th', (ths) => ths.slice(1).map((th) => th.textContent));
    const same = rows.length === want.length && rows.every((r, i) => head.every((h, j) => nearlySame(Number(r[j]), want[i][h])));
    tally.check(same, 'the radiosity iterations are the CLI\'s rows', JSON.stringify([head, rows, want]));
    tally.check(rad.errors.length === 0, 'no console error with radiosity', rad.errors.join('\n'));
    await rad.page.close();
  }

  // Cancel: a long render (radiosity with the automatic patch size, which takes minutes in the
  // page; a ray-traced image now takes well under a second) stops, and the next one works.
  await page.selectOption('#scene', 'builtin:cornell');
  await page.selectOption('#size', '640x480');
  await page.selectOption('#method', 'radiosity');
  await page.fill('#patch', '');
  await page.dispatchEvent('#patch', 'change');
  await page.waitForTimeout(1500);
  await page.click('#cancel');
  await settled(page);
  tally.check(/cancelled/.test(await page.textContent('#error')), 'Cancel stops a running render', await page.textContent('#error'));
  await page.selectOption('#method', 'raster');
  await page.selectOption('#size', '160x120');
  await settled(page);
  tally.check((await page.textContent('#error')) === '', 'a render after the cancel works', await page.textContent('#error'));
  tally.check(errors.length === 0, 'no console error on the rendering page', errors.join('\n'));
  await page.close();
});
