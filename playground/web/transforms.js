// Transforms and projections: `softgfx transform EXPR --apply FIGURE --json` for the whole
// product, for each term and for each suffix of the product (the figure after the last k terms,
// the first applied), and `softgfx wireframe teapot --projection P` with the vanishing points.
// The page splits the expression into its terms and composes nothing itself.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const page = new K.PageState({
    e: 'translate(4,1) rotate(30) scale(1.5,1)', f: '0,0 2,0 2,2 1,3 0,2', step: 3,
    proj: 'perspective', vp: 1, fov: 70, angle: 45, from: '1,1.1,1.3',
  }, render);
  const V = K.view(30, 180, 330);
  let result = null, projection = null, pictureUrl = null;
  const lane = new K.Lane((r) => { result = r; draw(); });
  const projLane = new K.Lane((r) => { projection = r; drawProjection(); });
  const terms = (e) => e.match(/[A-Za-z_]+\s*(\([^)]*\))?/g) || [];
  const termCount = () => (result && result.value ? result.value.terms.length : terms(page.get().e).length);
  const steps = K.stepper(page, termCount, { interval: 900 });
  const points = (t) => t.trim().split(/\s+/).filter(Boolean).map((p) => p.split(',').map(Number));

  // The whole product, each term alone and each suffix (k last terms) applied to the figure.
  const fullArgs = (s) => ['transform', s.e, '--apply', s.f, '--json'];
  async function job() {
    const s = page.get();
    const list = terms(s.e);
    const whole = await K.runJson(fullArgs(s));
    const each = [], suffix = [];
    for (const t of list) each.push(await K.runJson(['transform', t, '--json']));
    for (let k = 1; k <= list.length; ++k) suffix.push(await K.runJson(['transform', list.slice(list.length - k).join(' '), '--apply', s.f, '--json']));
    return { whole, each, suffix, terms: list };
  }
  function projArgs(s) {
    const a = ['wireframe', 'teapot', '-o', 'projected.png', '--projection', s.proj, '--width', '560', '--height', '420'];
    if (s.proj === 'perspective') {
      a.push('--fov', String(s.fov));
      if (s.vp) a.push('--vanishing-points');
    }
    if (s.proj === 'perspective' || s.proj === 'parallel') a.push('--view-from', s.from);
    if (s.proj === 'cavalier' || s.proj === 'cabinet') a.push('--angle', String(s.angle));
    a.push('--json');
    return a;
  }
  // The projection's own matrix, as the transform command writes it.
  function projExpr(s) {
    return { perspective: 'perspective(4)', parallel: 'orthographic_front', isometric: 'isometric', cavalier: `cavalier(${s.angle})`,
             cabinet: `cabinet(${s.angle})`, front: 'orthographic_front', top: 'orthographic_top', side: 'orthographic_side' }[s.proj];
  }
  async function projJob() {
    const s = page.get();
    const json = await K.runJson(projArgs(s));
    const bytes = await softgfx.readFile('projected.png');
    const matrix = await K.runJson(['transform', projExpr(s), '--json']);
    return { json, bytes, matrix };
  }

  function render(s) {
    K.field('expr', s.e);
    K.field('figure', s.f);
    $('projection').value = s.proj;
    $('vanishing').checked = !!s.vp;
    $('vanishing').disabled = s.proj !== 'perspective';
    $('fov').value = s.fov;
    $('fov').disabled = s.proj !== 'perspective';
    $('angle').value = s.angle;
    $('angle').disabled = !(s.proj === 'cavalier' || s.proj === 'cabinet');
    K.field('from', s.from);
    $('command').textContent = K.commandLine(fullArgs(s));
    const key = s.e + '|' + s.f;
    if (key !== render.last) { render.last = key; lane.request(job); }
    const pkey = projArgs(s).join(' ');
    if (pkey !== render.lastProj) { render.lastProj = pkey; projLane.request(projJob); }
    draw();
  }

  function matrixTable(container, m) {
    const t = document.createElement('table');
    t.className = 'trace matrix';
    for (const row of m) {
      const tr = t.insertRow();
      for (const v of row) tr.insertCell().textContent = String(v);
    }
    container.textContent = '';
    container.appendChild(t);
  }

  function draw() {
    const s = page.get();
    const g = $('canvas').getContext('2d');
    K.drawGrid(g, V);
    const fig = points(s.f);
    g.lineWidth = 2;
    g.strokeStyle = '#999';
    g.fillStyle = 'rgba(0, 0, 0, 0.06)';
    K.path(g, V, fig, true);
    g.fill();
    g.stroke();
    $('error').textContent = result && result.error ? result.error : '';
    const r = result && result.value;
    const step = steps.show();
    if (r) {
      const dim = Number(r.whole.dim);
      matrixTable($('matrix'), r.whole.matrix);
      if (dim === 2) {
        g.setLineDash([6, 4]);
        g.strokeStyle = '#d0201b';
        K.path(g, V, r.whole.points.map((p) => p.map(Number)), true);
        g.stroke();
        g.setLineDash([]);
      }
      const part = step > 0 ? r.suffix[step - 1] : null;
      if (part && dim === 2) {
        g.strokeStyle = '#2a62c9';
        g.fillStyle = 'rgba(42, 98, 201, 0.15)';
        K.path(g, V, part.points.map((p) => p.map(Number)), true);
        g.fill();
        g.stroke();
        part.points.forEach((p, i) => K.label(g, V, p.map(Number), "v" + i + "'", '#2a62c9'));
      }
      $('partialTitle').textContent = step === 0 ? 'Applied so far: nothing (the identity)'
        : 'Applied so far: ' + r.terms.slice(r.terms.length - step).join(' ');
      if (part) matrixTable($('partial'), part.matrix); else $('partial').textContent = '';
      // The terms, the ones applied so far highlighted (the last term first).
      const t = document.createElement('table');
      t.className = 'trace';
      t.innerHTML = '<tr><th>#</th><th>term</th><th>matrix</th></tr>';
      r.terms.forEach((term, i) => {
        const tr = t.insertRow();
        const order = r.terms.length - i;  // the step at which this term comes in
        if (order <= step) tr.className = order === step ? 'current' : 'applied';
        tr.insertCell().textContent = order;
        tr.insertCell().textContent = term;
        const c = tr.insertCell();
        matrixTable(c, r.each[i].matrix);
        tr.onclick = () => page.commit({ step: order });
      });
      $('terms').textContent = '';
      $('terms').appendChild(t);
      K.traceTable($('points'), (part || { points: [] }).points.map((p, i) => ({ vertex: i, before: fig[i], after: p })), 0, { number: false });
    }
    fig.forEach((p, i) => { K.dot(g, V, p, '#e07b00', 6); K.label(g, V, p, 'v' + i, '#a05000'); });
  }

  function drawProjection() {
    const p = projection;
    if (!p) return;
    if (p.error) { $('projInfo').textContent = p.error; return; }
    const { json, bytes, matrix } = p.value;
    pictureUrl = K.pngUrl(bytes, pictureUrl);
    $('projected').src = pictureUrl;
    const vp = json.vanishing_points;
    $('projInfo').textContent = `${json.projection}: ${json.segments} segments of ${json.faces} faces` +
      (vp ? '; vanishing points (pixels): ' + Object.entries(vp).map(([k, q]) => k + ' (' + q.join(', ') + ')').join(', ') : '');
    $('projExpr').textContent = K.commandLine(['transform', projExpr(page.get()), '--json']);
    matrixTable($('projMatrix'), matrix.matrix);
  }

  $('expr').onchange = (e) => page.commit({ e: e.target.value.trim(), step: terms(e.target.value).length });
  $('figure').onchange = (e) => page.commit({ f: e.target.value.trim() });
  $('projection').onchange = (e) => page.commit({ proj: e.target.value });
  $('vanishing').onchange = (e) => page.commit({ vp: e.target.checked ? 1 : 0 });
  $('fov').onchange = (e) => page.commit({ fov: Number(e.target.value) });
  $('angle').onchange = (e) => page.commit({ angle: Number(e.target.value) });
  $('from').onchange = (e) => page.commit({ from: e.target.value.replace(/\s+/g, '') });
  K.keyboard(page, steps);

  K.draggable($('canvas'), {
    view: () => V,
    handles: () => points(page.get().f).map((p, i) => ({ x: p[0], y: p[1], i })),
    move(h, x, y) {
      const pts = points(page.get().f);
      pts[h.i] = [x, y];
      const f = pts.map((p) => p.join(',')).join(' ');
      if (f !== page.get().f) page.replace({ f });
    },
    end: () => page.commit(),
  });

  // Turning the camera: dragging the picture changes the direction toward the eye (azimuth about
  // y, elevation), written into --view-from.
  K.orbitFrom(page, $('projected'));

  softgfx.ready.then(() => render(page.get()));
})();
