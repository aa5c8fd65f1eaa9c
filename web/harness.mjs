// What the browser tests, the speed comparison and the screenshot share: a static server
// for the built page on 127.0.0.1, Debian's Chromium driven by playwright-core (no
// browser is downloaded), and the native CLI.
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';

// playwright-core is imported when a browser is launched, so that serve.mjs runs
// without `npm ci`.

export const webDir = path.dirname(fileURLToPath(import.meta.url));
export const repoRoot = path.resolve(webDir, '..');
export const siteDir = path.resolve(process.env.HOMOTOPATH_WEB_SITE || path.join(repoRoot, 'build-web/site'));
export const cliPath = path.resolve(process.env.HOMOTOPATH_CLI || path.join(repoRoot, 'build/bin/homotopath'));
export const chromiumPath = process.env.HOMOTOPATH_CHROMIUM || '/usr/bin/chromium';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.json': 'application/json', '.wasm': 'application/wasm', '.png': 'image/png',
};

/// Serves `dir` on 127.0.0.1 at `port` (0: a free one). With `isolated`, the page is cross-origin
/// isolated (COOP/COEP), which gives it a fine-grained performance.now().
export function startServer(dir, {isolated = false, port = 0} = {}) {
  const root = path.resolve(dir);
  const server = http.createServer((request, response) => {
    const url = new URL(request.url, 'http://127.0.0.1');
    let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
    if (!file.startsWith(root)) {
      response.writeHead(403).end();
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    fs.readFile(file, (error, data) => {
      if (error) {
        response.writeHead(404, {'Content-Type': 'text/plain'}).end('not found');
        return;
      }
      const headers = {'Content-Type': TYPES[path.extname(file)] || 'application/octet-stream', 'Cache-Control': 'no-store'};
      if (isolated) {
        headers['Cross-Origin-Opener-Policy'] = 'same-origin';
        headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
      }
      response.writeHead(200, headers).end(data);
    });
  });
  return new Promise((resolve) => {
    server.listen(port, '127.0.0.1', () => {
      const {port} = server.address();
      resolve({url: `http://127.0.0.1:${port}/`, close: () => new Promise((done) => server.close(done))});
    });
  });
}

/// Debian's Chromium, headless, with a fresh profile that is removed on close.
export async function launchBrowser() {
  const {chromium} = await import('playwright-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'homotopath-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    viewport: {width: 1280, height: 800},
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      // Extra switches for experiments, e.g. --js-flags=--no-liftoff (docs/web.md).
      ...(process.env.HOMOTOPATH_CHROMIUM_ARGS || '').split(' ').filter(Boolean)],
  });
  return {
    context,
    close: async () => {
      await context.close();
      fs.rmSync(profile, {recursive: true, force: true});
    },
  };
}

/// Opens the page and waits until the planner has loaded and planned the first map.
/// Console errors and page errors are collected in `page.problems`.
export async function openPage(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('console', (m) => { if (m.type() === 'error') page.problems.push('console: ' + m.text()); });
  page.on('pageerror', (e) => page.problems.push('page error: ' + e.message));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready !== undefined, null, {timeout: 30000});
  const ready = await page.evaluate(() => document.body.dataset.ready);
  if (ready !== 'true') throw new Error('the page did not start: ' + (await page.textContent('#error')));
  return page;
}

/// `homotopath plan MAP -o OUT [--set k=v ...]`: the native result file (or the error
/// text and exit code).
export function nativePlan(mapFile, overrides = []) {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'homotopath-native-')), 'result.json');
  const args = ['plan', mapFile, '-o', out];
  for (const o of overrides) args.push('--set', o);
  const run = spawnSync(cliPath, args, {encoding: 'utf8'});
  const result = fs.existsSync(out) ? JSON.parse(fs.readFileSync(out, 'utf8')) : null;
  fs.rmSync(path.dirname(out), {recursive: true, force: true});
  return {status: run.status, stderr: run.stderr, result};
}

/// The largest coordinate difference between two paths, or Infinity when their lengths differ.
export function maxVertexDifference(a, b) {
  if (a.length !== b.length) return Infinity;
  let worst = 0;
  for (let i = 0; i < a.length; ++i) {
    worst = Math.max(worst, Math.abs(a[i][0] - b[i][0]), Math.abs(a[i][1] - b[i][1]));
  }
  return worst;
}

export function shippedMaps() {
  return fs.readdirSync(path.join(repoRoot, 'maps')).filter((f) => f.endsWith('.json')).sort();
}
