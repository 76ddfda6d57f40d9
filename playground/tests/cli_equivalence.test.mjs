// run() in the page equals the native CLI: the same stdout, stderr and exit status, byte for
// byte apart from timings, for the console examples of README.md and docs/*.md (which cover
// every subcommand) and a battery of extra commands and errors; a PNG rendered in the page has
// the native PNG's bytes; the index page loads with no console error.
import fs from 'node:fs';
import path from 'node:path';
import { openPage, runNative, sourceDir, withoutTimings, withSession } from './harness.mjs';

// The "$ softgfx ..." lines of a markdown file (a trailing '\' continues a line; " #" comments).
function consoleCommands(file) {
  const out = [];
  let inside = false;
  let cont = null;
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    if (line.startsWith('```')) { inside = !inside; cont = null; continue; }
    if (!inside) continue;
    let text = null;
    if (cont !== null) text = cont + ' ' + line.trim();
    else if (/^\$ (build\/)?softgfx /.test(line)) text = line.replace(/^\$ (build\/)?softgfx /, '');
    else continue;
    if (text.endsWith('\\')) { cont = text.slice(0, -1).trim(); continue; }
    cont = null;
    out.push(text.replace(/ #.*$/, ''));
  }
  return out;
}

function shellWords(line) {  // enough for the docs' commands: plain words and quotes
  const words = [];
  const re = /'([^']*)'|"((?:\\.|[^"])*)"|(\S+)/g;
  let m;
  let cur = '';
  let last = 0;
  let any = false;
  while ((m = re.exec(line))) {
    if (m.index > last && /\s/.test(line.slice(last, m.index)) && any) { words.push(cur); cur = ''; any = false; }
    cur += m[1] ?? (m[2] !== undefined ? m[2].replace(/\\(.)/g, '$1') : m[3]);
    any = true;
    last = re.lastIndex;
  }
  if (any) words.push(cur);
  return words;
}

const extra = [
  ['--version'], ['--help'], [], ['no-such-command'], ['draw', '--help'], ['render', '--help'],
  ['draw', 'line', '0', '0', '9', '4', '--trace', '--json'], ['draw', 'line', '0', '0', '9', '4', '--algo', 'dda', '--trace'],
  ['draw', 'circle', '0', '0', '6', '--trace'], ['draw', 'ellipse', '0', '0', '7', '4', '--trace', '--json'],
  ['draw', 'line', '0', '0', 'x', '4'], ['transform', 'rotate(30) translate(2,3)', '--points', '1,0 0,1'],
  ['transform', 'rotate(90)', '--digits', '6'], ['transform', 'scale(2'], ['scenes'], ['scenes', '--json'],
  // Rotations whose sine or cosine glibc and musl round differently (53°, 26.5°), a reflection's
  // angle (atan2): the portable functions give the page the native matrix.
  ['transform', 'rotate(53) rotate(26.5,3,4) reflect_line(1,2,9,5)', '--apply', '1,0 0,1', '--json'],
  ['clip', 'line', '--window', '0,0,10,10', '--segment', '-5,3,15,7', '--trace', '--json'],
  ['clip', 'line', '5', '-2', '-1', '4', '--window', '0', '0', '4', '4', '--trace', '--json'],
  ['clip', 'line', '-1', '5', '5', '6', '--window', '0', '0', '4', '4', '--algo', 'liang-barsky', '--trace', '--json'],
  ['curve', 'bezier', '0,0 1,2 3,2 4,0', '--json'], ['mesh', 'info', 'examples/meshes/open_box.obj', '--json'],
  ['mesh', 'info', 'examples/meshes/bowtie.ply'], ['mesh', 'info', 'no/such/file.obj'],
  ['render', '--scene', 'no-such-scene'], ['render', 'docs/scenes/spheres.json', '--size', '0x0'],
  ['color', 'convert', '0.2,0.4,0.6', '--from', 'rgb', '--to', 'hsv'],
  // Curves at a parameter (de Casteljau's levels), in the plane and in space.
  ['curve', 'bezier', '--points', '0,0 1,2 3,2 4,0', '--at', '0.3', '--trace', '--json'],
  ['curve', 'bezier', '--points', '0,0,0 1,2,0.5 3,2,-1 4,0,2 5,1,1', '--at', '0.61', '--json'],
  // The camera fitted at fields of view whose sin(fov/2) glibc and musl round differently: the
  // vanishing points' every digit.
  ['wireframe', 'examples/meshes/cube.off', '--fov', '57', '--json', '-o', 'wf57.png'],
  ['wireframe', 'examples/meshes/cube.off', '--fov', '92', '--json', '-o', 'wf92.png'],
  // 3D rotations, cavalier and cabinet projections (sin, cos), a B-spline's joint angles (atan2),
  // spectra (pow, exp, expm1) and ray-cast form factors (the hemisphere's sin, cos).
  ['transform', 'rotate_x(30) rotate_y(17.3) rotate_z(71)', '--apply', '1,2,3 0.3,-1,2'],
  // Angles beyond 2^20·π/2 radians: the Payne–Hanek reduction, not the C library's.
  ['transform', 'rotate(123456789012.5) rotate(-7.3e200)', '--digits', '15'],
  ['transform', 'rotate_x(9.87e15) rotate_z(-4.4e11) rotate_y(1e300)', '--apply', '1,2,3', '--digits', '15'],
  ['transform', 'rotate_axis(0,0,0,1,2,3,41)', '--json'], ['transform', 'cavalier(30) cabinet(63.4)', '--apply', '1,2,3'],
  ['curve', 'bspline', '--points', '0,0,0 1,3,1 2,1.7,-1 3,0.2,0.5 4,1.1,2 5,2.9,0.3 6,0,1', '--degree', '2', '--knots', '0,0,0,1,1,2,2,3,3,3', '--samples', '2', '--joints', '--json'],
  ['curve', 'bspline', '--points', '0,0 1,1 2,1.3 3,0 4,2.3 5,1 6,0', '--degree', '3', '--knots', '0,0,0,0,1,1,1,2,2,2,2', '--samples', '2', '--joints'],
  ['spectrum', 'blackbody:2700', '--json'], ['spectrum', 'blackbody:1234.5'], ['spectrum', 'illuminant:A', '--json'],
  ['formfactor', '--from', '0,0,0 1,0,0 1,1,0 0,1,0', '--to', '0.2,-0.5,0.7 0.2,0.8,1.1 1.4,0.8,1.1 1.4,-0.5,0.7', '--method', 'raycast', '--samples', '5', '--resolution', '17', '--json'],
];

// A scene for the shading models and the sphere's texture coordinates: a textured sphere of
// radius other than 1 (its u, v from atan2 and acos), Phong, Blinn and Cook–Torrance specular
// terms (pow, exp), a spot light (Warn's exponent, the cutoff's cosine), a field of view whose
// tangent glibc and musl round differently (31°).  The texture is a PNG the CLI draws first.
const shadingScene = JSON.stringify({
  camera: { eye: [0.3, 1.8, 6], target: [0, 0.8, 0], fov_y: 31 },
  image: { width: 96, height: 72, background: [0.1, 0.12, 0.18] },
  ambient: [0.1, 0.1, 0.1],
  lights: [
    { type: 'point', position: [-3, 5, 4], color: [0.8, 0.8, 0.8] },
    { type: 'spot', position: [2, 4, 3], direction: [-0.4, -1, -0.6], exponent: 7.3, cutoff: 31, color: [0.6, 0.6, 0.5] },
  ],
  materials: {
    floor: { color: [0.75, 0.75, 0.7], ks: 0.2, shininess: 13.7 },
    earth: { color: [1, 1, 1], ks: 0.5, shininess: 37.5, texture: 'shading-tex.png' },
    blinn: { color: [0.2, 0.5, 0.85], ks: 0.6, shininess: 71, model: 'blinn' },
    metal: { color: [0.9, 0.6, 0.3], ks: 0.8, roughness: 0.3, model: 'cook-torrance' },
  },
  objects: [
    { type: 'quad', corner: [-4, 0, -4], edge1: [0, 0, 8], edge2: [8, 0, 0], material: 'floor' },
    { type: 'sphere', center: [-0.9, 1.2, 0], radius: 1.2, material: 'earth' },
    { type: 'sphere', center: [1.2, 0.6, 0.9], radius: 0.6, material: 'blinn' },
    { type: 'sphere', center: [1.0, 0.5, -1.4], radius: 0.5, material: 'metal' },
  ],
});

function sameResult(a, b) {
  return a.code === b.code && withoutTimings(a.stdout) === withoutTimings(b.stdout) && withoutTimings(a.stderr) === withoutTimings(b.stderr);
}

await withSession(async ({ tally, base, browser, scratch }) => {
  const { page, errors } = await openPage(browser, base, 'index.html');
  tally.check(errors.length === 0, 'index.html loads with no console error', errors.join('\n'));

  const docs = [path.join(sourceDir, 'README.md'), ...fs.readdirSync(path.join(sourceDir, 'docs'))
    .filter((f) => f.endsWith('.md')).map((f) => path.join(sourceDir, 'docs', f))];
  const battery = [];
  for (const f of docs) for (const c of consoleCommands(f)) battery.push({ name: path.basename(f) + ': ' + c, args: shellWords(c) });
  for (const args of extra) battery.push({ name: 'extra: ' + args.join(' '), args });
  const subcommands = new Set();
  for (const { name, args } of battery) {
    const native = runNative(args, scratch);
    // (the native CLI runs in a scratch folder where the page has /work)
    native.stdout = native.stdout.split(scratch).join('/work');
    native.stderr = native.stderr.split(scratch).join('/work');
    const wasm = await page.evaluate((a) => window.softgfx.run(a).then((r) => ({ code: r.code, stdout: r.stdout, stderr: r.stderr })), args);
    if (native.code === 0 && args.length) subcommands.add(args[0]);
    // Known: the page has no OpenEXR writer; it says so instead of writing the file.
    if (args.some((a) => /\.exr$/i.test(a))) {
      tally.check(native.code === 0 && wasm.code === 2 && /no OpenEXR writer/.test(wasm.stderr),
        'an EXR output says the playground cannot write it: ' + name, wasm.stderr);
      continue;
    }
    tally.check(sameResult(native, wasm), 'run equals the native CLI: ' + name,
      `native ${native.code}:\n${native.stdout.slice(0, 800)}${native.stderr.slice(0, 400)}\npage ${wasm.code}:\n${wasm.stdout.slice(0, 800)}${wasm.stderr.slice(0, 400)}`);
  }
  const help = runNative(['--help'], scratch).stdout;
  const listed = [...help.matchAll(/^ {2}([a-z0-9]+)\s/gm)].map((m) => m[1]);
  const missing = listed.filter((s) => !subcommands.has(s));
  tally.check(listed.length > 0 && missing.length === 0, 'the battery covers every subcommand of --help', 'not covered: ' + missing.join(' '));

  // Renders: the PNG bytes of the page's file equal the native file's.
  const renders = [
    ['render', '--scene', 'cornell', '--width', '96', '--height', '72', '-o', 'r1.png'],
    ['render', '--scene', 'cornell', '--width', '64', '--height', '48', '--visibility', 'painter', '--shading', 'flat', '-o', 'r3.png'],
    ['render2d', 'examples/svg/house.svg', '-o', 'r4.png'],
    ['draw', 'line', '0', '0', '9', '4', '--png', 'r5.png'],
    // The ray tracer: spheres of radius other than 1 (the inverses of their transforms) and glass.
    ['render', 'docs/scenes/spheres.json', '--width', '80', '--height', '60', '--method', 'raytrace', '-o', 'rt.png'],
    ['render', '--scene', 'glass', '--width', '80', '--height', '60', '--method', 'raytrace', '-o', 'rt2.png'],
    // Phong specular in the rasterizer's float shading (powf).
    ['render', 'docs/scenes/spheres.json', '--width', '80', '--height', '60', '-o', 'phong.png'],
    // The shading scene above, ray-traced (the textured sphere's u, v; pow, exp in double) and
    // rasterised (powf, expf), and with a spectral render.
    ['render2d', 'examples/svg/house.svg', '-o', 'shading-tex.png'],
    ['render', 'shading.json', '--method', 'raytrace', '-o', 'shading-rt.png'],
    ['render', 'shading.json', '-o', 'shading-raster.png'],
    // Meshes rendered directly: the camera fitted to them (atan, tan, sin).
    ['render', 'examples/meshes/tetra.stl', '--width', '72', '--height', '40', '-o', 'mesh1.png'],
    ['render', 'examples/meshes/cube.off', '--width', '40', '--height', '64', '--method', 'raytrace', '-o', 'mesh2.png'],
    ['render', 'examples/meshes/boxes.gltf', '--width', '64', '--height', '48', '-o', 'mesh3.png'],
    // Cavalier and cabinet wireframes (sin, cos of the receding axis' angle), a mesh with
    // angle-weighted vertex normals (atan2), the hybrid shading's crease (cos), the sRGB curve (powf).
    ['wireframe', 'examples/meshes/cube.off', '--projection', 'cavalier', '--angle', '30', '-o', 'wf-cavalier.png'],
    ['wireframe', 'examples/meshes/open_box.obj', '--projection', 'cabinet', '--angle', '63.4', '-o', 'wf-cabinet.png'],
    ['render', 'docs/scenes/house.obj', '--width', '64', '--height', '48', '-o', 'house.png'],
    ['render', 'docs/scenes/hill.obj', '--width', '64', '--height', '48', '--shading', 'hybrid', '--crease-angle', '17', '-o', 'hill.png'],
    ['render', '--scene', 'teapot', '--width', '64', '--height', '48', '--srgb', '-o', 'srgb.png'],
  ];
  fs.writeFileSync(path.join(scratch, 'shading.json'), shadingScene);
  await page.evaluate((text) => window.softgfx.writeFile('shading.json', text), shadingScene);
  for (const args of renders) {
    const out = args[args.length - 1];
    const native = runNative(args, scratch);
    const wasm = await page.evaluate(async (a) => {
      const r = await window.softgfx.run(a);
      const bytes = r.code === 0 ? Array.from(await window.softgfx.readFile(a[a.length - 1])) : [];
      return { code: r.code, stderr: r.stderr, bytes };
    }, args);
    const nativeBytes = native.code === 0 ? fs.readFileSync(path.join(scratch, out)) : Buffer.alloc(0);
    tally.check(native.code === 0 && wasm.code === 0 && Buffer.from(wasm.bytes).equals(nativeBytes),
      'a PNG rendered in the page has the native bytes: ' + args.join(' '),
      `native ${native.code} ${native.stderr} (${nativeBytes.length} bytes), page ${wasm.code} ${wasm.stderr} (${wasm.bytes.length} bytes)`);
  }

  // 2D paths: skewX, skewY and rotate at angles whose tangent, sine or cosine glibc and musl round
  // differently, elliptical arcs (the centre's angles by atan2, the cubics' arms by tan, the
  // points by sin and cos), stroke widths in per cent of the viewport's diagonal (hypot) and
  // round joins and caps (circle polygons): the page's PNG has the native bytes.
  const arcsSvg = `<svg xmlns="http://www.w3.org/2000/svg" width="360" height="241" viewBox="0 0 180 120.5">
  <rect width="100%" height="100%" fill="#fffdf5"/>
  <g fill="none" stroke-width="0.9%" stroke-linejoin="round" stroke-linecap="round">
    <path d="M 20,60 A 25,12 46 1,1 60,75" stroke="#c33"/>
    <path d="M 70,20 a 18,30 123 0,0 30,40 A 9,14 -57 1,0 85,95" stroke="#36c"/>
    <path d="M 110,90 A 30,20 53 0,1 165,50 a 12,7 237 1,1 -20,-25" stroke="#393"/>
  </g>
  <rect x="12" y="8" width="26" height="18" fill="#e94" transform="skewX(36) rotate(46, 25, 17)"/>
  <rect x="120" y="98" width="30" height="12" fill="#c6c" transform="skewY(-57) translate(0,140)"/>
  <g transform="translate(150,88) rotate(53) skewX(3) skewY(72) scale(0.6)">
    <ellipse rx="12" ry="5" fill="#6cc" stroke="#066" stroke-width="1.5"/>
  </g>
  <circle cx="40" cy="100" r="11" fill="#fd3" stroke="#960" stroke-width="2.3%" transform="rotate(123, 40, 100)"/>
</svg>
`;
  fs.writeFileSync(path.join(scratch, 'arcs.svg'), arcsSvg);
  await page.evaluate((text) => window.softgfx.writeFile('arcs.svg', text), arcsSvg);
  for (const args of [['render2d', 'arcs.svg', '-o', 'arcs.png'], ['render2d', 'arcs.svg', '-o', 'arcs-wide.png', '--width', '900']]) {
    const native = runNative(args, scratch);
    const wasm = await page.evaluate(async (a) => {
      const r = await window.softgfx.run(a);
      return { code: r.code, stderr: r.stderr, bytes: r.code === 0 ? Array.from(await window.softgfx.readFile(a[3])) : [] };
    }, args);
    const nativeBytes = native.code === 0 ? fs.readFileSync(path.join(scratch, args[3])) : Buffer.alloc(0);
    tally.check(native.code === 0 && wasm.code === 0 && nativeBytes.length > 0 && Buffer.from(wasm.bytes).equals(nativeBytes),
      'an SVG of skews, rotations and arcs renders to the native PNG bytes in the page: ' + args.join(' '),
      `native ${native.code} ${native.stderr} (${nativeBytes.length} bytes), page ${wasm.code} ${wasm.stderr} (${wasm.bytes.length} bytes)`);
  }

  // A command cancelled mid-way: the page gets an answer and the next command still runs.
  const cancelled = await page.evaluate(async () => {
    const long = window.softgfx.run(['render', '--scene', 'cornell', '--width', '1600', '--height', '1200', '--method', 'raytrace', '-o', 'big.png']);
    await new Promise((r) => setTimeout(r, 300));
    window.softgfx.cancel();
    let message = '';
    try { await long; } catch (e) { message = e.message; }
    const after = await window.softgfx.run(['scenes']);
    return { message, code: after.code };
  });
  tally.check(cancelled.message === 'cancelled' && cancelled.code === 0, 'a cancelled render stops and the worker restarts', JSON.stringify(cancelled));
  tally.check(errors.length === 0, 'no console error during the battery', errors.join('\n'));
});
