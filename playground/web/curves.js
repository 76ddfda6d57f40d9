// Curves: `softgfx curve bezier|bspline|hermite|lagrange` sampled for the curve, evaluated with
// --trace at t for de Casteljau's or de Boor's construction, and drawn by the CLI itself (--png,
// with the B-spline's knots); the teapot's Bézier patches from `softgfx wireframe teapot`.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const DEFAULTS = {
    bezier: '0,0 2,5 6,5 8,1', bspline: '0,0 1,4 4,5 6,1 9,3 10,0', hermite: '0,0 8,1', lagrange: '0,0 2,4 5,3 8,5',
  };
  const page = new K.PageState({ kind: 'bezier', p: DEFAULTS.bezier, t: 0.4, degree: 3, knots: '', tan: '6,8 6,-8', step: 0, net: 0 }, render);
  const V = K.view(44, 60, 360);
  let result = null, pictureUrl = null, teapotUrl = null;
  const lane = new K.Lane((r) => { result = r; draw(); });
  const teapotLane = new K.Lane((r) => {
    if (r.value) { teapotUrl = K.pngUrl(r.value, teapotUrl); $('teapot').src = teapotUrl; }
  });
  const trace = () => (result && result.value && result.value.at.trace) || [];
  const steps = K.stepper(page, () => trace().length, { interval: 350 });
  const points = (t) => t.trim().split(/\s+/).filter(Boolean).map((p) => p.split(',').map(Number));
  const fmt = (pts) => pts.map((p) => p.join(',')).join(' ');

  function curveArgs(s) {
    const a = ['curve', s.kind, '--points', s.p];
    if (s.kind === 'bspline') { a.push('--degree', String(s.degree)); if (s.knots) a.push('--knots', s.knots); }
    if (s.kind === 'hermite') a.push('--tangents', s.tan);
    return a;
  }
  // Lagrange takes an abscissa: t runs over [min x, max x] of the nodes.
  function atValue(s) {
    if (s.kind !== 'lagrange') return String(s.t);
    const xs = points(s.p).map((p) => p[0]);
    const lo = Math.min(...xs), hi = Math.max(...xs);
    return String(Math.round((lo + s.t * (hi - lo)) * 1e6) / 1e6);
  }
  const traced = (s) => s.kind === 'bezier' || s.kind === 'bspline';
  async function job() {
    const s = page.get();
    const base = curveArgs(s);
    // The B-spline's joints (interior knots) with their continuity come with the samples (--joints).
    const samples = await K.runJson([...base, '--samples', '121', ...(s.kind === 'bspline' ? ['--joints'] : []), '--json']);
    const atArgs = [...base, '--at', atValue(s), ...(traced(s) ? ['--trace'] : []), '--json'];
    const at = await K.runJson(atArgs);
    const pic = [...base, '--at', atValue(s), '--png', 'curve.png', '--json'];
    await K.runJson(pic);
    const png = await softgfx.readFile('curve.png');
    return { samples, at, atArgs, pic, png };
  }
  const teapotArgs = (s) => ['wireframe', 'teapot', '-o', 'teapot.png', '--projection', 'isometric', '--width', '480', '--height', '360', '--segments', '6', ...(s.net ? ['--control-polygon'] : []), '--json'];

  function render(s) {
    $('kind').value = s.kind;
    K.field('points', s.p);
    $('bsplineTools').hidden = s.kind !== 'bspline';
    $('hermiteTools').hidden = s.kind !== 'hermite';
    K.field('degree', s.degree);
    K.field('knots', s.knots);
    K.field('tangents', s.tan);
    $('t').value = s.t;
    $('net').checked = !!s.net;
    $('tValue').textContent = s.kind === 'lagrange' ? 'x = ' + atValue(s) : 't = ' + s.t;
    const key = JSON.stringify([curveArgs(s), s.t]);
    if (key !== render.last) { render.last = key; lane.request(job); }
    const tkey = teapotArgs(s).join(' ');
    if (tkey !== render.lastTeapot) {
      render.lastTeapot = tkey;
      teapotLane.request(async () => { await K.runJson(teapotArgs(s)); return softgfx.readFile('teapot.png'); });
      $('teapotCommand').textContent = K.commandLine(teapotArgs(s));
    }
    draw();
  }

  // The handles: control points, and for Hermite the tangent tips at P + T/3.
  function handles() {
    const s = page.get();
    const hs = points(s.p).map((p, i) => ({ x: p[0], y: p[1], i }));
    if (s.kind === 'hermite') {
      const P = points(s.p), T = points(s.tan);
      T.forEach((t, j) => { if (P[j]) hs.push({ x: P[j][0] + t[0] / 3, y: P[j][1] + t[1] / 3, tangent: j }); });
    }
    return hs;
  }

  const COLORS = ['#888', '#2a62c9', '#1a9641', '#d95f02', '#7570b3', '#e7298a', '#66a61e'];
  function draw() {
    const s = page.get();
    const g = $('canvas').getContext('2d');
    K.drawGrid(g, V);
    const P = points(s.p);
    g.strokeStyle = '#bbb';
    g.lineWidth = 1;
    g.setLineDash([4, 4]);
    if (s.kind !== 'lagrange') { K.path(g, V, P); g.stroke(); }
    g.setLineDash([]);
    $('error').textContent = result && result.error ? result.error : '';
    const r = result && result.value;
    const step = steps.show();
    if (r) {
      $('command').textContent = K.commandLine(r.atArgs);
      g.strokeStyle = '#d0201b';
      g.lineWidth = 2.5;
      K.path(g, V, r.samples.points.map((p) => p.map(Number)));
      g.stroke();
      // The construction: the points of each level r up to the current step, joined.
      const rows = trace();
      const shown = rows.slice(0, step);
      const levels = new Map();
      for (const row of shown) {
        if (!levels.has(Number(row.r))) levels.set(Number(row.r), []);
        levels.get(Number(row.r)).push([Number(row.x), Number(row.y)]);
      }
      for (const [lv, pts] of levels) {
        if (lv === 0) continue;
        g.strokeStyle = COLORS[lv % COLORS.length];
        g.lineWidth = 1.5;
        K.path(g, V, pts);
        g.stroke();
        for (const p of pts) K.dot(g, V, p, COLORS[lv % COLORS.length], 4);
      }
      if (step > 0) {
        const row = rows[step - 1];
        K.dot(g, V, [Number(row.x), Number(row.y)], '#f0b400', 7);
        K.label(g, V, [Number(row.x), Number(row.y)], `P${row.i}^${row.r}`, '#805c00');
      }
      // Each joint of the B-spline: its point and the continuity class the CLI found there.
      const joints = r.samples.joints || [];
      for (const j of joints) {
        const q = j.point.map(Number);
        // A ring (a control point may lie there) and the class below it, clear of the point's name.
        g.strokeStyle = j.c1 ? '#1a9641' : j.g1 ? '#2a62c9' : '#d0201b';
        g.lineWidth = 2;
        g.beginPath();
        g.arc(...K.toScreen(V, q[0], q[1]), 10, 0, 2 * Math.PI);
        g.stroke();
        K.label(g, V, q, j.continuity, g.strokeStyle, 8, 22);
      }
      $('joints').textContent = joints.length === 0 ? '' : 'Joints: ' + joints.map((j) =>
        `t = ${j.t} (multiplicity ${j.multiplicity}): ${j.continuity}, tangent angle ${j.tangent_angle}°` + (j.c0 ? '' : `, gap ${j.gap}`)).join('; ');
      const at = r.at.points ? r.at.points[0] : r.at.y !== undefined ? [Number(atValue(s)), r.at.y] : null;
      if (at && (step >= rows.length)) K.dot(g, V, at.map(Number), '#000', 6);
      $('at').textContent = s.kind === 'lagrange' ? `y(${atValue(s)}) = ${r.at.y}`
        : `C(${s.t}) = (${r.at.points[0].join(', ')})` + (r.at.span !== undefined ? `; knot span ${r.at.span}` : '');
      $('traceTitle').textContent = s.kind === 'bezier' ? "de Casteljau: the points P_i^r level by level"
        : s.kind === 'bspline' ? "de Boor: the span's points with their alphas, level by level" : 'No construction is traced for this curve';
      K.traceTable($('table'), rows, step, { columns: ['r', 'i', 'x', 'y', 'alpha'], onPick: (k) => page.commit({ step: k }) });
      pictureUrl = K.pngUrl(r.png, pictureUrl);
      $('picture').src = pictureUrl;
      $('pictureCommand').textContent = K.commandLine(r.pic);
    }
    if (s.kind === 'hermite') {
      const T = points(s.tan);
      g.strokeStyle = '#1a9641';
      g.lineWidth = 2;
      T.forEach((t, j) => { if (P[j]) { K.path(g, V, [P[j], [P[j][0] + t[0] / 3, P[j][1] + t[1] / 3]]); g.stroke(); } });
    }
    for (const h of handles()) {
      K.dot(g, V, [h.x, h.y], h.tangent === undefined ? '#e07b00' : '#1a9641', 6);
      if (h.tangent === undefined) K.label(g, V, [h.x, h.y], 'P' + h.i, '#a05000');
    }
  }

  $('kind').onchange = (e) => page.commit({ kind: e.target.value, p: DEFAULTS[e.target.value], knots: '', step: 0 });
  $('points').onchange = (e) => page.commit({ p: e.target.value.trim(), step: 0 });
  $('degree').onchange = (e) => page.commit({ degree: Number(e.target.value), step: 0 });
  $('knots').onchange = (e) => page.commit({ knots: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('tangents').onchange = (e) => page.commit({ tan: e.target.value.trim() });
  $('t').oninput = (e) => page.replace({ t: Number(e.target.value), step: 0 });
  $('t').onchange = (e) => page.commit({ t: Number(e.target.value), step: 0 });
  $('net').onchange = (e) => page.commit({ net: e.target.checked ? 1 : 0 });
  K.keyboard(page, steps);

  // Points snap to quarter units.
  const quarter = (v) => Math.round(v * 4) / 4;
  K.draggable($('canvas'), {
    view: () => V,
    snap: false,
    handles,
    move(h, x, y) {
      const s = page.get();
      if (h.tangent !== undefined) {
        const P = points(s.p), T = points(s.tan);
        T[h.tangent] = [quarter(3 * (x - P[h.tangent][0])), quarter(3 * (y - P[h.tangent][1]))];
        if (fmt(T) !== s.tan) page.replace({ tan: fmt(T) });
        return;
      }
      const P = points(s.p);
      P[h.i] = [quarter(x), quarter(y)];
      if (fmt(P) !== s.p) page.replace({ p: fmt(P), step: 0 });
    },
    end: () => page.commit(),
  });

  softgfx.ready.then(() => render(page.get()));
})();
