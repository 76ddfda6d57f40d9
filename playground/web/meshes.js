// Meshes: `softgfx mesh info FILE --json` (counts, Euler characteristic, boundary loops,
// non-manifold edges and vertices, orientation), `softgfx wireframe FILE` in a chosen projection
// and direction, and the normals stage of `softgfx render` on a scene framing the mesh (its bounds
// from mesh info); with a normals length, `wireframe --normals LENGTH` also draws each face's
// normal from its centroid and lists the segments (--json).  A mesh from disk is written into the page's file system first.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const EXAMPLES = ['open_box.obj', 'bowtie.ply', 'cube.off', 'tetra.stl', 'boxes.gltf', '../../docs/scenes/house.obj'];
  const page = new K.PageState({ mesh: 'examples/meshes/open_box.obj', proj: 'perspective', from: '1.1,0.75,2', normals: '' }, render);
  for (const e of EXAMPLES) {
    const p = ('examples/meshes/' + e).replace('examples/meshes/../../', '');
    $('mesh').add(new Option(p, p));
  }
  let result = null, wireUrl = null, normalsUrl = null;
  const lane = new K.Lane((r) => { result = r; draw(); });
  // --topology: the CLI draws the boundary edges (orange) and the non-manifold edges (red) over the wireframe.
  const wireArgs = (s) => ['wireframe', s.mesh, '-o', 'mesh-wire.png', '--projection', s.proj, '--width', '480', '--height', '360', '--topology',
    ...(s.proj === 'perspective' || s.proj === 'parallel' ? ['--view-from', s.from] : []),
    ...(s.normals ? ['--normals', s.normals] : []), '--json'];
  const infoArgs = (s) => ['mesh', 'info', s.mesh, '--elements', '--json'];
  const normalsArgs = () => ['render', 'mesh-view.json', '-o', 'mesh-normals.png', '--stage', 'normals', '--width', '320', '--height', '240', '--cull', 'off', '--json'];
  // A scene that frames the mesh: the camera looks at the centre of its bounds from --view-from.
  function framingScene(s, bounds) {
    const c = bounds[0].map((v, i) => (v + bounds[1][i]) / 2);
    const size = Math.hypot(...bounds[1].map((v, i) => v - bounds[0][i])) || 1;
    const d = s.from.split(',').map(Number);
    const n = Math.hypot(...d) || 1;
    const eye = c.map((v, i) => v + d[i] / n * size * 1.6);
    return JSON.stringify({
      camera: { eye, target: c, fov_y: 40 },
      image: { width: 320, height: 240 },
      lights: [{ type: 'point', position: eye, color: [1, 1, 1] }],
      materials: { m: { color: [0.8, 0.8, 0.8] } },
      objects: [{ type: 'mesh', file: s.mesh, material: 'm' }],
    }, null, 1);
  }
  async function job() {
    const s = page.get();
    const info = await K.runJson(infoArgs(s));
    const wire = await K.runJson(wireArgs(s));
    const wireBytes = await softgfx.readFile('mesh-wire.png');
    let normals = null, normalsError = '';
    try {
      await softgfx.writeFile('mesh-view.json', framingScene(s, info.bounds));
      await K.runJson(normalsArgs());
      normals = await softgfx.readFile('mesh-normals.png');
    } catch (x) { normalsError = x.message; }
    return { info, wire, wireBytes, normals, normalsError };
  }

  function render(s) {
    if (![...$('mesh').options].some((o) => o.value === s.mesh)) $('mesh').add(new Option(s.mesh, s.mesh));
    $('mesh').value = s.mesh;
    $('projection').value = s.proj;
    K.field('from', s.from);
  K.field('normalsLength', s.normals);
    $('command').textContent = K.commandLine(infoArgs(s));
    $('wireCommand').textContent = K.commandLine(wireArgs(s));
    $('normalsCommand').textContent = K.commandLine(normalsArgs()) + '   (mesh-view.json: the mesh, the camera at its bounds)';
    lane.request(job);
  }

  function draw() {
    $('error').textContent = result && result.error ? result.error : '';
    const r = result && result.value;
    if (!r) return;
    const lists = new Set(['boundary_loop_edges', 'non_manifold_edge_list']);
    const rows = Object.entries(r.info).filter(([k]) => !lists.has(k)).map(([k, v]) => ({ field: k, value: v }));
    K.traceTable($('info'), rows, 0, { number: false });
    // The edges behind the counts, as vertex index pairs (0-based), from --elements.
    const pairs = (es) => es.map((e) => e.join('-')).join(' ');
    $('loops').textContent = r.info.boundary_loop_edges.map((l, k) => `boundary loop ${k + 1} (${l.length} edges): ${pairs(l)}`).join('\n');
    $('nonManifold').textContent = r.info.non_manifold_edge_list.length ? 'non-manifold edges: ' + pairs(r.info.non_manifold_edge_list) : 'no non-manifold edge';
    // The normals the CLI drew (green), each from the face's centroid to centroid + length · n.
    const normals = r.wire.normals || [];
    const shown = normals.slice(0, 200).map((n) => `face ${K.cell(n.face)}: ${K.cell(n.from)} → ${K.cell(n.to)}`);
    if (normals.length > shown.length) shown.push(`… ${normals.length - shown.length} more`);
    $('normalList').textContent = r.wire.normals ? `${normals.length} face normals (green)\n` + shown.join('\n') : '';
    wireUrl = K.pngUrl(r.wireBytes, wireUrl);
    $('wire').src = wireUrl;
    if (r.normals) { normalsUrl = K.pngUrl(r.normals, normalsUrl); $('normals').src = normalsUrl; }
    else $('error').textContent = r.normalsError;
  }

  $('mesh').onchange = (e) => page.commit({ mesh: e.target.value });
  $('projection').onchange = (e) => page.commit({ proj: e.target.value });
  $('from').onchange = (e) => page.commit({ from: e.target.value.replace(/\s+/g, '') });
  $('normalsLength').onchange = (e) => page.commit({ normals: e.target.value.trim() });
  K.keyboard(page, null);
  $('meshFile').onchange = async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    const name = 'uploads/' + file.name.replace(/[^\w.-]/g, '_');
    await softgfx.writeFile(name, new Uint8Array(await file.arrayBuffer()));
    page.commit({ mesh: name });
  };

  // Turning the view: dragging the picture changes the direction toward the eye.
  K.orbitFrom(page, $('wire'));

  softgfx.ready.then(() => render(page.get()));
})();
