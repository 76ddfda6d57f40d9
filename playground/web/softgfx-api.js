// window.softgfx: the CLI in the page (CONTRACT.md, "The playground").  run(args) resolves to
// {code, stdout, stderr} exactly as the native `softgfx ARGS...` prints them; writeFile/readFile
// reach the worker's in-memory file system (working folder /work, which holds docs/scenes/ and
// examples/).  cancel() ends a running command; the worker is restarted with the files written so far.
'use strict';
(function () {
  const base = new URL('.', document.currentScript ? document.currentScript.src : location.href);
  let worker = null;
  let nextId = 1;
  const pending = new Map();
  const written = new Map();  // path -> bytes, replayed into a restarted worker

  function start() {
    worker = new Worker(new URL('worker.js', base));
    worker.onmessage = (e) => {
      const p = pending.get(e.data.id);
      if (!p) return;
      pending.delete(e.data.id);
      if (e.data.error) {
        if (e.data.fatal) restart('the command stopped: ' + e.data.error);
        p.reject(new Error(e.data.error));
      } else {
        p.resolve(e.data);
      }
    };
    worker.onerror = (e) => {
      e.preventDefault();
      restart('the worker failed: ' + (e.message || 'unknown error'));
    };
    for (const [path, bytes] of written) post({ op: 'writeFile', path, bytes });
    return post({ op: 'ping' });
  }

  function restart(reason) {
    if (worker) worker.terminate();
    const failed = [...pending.values()];
    pending.clear();
    failed.forEach((p) => p.reject(new Error(reason)));
    ready = start();
  }

  function post(msg) {
    const id = nextId++;
    return new Promise((resolve, reject) => {
      pending.set(id, { resolve, reject });
      worker.postMessage({ id, ...msg });
    });
  }

  let ready = start();
  const api = {
    get ready() { return ready.then(() => api); },
    async run(args) {
      await ready;
      const r = await post({ op: 'run', args: args.map(String) });
      return { code: r.code, stdout: r.stdout, stderr: r.stderr, stdoutBytes: r.stdoutBytes };
    },
    async writeFile(path, bytes) {
      const data = typeof bytes === 'string' ? new TextEncoder().encode(bytes) : new Uint8Array(bytes);
      written.set(path, data);
      await ready;
      await post({ op: 'writeFile', path, bytes: data });
    },
    async readFile(path) {
      await ready;
      return (await post({ op: 'readFile', path })).bytes;
    },
    cancel() { restart('cancelled'); return ready; },
  };
  window.softgfx = api;
})();
