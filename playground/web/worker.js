// The worker that runs the CLI (softgfx.js / softgfx.wasm), so that a long render never freezes
// the page and can be cancelled by ending the worker.  Messages: {id, op: 'run', args} →
// {id, code, stdout, stderr}; {id, op: 'writeFile', path, bytes}; {id, op: 'readFile', path} →
// {id, bytes}.  Standard output and error are collected byte by byte (binary-safe).
'use strict';
importScripts('softgfx.js');

let out = [];
let err = [];
const ready = createSoftgfx({
  noInitialRun: true,
  preRun: [(m) => {
    m.FS.init(null, (c) => { if (c !== null) out.push(c); }, (c) => { if (c !== null) err.push(c); });
  }],
}).then((m) => {
  m.FS.chdir('/work');
  return m;
});

function dirname(path) {
  const i = path.lastIndexOf('/');
  return i <= 0 ? '/' : path.slice(0, i);
}

function run(m, args) {
  out = [];
  err = [];
  const argv = m._malloc(4 * (args.length + 1));
  const owned = [argv];
  args.forEach((a, i) => {
    const n = m.lengthBytesUTF8(a) + 1;
    const p = m._malloc(n);
    owned.push(p);
    m.stringToUTF8(a, p, n);
    m.HEAPU32[(argv >> 2) + i] = p;
  });
  m.HEAPU32[(argv >> 2) + args.length] = 0;
  let code;
  try {
    code = m._softgfx_run(args.length, argv);
  } finally {
    owned.forEach((p) => m._free(p));
  }
  const decode = (bytes) => new TextDecoder().decode(new Uint8Array(bytes));
  return { code, stdout: decode(out), stderr: decode(err), stdoutBytes: new Uint8Array(out) };
}

onmessage = async (e) => {
  const msg = e.data;
  let m;
  try {
    m = await ready;
  } catch (x) {
    postMessage({ id: msg.id, error: 'the WebAssembly module did not load: ' + x });
    return;
  }
  try {
    if (msg.op === 'ping') {
      postMessage({ id: msg.id });
    } else if (msg.op === 'run') {
      postMessage({ id: msg.id, ...run(m, msg.args) });
    } else if (msg.op === 'writeFile') {
      // mkdirTree takes its path from the root: a relative path is one in the working folder.
      const dir = dirname(msg.path.startsWith('/') ? msg.path : m.FS.cwd() + '/' + msg.path);
      if (dir !== '/') m.FS.mkdirTree(dir);
      m.FS.writeFile(msg.path, msg.bytes);
      postMessage({ id: msg.id });
    } else if (msg.op === 'readFile') {
      postMessage({ id: msg.id, bytes: m.FS.readFile(msg.path) });
    } else {
      postMessage({ id: msg.id, error: 'unknown operation ' + msg.op });
    }
  } catch (x) {
    // An abort (out of memory, a trap) leaves the module unusable: the page restarts the worker.
    const text = String(x && x.message ? x.message : x);
    const oom = /memory|Cannot enlarge|OOM/i.test(text);
    postMessage({ id: msg.id, error: oom ? 'out of memory: this is more than the page can hold (' + text + ')' : text, fatal: true });
  }
};
