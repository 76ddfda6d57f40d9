// Rendering: `softgfx render` on a built-in scene, a scene file of the docs, the edited JSON or a
// mesh from disk, with every method, visibility method, shading and pipeline stage, the
// radiosity iterations and the frame time of --json.  Orbit, pan and zoom move the JSON's camera
// (eye and target) before the page hands the scene to the CLI; the picture is the CLI's file.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const BUILTIN = ['cornell', 'teapot', 'glass'];
  const FILES = ['spheres.json', 'brushed-metal.json', 'teapot-lines.json', 'visibility-crossing.json', 'visibility-cycle.json',
                 'visibility-glass.json', 'depth-ties.json', 'stage-clip.json'];
  const page = new K.PageState({
    scene: 'file:spheres.json', method: 'raster', vis: 'zbuffer', shade: 'phong', stage: '', iter: 0, hemi: 32, patch: '', size: '320x240',
    az: 0, el: 0, zoom: 1, px: 0, py: 0, json: '',
  }, render);
  for (const b of BUILTIN) $('scene').add(new Option('built-in: ' + b, 'builtin:' + b));
  for (const f of FILES) $('scene').add(new Option('docs/scenes/' + f, 'file:' + f));
  $('scene').add(new Option('the edited JSON', 'edited'));
  let result = null, pictureUrl = null;
  const texts = new Map();  // file -> its JSON text, read once from the page's file system
  const lane = new K.Lane((r) => { result = r; draw(); });

  async function sceneText(s) {
    if (s.scene === 'edited') return s.json;
    if (!s.scene.startsWith('file:')) return null;
    const name = s.scene.slice(5);
    if (!texts.has(name)) texts.set(name, new TextDecoder().decode(await softgfx.readFile('docs/scenes/' + name)));
    return texts.get(name);
  }
  // The camera turned about its target (azimuth about y, elevation), its distance scaled and both
  // points moved across the view (pan); the JSON is otherwise handed over as it is.
  function withView(text, s) {
    if (!s.az && !s.el && s.zoom === 1 && !s.px && !s.py) return text;
    let scene;
    try { scene = JSON.parse(text); } catch (x) { return text; }
    const cam = scene.camera;
    if (!cam || !Array.isArray(cam.eye)) return text;
    const target = Array.isArray(cam.target) ? cam.target : [0, 0, 0];
    const v = cam.eye.map((e, i) => e - target[i]);
    const r = Math.hypot(...v) * s.zoom;
    const theta = Math.atan2(v[0], v[2]) + s.az * Math.PI / 180;
    const phi = Math.max(-1.5, Math.min(1.5, Math.asin(v[1] / (Math.hypot(...v) || 1)) + s.el * Math.PI / 180));
    const right = [Math.cos(theta), 0, -Math.sin(theta)];
    const shift = right.map((c, i) => (c * s.px + (i === 1 ? s.py : 0)) * r * 0.1);
    const t2 = target.map((c, i) => c + shift[i]);
    cam.target = t2;
    cam.eye = [t2[0] + r * Math.cos(phi) * Math.sin(theta), t2[1] + r * Math.sin(phi), t2[2] + r * Math.cos(phi) * Math.cos(theta)];
    return JSON.stringify(scene, null, 1);
  }
  function renderArgs(s, sceneArg) {
    const [w, h] = s.size.split('x');
    const stage = s.method === 'raster' && s.stage;
    const out = stage === 'bsp' ? 'render-out.svg' : 'render-out.png';
    const a = ['render', ...sceneArg, '-o', out, '--width', w, '--height', h, '--method', s.method];
    if (s.method === 'raster') a.push('--visibility', s.vis, '--shading', s.shade);
    if (stage) a.push('--stage', stage);
    if (s.method === 'radiosity') {
      a.push('--iterations', String(s.iter), '--hemicube-resolution', String(s.hemi));
      if (s.patch) a.push('--patch-size', s.patch);
      a.push('--radiosity-trace');
    }
    a.push('--json');
    return a;
  }
  async function job() {
    const s = page.get();
    const text = await sceneText(s);
    let sceneArg;
    // A built-in scene has no JSON here: the CLI turns its camera (--view-turn, the same orbit, zoom and pan).
    if (text === null) sceneArg = ['--scene', s.scene.slice(8), ...(s.az || s.el || s.zoom !== 1 || s.px || s.py ? ['--view-turn', [s.az, s.el, s.zoom, s.px, s.py].join(',')] : [])];
    else {
      // Beside the docs' scenes, so that the files a scene names are found as they are.
      await softgfx.writeFile('docs/scenes/playground-view.json', withView(text, s));
      sceneArg = ['docs/scenes/playground-view.json'];
    }
    const args = renderArgs(s, sceneArg);
    const r = await softgfx.run(args);
    if (r.code !== 0) return { args, error: r.stderr.trim() };
    const json = K.parseKeepingNumbers(r.stdout);
    const bytes = await softgfx.readFile(json.output);
    return { args, json, bytes, svg: json.output.endsWith('.svg') };
  }

  function render(s) {
    $('scene').value = s.scene;
    $('method').value = s.method;
    $('visibility').value = s.vis;
    $('shading').value = s.shade;
    $('stage').value = s.stage;
    $('iterations').value = s.iter;
    $('iterValue').textContent = s.iter === 0 ? ' until converged' : ' ' + s.iter;
    $('size').value = s.size;
    $('visLabel').hidden = $('shadeLabel').hidden = $('stageLabel').hidden = s.method !== 'raster';
    $('radiosityTools').hidden = s.method !== 'radiosity';
    $('hemi').value = String(s.hemi);
    K.field('patch', s.patch);
    const builtin = s.scene.startsWith('builtin:');
    $('editorNote').textContent = builtin ? 'A built-in scene has no JSON here (its camera is turned by render --view-turn): choose a scene file to edit it.'
      : 'Edit and render (Ctrl+Enter); an error names the place in the JSON, which is selected.';
    $('json').disabled = builtin;
    sceneText(s).then((t) => { if (document.activeElement !== $('json')) $('json').value = t === null ? '' : t; });
    $('status').textContent = 'rendering…';
    lane.request(job);
  }

  // The place an error names: "FILE:LINE:COL: ..." or a path such as objects[2].radius.
  function selectErrorPlace(message) {
    const ta = $('json');
    const text = ta.value;
    let at = -1, len = 1;
    const lc = message.match(/\.json:(\d+):(\d+):/);
    if (lc) {
      const lines = text.split('\n');
      at = lines.slice(0, Number(lc[1]) - 1).reduce((n, l) => n + l.length + 1, 0) + Number(lc[2]) - 1;
    } else {
      const path = message.match(/\.json: ([A-Za-z_][\w]*(?:\[\d+\])?(?:\.[A-Za-z_][\w]*(?:\[\d+\])?)*):/);
      if (path) {
        at = 0;
        for (const part of path[1].split('.')) {
          const m = part.match(/^(\w+)(?:\[(\d+)\])?$/);
          const k = text.indexOf('"' + m[1] + '"', at);
          if (k < 0) break;
          at = k;
          len = m[1].length + 2;
          if (m[2] !== undefined) {
            // Skip to the item: the (index + 1)-th '{' after the key.
            let j = at;
            for (let n = 0; n <= Number(m[2]) && j >= 0; ++n) j = text.indexOf('{', j + 1);
            if (j >= 0) at = j;
          }
        }
      }
    }
    if (at >= 0 && !ta.disabled) { ta.focus(); ta.setSelectionRange(at, Math.min(text.length, at + len)); }
  }

  function draw() {
    const r = result && result.value;
    const err = result && (result.error || (r && r.error));
    $('error').textContent = err || '';
    $('status').textContent = '';
    if (err) {
      if (r && r.args) $('command').textContent = K.commandLine(r.args);
      if (page.get().scene === 'edited') selectErrorPlace(err);
      return;
    }
    if (!r) return;
    $('command').textContent = K.commandLine(r.args);
    if (pictureUrl) URL.revokeObjectURL(pictureUrl);
    pictureUrl = URL.createObjectURL(new Blob([r.bytes], { type: r.svg ? 'image/svg+xml' : 'image/png' }));
    $('picture').src = pictureUrl;
    const j = r.json;
    $('legend').textContent = j.stage ? j.stage.legend : '';
    const t = j.time_ms || {};
    const rows = [
      { what: 'frame time (render)', value: t.render + ' ms' },
      { what: 'load, build', value: t.load + ' ms, ' + t.build + ' ms' },
      { what: 'size', value: j.width + ' × ' + j.height },
      { what: 'triangles', value: j.triangles },
    ];
    if (j.geometry) rows.push({ what: 'geometry', value: Object.entries(j.geometry).map(([k, v]) => k + ' ' + v).join(', ') });
    if (j.visibility) rows.push({ what: 'visibility', value: Object.entries(j.visibility).filter(([k]) => k !== 'time_ms').map(([k, v]) => k + ' ' + v).join(', ') });
    if (j.rays) rows.push({ what: 'rays', value: K.cell(j.rays) });
    K.traceTable($('info'), rows, 0, { number: false });
    const it = j.radiosity_trace || [];
    $('traceTitle').hidden = !it.length;
    if (it.length) K.traceTable($('table'), it, it.length); else $('table').textContent = '';
  }

  const commitView = (patch) => page.commit(patch);
  $('scene').onchange = (e) => {
    const v = e.target.value;
    if (v === 'edited') page.commit({ scene: 'edited', json: $('json').value });
    else page.commit({ scene: v, az: 0, el: 0, zoom: 1, px: 0, py: 0 });
  };
  $('method').onchange = (e) => page.commit({ method: e.target.value });
  $('visibility').onchange = (e) => page.commit({ vis: e.target.value });
  $('shading').onchange = (e) => page.commit({ shade: e.target.value });
  $('stage').onchange = (e) => page.commit({ stage: e.target.value });
  $('iterations').onchange = (e) => page.commit({ iter: Number(e.target.value) });
  $('size').onchange = (e) => page.commit({ size: e.target.value });
  $('hemi').onchange = (e) => page.commit({ hemi: Number(e.target.value) });
  $('patch').onchange = (e) => page.commit({ patch: e.target.value.trim() });
  const applyEdit = () => page.commit({ scene: 'edited', json: $('json').value });
  $('apply').onclick = applyEdit;
  $('json').addEventListener('keydown', (e) => { if ((e.ctrlKey || e.metaKey) && e.key === 'Enter') { e.preventDefault(); applyEdit(); } });
  $('cancel').onclick = () => lane.cancel();
  $('resetView').onclick = () => commitView({ az: 0, el: 0, zoom: 1, px: 0, py: 0 });
  K.keyboard(page, null, { Escape: () => lane.cancel(), 0: () => commitView({ az: 0, el: 0, zoom: 1, px: 0, py: 0 }) });

  // A mesh from disk: written into the page's file system and framed by a scene of its own (the
  // camera from `mesh info`'s bounds).
  $('meshFile').onchange = async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    const name = 'uploads/' + file.name.replace(/[^\w.-]/g, '_');
    await softgfx.writeFile(name, new Uint8Array(await file.arrayBuffer()));
    const info = await softgfx.run(['mesh', 'info', name, '--json']);
    if (info.code !== 0) { $('error').textContent = info.stderr.trim(); return; }
    const b = JSON.parse(info.stdout).bounds;
    const c = b[0].map((v, i) => (v + b[1][i]) / 2);
    const size = Math.hypot(...b[1].map((v, i) => v - b[0][i])) || 1;
    const scene = {
      camera: { eye: [c[0] + size * 0.9, c[1] + size * 0.6, c[2] + size * 1.4], target: c, fov_y: 40 },
      image: { width: 320, height: 240, background: [0.1, 0.1, 0.12] },
      ambient: [0.1, 0.1, 0.1],
      lights: [{ type: 'point', position: [c[0] + size, c[1] + 2 * size, c[2] + 2 * size], color: [1, 1, 1] }],
      materials: { mesh: { color: [0.8, 0.75, 0.7] } },
      objects: [{ type: 'mesh', file: '../../' + name, material: 'mesh' }],
    };
    page.commit({ scene: 'edited', json: JSON.stringify(scene, null, 1), az: 0, el: 0, zoom: 1, px: 0, py: 0 });
  };

  // Orbit (drag), pan (Shift+drag, or two pointers), zoom (wheel, or a pinch) on the picture.
  (function gestures() {
    const img = $('picture');
    const pointers = new Map();
    let start = null;
    const snapshot = () => {
      const s = page.get();
      const pts = [...pointers.values()];
      const mid = pts.reduce((m, p) => [m[0] + p[0] / pts.length, m[1] + p[1] / pts.length], [0, 0]);
      const spread = pts.length > 1 ? Math.hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]) : 0;
      return { s, mid, spread, n: pts.length };
    };
    img.addEventListener('pointerdown', (e) => {
      pointers.set(e.pointerId, [e.clientX, e.clientY]);
      img.setPointerCapture(e.pointerId);
      start = { ...snapshot(), shift: e.shiftKey };
      e.preventDefault();
    });
    img.addEventListener('pointermove', (e) => {
      if (!start || !pointers.has(e.pointerId)) return;
      pointers.set(e.pointerId, [e.clientX, e.clientY]);
      const now = snapshot();
      if (now.n !== start.n) { start = { ...now, shift: start.shift }; return; }
      const dx = now.mid[0] - start.mid[0], dy = now.mid[1] - start.mid[1];
      const round = (v) => Math.round(v * 100) / 100;
      const s0 = start.s;
      if (now.n > 1 || start.shift) {
        const zoom = now.n > 1 && start.spread ? round(s0.zoom * start.spread / Math.max(1, now.spread)) : s0.zoom;
        page.replace({ px: round(s0.px - dx / 100), py: round(s0.py + dy / 100), zoom });
      } else {
        page.replace({ az: Math.round(s0.az - dx / 2), el: Math.max(-80, Math.min(80, Math.round(s0.el + dy / 2))) });
      }
    });
    const stop = (e) => {
      pointers.delete(e.pointerId);
      if (pointers.size === 0 && start) { start = null; page.commit(); }
    };
    img.addEventListener('pointerup', stop);
    img.addEventListener('pointercancel', stop);
    img.addEventListener('wheel', (e) => {
      e.preventDefault();
      const zoom = Math.round(page.get().zoom * (e.deltaY > 0 ? 1.1 : 1 / 1.1) * 100) / 100;
      page.commit({ zoom: Math.max(0.1, Math.min(10, zoom)) });
    }, { passive: false });
  })();

  softgfx.ready.then(() => render(page.get()));
})();
