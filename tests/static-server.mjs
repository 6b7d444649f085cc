// A plain static file server for the tests, like any static host: the files under `root` as they
// are, a folder's own index.html for a folder, 404 otherwise; no rewriting, no fallback page, no
// knowledge of crustmesh. Only the MIME types matter (application/wasm for streaming compilation).

import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';

const types = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.txt': 'text/plain; charset=utf-8',
  '.xyz': 'text/plain; charset=utf-8',
};

/** Serves `root` on 127.0.0.1 at a free port; resolves to { server, base, requests } where
 * `requests` lists every path asked for, with its status. `cors`: allow every origin, as a CDN does. */
export function serveDir(root, { cors = false } = {}) {
  root = resolve(root);
  const requests = [];
  const server = createServer(async (req, res) => {
    const pathname = decodeURIComponent(new URL(req.url ?? '/', 'http://localhost').pathname);
    let status = 200;
    try {
      let path = normalize(join(root, pathname));
      if (path !== root && !path.startsWith(root + sep)) throw new Error('outside');
      if ((await stat(path)).isDirectory()) {
        if (!pathname.endsWith('/')) throw new Error('a folder without its slash');
        path = join(path, 'index.html');
      }
      const body = await readFile(path);
      const headers = { 'content-type': types[extname(path)] ?? 'application/octet-stream' };
      if (cors) headers['access-control-allow-origin'] = '*';
      res.writeHead(200, headers);
      res.end(body);
    } catch {
      status = 404;
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
    }
    requests.push({ path: pathname, status });
  });
  return new Promise((done) => server.listen(0, '127.0.0.1', () => {
    done({ server, base: `http://127.0.0.1:${server.address().port}/`, requests });
  }));
}
