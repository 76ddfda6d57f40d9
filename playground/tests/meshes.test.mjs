// The meshes page: mesh info as the CLI gives it, for an example and for a file opened from disk;
// the edges picture is the native PNG, also after turning it by a drag.
import fs from 'node:fs';
import path from 'node:path';
import { openPage, runNative, settled, sourceDir, withSession } from './harness.mjs';

const pageFile = (page, name) => page.evaluate(async (n) => Array.from(await softgfx.readFile(n)), name);
const shownInfo = (page) => page.$$eval('#info table tr', (trs) => Object.fromEntries(trs.slice(1).map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent])));
const cell = (v) => (v === null ? '' : String(v));

async function infoMatches({ tally, scratch }, page, file, label) {
  const native = JSON.parse(runNative(['mesh', 'info', file, '--json'], scratch).stdout);
  const shown = await shownInfo(page);
  const bad = Object.entries(native).filter(([k, v]) => {
    if (Array.isArray(v)) return shown[k].replace(/[()\s]/g, '').split(',').map(Number).join() !== v.flat().join();
    return typeof v === 'number' ? Number(shown[k]) !== v : shown[k] !== cell(v);
  });
  tally.check(bad.length === 0 && Object.keys(shown).length === Object.keys(native).length, `${label}: mesh info is the CLI's`, JSON.stringify(bad) + ' ' + JSON.stringify(shown));
}

await withSession(async ({ tally, base, browser, scratch }) => {
  const { page, errors } = await openPage(browser, base, 'meshes.html?mesh=examples/meshes/bowtie.ply&proj=perspective&from=1.1,0.75,2');
  await settled(page);
  await infoMatches({ tally, scratch }, page, 'examples/meshes/bowtie.ply', 'bowtie.ply');
  const bb = await (await page.$('#wire')).boundingBox();
  await page.mouse.move(bb.x + bb.width / 2, bb.y + bb.height / 2);
  await page.mouse.down();
  await page.mouse.move(bb.x + bb.width / 2 + 80, bb.y + bb.height / 2 - 30, { steps: 5 });
  await page.mouse.up();
  await settled(page);
  const from = new URL(page.url()).searchParams.get('from');
  tally.check(from !== '1.1,0.75,2', 'dragging the picture turns the view', page.url());
  runNative(['wireframe', 'examples/meshes/bowtie.ply', '-o', path.join(scratch, 'w.png'), '--projection', 'perspective', '--width', '480', '--height', '360', '--topology', '--view-from', from], scratch);
  tally.check(Buffer.compare(Buffer.from(await pageFile(page, 'mesh-wire.png')), fs.readFileSync(path.join(scratch, 'w.png'))) === 0, 'the turned edges picture is the native PNG');
  await page.setInputFiles('#meshFile', path.join(sourceDir, 'examples/meshes/cube.off'));
  await page.waitForFunction(() => new URL(location.href).searchParams.get('mesh') === 'uploads/cube.off');
  await settled(page);
  await infoMatches({ tally, scratch }, page, 'examples/meshes/cube.off', 'cube.off opened from disk');
  await page.selectOption('#projection', 'isometric');
  await settled(page);
  await page.keyboard.press('Control+z');
  await settled(page);
  tally.check(new URL(page.url()).searchParams.get('proj') === 'perspective', 'undo works from the list just used', page.url());
  // The boundary loops and non-manifold edges listed as the CLI's --elements gives them, for the
  // open box (one loop, its 4 rim edges) and a fin of three triangles on one edge (uploaded).
  fs.writeFileSync(path.join(scratch, 'fin.obj'), 'v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n');
  for (const [file, upload, loops, nonManifold] of [['examples/meshes/open_box.obj', false, 1, 0], [path.join(scratch, 'fin.obj'), true, 1, 1]]) {
    if (upload) {
      await page.setInputFiles('#meshFile', file);
      await page.waitForFunction(() => new URL(location.href).searchParams.get('mesh') === 'uploads/fin.obj');
    } else {
      await page.selectOption('#mesh', file);
    }
    await settled(page);
    const native = JSON.parse(runNative(['mesh', 'info', file, '--elements', '--json'], scratch).stdout);
    const pairs = (es) => es.map((e) => e.join('-')).join(' ');
    const wantLoops = native.boundary_loop_edges.map((l, k) => `boundary loop ${k + 1} (${l.length} edges): ${pairs(l)}`).join('\n');
    const name = path.basename(file);
    tally.check(native.boundary_loop_edges.length === loops && native.non_manifold_edge_list.length === nonManifold,
      `${name}: the CLI lists ${loops} boundary loop(s) and ${nonManifold} non-manifold edge(s)`, JSON.stringify(native));
    tally.check(await page.textContent('#loops') === wantLoops, `${name}: the page lists the CLI's boundary loops`, await page.textContent('#loops'));
    tally.check(await page.textContent('#nonManifold') === (nonManifold ? 'non-manifold edges: ' + pairs(native.non_manifold_edge_list) : 'no non-manifold edge'),
      `${name}: the page lists the CLI's non-manifold edges`, await page.textContent('#nonManifold'));
    const wireFrom = new URL(page.url()).searchParams.get('from'), proj = new URL(page.url()).searchParams.get('proj');
    runNative(['wireframe', file, '-o', path.join(scratch, 't.png'), '--projection', proj, '--width', '480', '--height', '360', '--topology',
      ...(proj === 'perspective' || proj === 'parallel' ? ['--view-from', wireFrom] : [])], scratch);
    tally.check(Buffer.compare(Buffer.from(await pageFile(page, 'mesh-wire.png')), fs.readFileSync(path.join(scratch, 't.png'))) === 0,
      `${name}: the edges picture with the boundary and non-manifold edges marked is the native PNG`);
  }
  // The face normals: a length typed in the field draws them (the native PNG with --normals) and
  // lists each segment as the CLI's --json gives it (the numbers as the CLI wrote them).
  await page.selectOption('#mesh', 'examples/meshes/cube.off');
  await settled(page);
  await page.fill('#normalsLength', '0.5');
  await page.press('#normalsLength', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('normals') === '0.5');
  await settled(page);
  {
    const q = new URL(page.url()).searchParams;
    const args = ['wireframe', 'examples/meshes/cube.off', '-o', path.join(scratch, 'n.png'), '--projection', q.get('proj'), '--width', '480', '--height', '360', '--topology',
      ...(q.get('proj') === 'perspective' || q.get('proj') === 'parallel' ? ['--view-from', q.get('from')] : []), '--normals', '0.5', '--json'];
    const out = runNative(args, scratch).stdout;
    const native = JSON.parse(out);
    // Each {"face":F,"from":[..],"to":[..]} of the CLI's text, as the page lists it.
    const written = [...out.matchAll(/\{"face":([0-9]+),"from":\[([^\]]*)\],"to":\[([^\]]*)\]\}/g)]
      .map((m) => `face ${m[1]}: (${m[2].split(',').join(', ')}) → (${m[3].split(',').join(', ')})`);
    const want = `${native.normals.length} face normals (green)\n` + written.join('\n');
    tally.check(native.normals.length === 6 && written.length === 6, 'the CLI gives the cube\'s 6 face normals', out);
    tally.check(await page.textContent('#normalList') === want, "the page lists the CLI's normals (centroid → tip)", await page.textContent('#normalList') + '\n/\n' + want);
    tally.check(Buffer.compare(Buffer.from(await pageFile(page, 'mesh-wire.png')), fs.readFileSync(path.join(scratch, 'n.png'))) === 0,
      'the edges picture with the normals drawn is the native PNG');
  }
  tally.check(errors.length === 0, 'no console error on the meshes page', errors.join('\n'));
  await page.close();
});
