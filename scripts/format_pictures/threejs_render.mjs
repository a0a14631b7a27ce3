// Renders a .glb with three.js in headless Chromium and saves a PNG.
//
//   node threejs_render.mjs IN.glb OUT.png
//
// Serves threejs_page.html, three (from node_modules) and the model from
// 127.0.0.1 on a free port (ES modules do not load from file://), opens
// the page in Chromium with software WebGL (SwiftShader: no GPU, no
// display), prints the objects GLTFLoader made and screenshots the canvas.
// CHROMIUM names the browser (default: Debian's /usr/lib/chromium/chromium).
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { dirname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const [source, target] = process.argv.slice(2);
if (!source || !target) {
  console.error('usage: node threejs_render.mjs IN.glb OUT.png');
  process.exit(2);
}
const browserPath = process.env.CHROMIUM ||
  ['/usr/lib/chromium/chromium', '/usr/bin/chromium'].find((p) => existsSync(p));
if (!browserPath) {
  console.error('threejs_render.mjs: no Chromium (apt-get install chromium, or set CHROMIUM)');
  process.exit(1);
}

const threeRoot = join(here, 'node_modules', 'three');
const types = { '.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary' };
const server = createServer(async (request, response) => {
  const path = decodeURIComponent(new URL(request.url, 'http://x').pathname);
  let file = null;
  if (path === '/favicon.ico') return response.writeHead(204).end();
  if (path === '/') file = join(here, 'threejs_page.html');
  else if (path === '/model.glb') file = source;
  else if (path.startsWith('/three/')) {
    file = normalize(join(threeRoot, path.slice('/three/'.length)));
    if (!file.startsWith(threeRoot + sep)) file = null;
  }
  try {
    if (!file) throw new Error('not served');
    const body = await readFile(file);
    const dot = file.lastIndexOf('.');
    response.writeHead(200, { 'content-type': types[file.slice(dot)] || 'application/octet-stream' });
    response.end(body);
  } catch {
    response.writeHead(404).end();
  }
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const url = `http://127.0.0.1:${server.address().port}/`;

let browser;
let failed = false;
try {
  browser = await chromium.launch({
    executablePath: browserPath,
    headless: true,
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox'],
  });
  const page = await browser.newPage({ viewport: { width: 960, height: 720 } });
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') console.error('page: ' + m.text()); });
  page.on('pageerror', (e) => console.error('page error: ' + e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.report !== undefined, null, { timeout: 120000 });
  const report = await page.evaluate(() => window.report);
  if (report.error) throw new Error('the page failed: ' + report.error);
  console.log(`threejs_render.mjs: three r${report.three}, ${report.gl}, ${report.glRenderer}`);
  console.log(`threejs_render.mjs: ${source.split('/').pop()}: ${report.objects.length} mesh object(s)`);
  let total = 0;
  for (const o of report.objects) {
    total += o.triangles;
    console.log(`  object ${JSON.stringify(o.name).padEnd(24)} ${String(o.triangles).padStart(7)} triangles ` +
      `${String(o.vertices).padStart(6)} vertices  material ${JSON.stringify(o.material)} ${o.color}` +
      `${o.doubleSided ? ' double-sided' : ''}  [${o.attributes.join(' ')}]` +
      (o.parent ? `  (parent ${JSON.stringify(o.parent)})` : ''));
    console.log(`    world bounds x ${o.min[0]}..${o.max[0]}  y ${o.min[1]}..${o.max[1]}  z ${o.min[2]}..${o.max[2]}`);
  }
  const b = report.bounds;
  console.log(`  total ${total} triangles; together x ${b.min[0]}..${b.max[0]}  y ${b.min[1]}..${b.max[1]}  z ${b.min[2]}..${b.max[2]}`);
  await page.locator('canvas').screenshot({ path: target });
  console.log('threejs_render.mjs: wrote ' + target);
} catch (e) {
  console.error('threejs_render.mjs: ' + (e && e.message || e));
  failed = true;
} finally {
  if (browser) await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
