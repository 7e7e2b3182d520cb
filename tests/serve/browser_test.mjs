// The page of `foldkit serve` in a real browser: Debian's chromium, headless, driven by
// playwright-core (web/node_modules). Starts `foldkit serve --port 0`, opens the page, uploads a
// model, checks that the 3D canvas drew something, presses the button, waits for the net's
// sheet (an SVG), moves the folding slider and checks the picture changes, downloads the PDF and
// checks its page count, builds a kit on the kit tab; screenshots go to $FOLDKIT_SCREENSHOTS
// (FOLDKIT_SCREENSHOTS=docs/images/serve refreshes the docs' pictures), else to a temporary folder,
// so that a test run never changes the source tree.
//
// usage: node browser_test.mjs FOLDKIT_BINARY   (exit 0 pass, 1 fail, 77 skipped)
// env: CHROMIUM (default /usr/bin/chromium), FOLDKIT_BROWSER_MODEL (default: the shared
//      bunny-128.off when present, else examples/geometry/fish-96.off), FOLDKIT_BROWSER_FACES (128)
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const web = path.join(root, 'web');
const shots = process.env.FOLDKIT_SCREENSHOTS
  ? path.resolve(process.env.FOLDKIT_SCREENSHOTS)
  : fs.mkdtempSync(path.join(os.tmpdir(), 'foldkit-serve-shots-'));
const foldkit = process.argv[2];
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

function skip(why) {
  console.log(`serve_browser skipped: ${why}`);
  process.exit(77);
}
if (!foldkit || !fs.existsSync(foldkit)) { console.error('usage: node browser_test.mjs FOLDKIT_BINARY'); process.exit(1); }
if (!fs.existsSync(chromiumPath)) skip(`${chromiumPath} not found (apt-get install chromium)`);
for (const m of ['playwright-core', 'three'])
  if (!fs.existsSync(path.join(web, 'node_modules', m))) skip(`web/node_modules/${m} is missing (npm ci --prefix web)`);

const require = createRequire(path.join(web, 'package.json'));
const { chromium } = require('playwright-core');

const shared = path.resolve(root, '../shared/models/paper/bunny-128.off');
const model = process.env.FOLDKIT_BROWSER_MODEL || (fs.existsSync(shared) ? shared : path.join(root, 'examples/geometry/fish-96.off'));
const stem = path.basename(model).replace(/\.[^.]*$/, '');
// The sanitizer job's slower binary gets a smaller face count (tests/serve/CMakeLists.txt).
const faces = process.env.FOLDKIT_BROWSER_FACES || '128';

function startServer() {
  return new Promise((resolve, reject) => {
    const child = spawn(foldkit, ['serve', '--port', '0', '--jobs', '1', '--job-time-limit', '120'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error('foldkit serve printed no URL in 20 s: ' + out)), 20000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) { clearTimeout(timer); resolve({ child, url: m[0] }); }
    });
    child.stderr.on('data', (d) => process.stderr.write('[serve] ' + d));
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`foldkit serve exited with ${code}: ${out}`)); });
  });
}

function stopServer(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null) return resolve(child.exitCode);
    const kill = setTimeout(() => child.kill('SIGKILL'), 20000);
    child.removeAllListeners('exit');
    child.on('exit', (code, signal) => { clearTimeout(kill); resolve(code ?? signal); });
    child.kill('SIGINT');
  });
}

const check = (ok, what) => {
  if (!ok) throw new Error(what);
  console.log('ok  ' + what);
};

let server, browser, failed = false;
try {
  server = await startServer();
  console.log(`server at ${server.url}, model ${model}`);
  browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 960 }, acceptDownloads: true });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  fs.mkdirSync(shots, { recursive: true });

  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  check((await page.title()).includes('foldkit'), 'the page loads');

  // A file foldkit cannot read: the error is in words, next to the file chooser.
  await page.setInputFiles('#file', { name: 'broken.off', mimeType: 'text/plain', buffer: Buffer.from('OFF\n3 1 0\n0 0 0\n') });
  await page.waitForSelector('#open-error:not([hidden])', { timeout: 20000 });
  const error = await page.textContent('#open-error');
  check(error.includes('broken.off'), `a broken model is refused in words: "${error.trim()}"`);

  await page.setInputFiles('#file', model);
  await page.waitForSelector('#make:not([disabled])', { timeout: 60000 });
  await page.waitForFunction(() => window.foldkit.pixelStats().drawn > 200, null, { timeout: 20000 });
  const loaded = await page.evaluate(() => window.foldkit.pixelStats());
  check(loaded.drawn > 200, `the 3D view drew the model (${loaded.drawn} of ${loaded.total} pixels)`);
  check((await page.textContent('#info')).includes('Faces'), 'the model info is shown');
  await page.screenshot({ path: path.join(shots, 'model-loaded.png') });

  await page.fill('#opt-faces', faces);
  await page.fill('#opt-height', '80');
  await page.click('#make');
  await page.waitForSelector('#progress-box:not([hidden])', { timeout: 10000 });
  await page.waitForSelector('#results:not([hidden])', { timeout: 240000 });
  await page.waitForFunction(() => {
    const img = document.querySelector('#sheets img');
    return img && img.complete && img.naturalWidth > 0;
  }, null, { timeout: 20000 });
  const sheetSrc = await page.getAttribute('#sheets img', 'src');
  check(sheetSrc.endsWith('.svg'), `a net sheet is shown (${sheetSrc})`);
  const svgText = await page.evaluate(async (src) => (await fetch(src)).text(), sheetSrc);
  check(svgText.includes('<svg'), 'the sheet is an SVG');
  check((await page.textContent('#verdict')).includes('Linear folding path'), `verdicts shown: ${(await page.textContent('#verdict')).trim()}`);

  await page.waitForSelector('#fold-box:not([hidden])', { timeout: 30000 });
  const folded = await page.evaluate(() => window.foldkit.pixelStats());
  check(folded.drawn > 200, `the folded net is drawn (${folded.drawn} pixels)`);
  await page.screenshot({ path: path.join(shots, 'net-found.png'), fullPage: true });
  // The README's picture: the model folded and its first sheets.
  await page.screenshot({ path: path.join(shots, 'page.png'), fullPage: true, clip: { x: 0, y: 0, width: 1280, height: 1700 } });
  await page.fill('#fold', '0.5');
  const half = await page.evaluate(() => window.foldkit.pixelStats());
  check(half.hash !== folded.hash && half.drawn > 200, `the folding slider changes the picture (t = 0.5: ${half.drawn} pixels)`);
  await page.locator('#viewer').screenshot({ path: path.join(shots, 'fold-half.png') });
  await page.fill('#fold', '0');
  const flat = await page.evaluate(() => window.foldkit.pixelStats());
  check(flat.hash !== half.hash, `t = 0 (flat) differs again (${flat.drawn} pixels)`);

  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 20000 }),
    page.click(`#downloads a[download="${stem}.pdf"]`),
  ]);
  const pdf = fs.readFileSync(await download.path()).toString('latin1');
  const pages = (pdf.match(/\/Type\s*\/Page[^s]/g) || []).length;
  const status = await page.evaluate(async () => {
    const src = document.querySelector('#sheets img').getAttribute('src');
    const id = src.split('/')[3];
    return (await fetch(`/api/jobs/${id}`)).json();
  });
  const expected = status.models[0].pages;
  check(pdf.startsWith('%PDF') && pages === expected && pages >= 1, `the downloaded PDF has ${pages} page(s), as the job says (${expected})`);

  // Send to plotter: the mock device cuts page 1 with progress.
  await page.waitForFunction(() => document.querySelectorAll('#plotter-device option').length > 0, null, { timeout: 20000 });
  await page.selectOption('#plotter-device', 'mock');
  await page.click('#plotter-cut');
  await page.waitForFunction(() => /cut on/.test(document.querySelector('#plotter-progress-text').textContent), null, { timeout: 60000 });
  check(true, `the mock plotter cut page 1: ${(await page.textContent('#plotter-progress-text')).trim()}`);

  // The kit tab: the model opened above is listed; one button makes kit.pdf.
  await page.click('#tab-kit');
  await page.waitForSelector('#panel-kit:not([hidden])');
  await page.fill('#kit-title-input', 'Browser test kit');
  await page.fill('#kit-audience', 'ages 10-12');
  await page.fill(`#kit-models input[data-faces]`, '60');
  await page.click('#kit-make');
  await page.waitForSelector('#kit-results:not([hidden])', { timeout: 240000 });
  check(await page.isVisible('#kit-downloads a[download="kit.pdf"]') && await page.isVisible('#kit-downloads a[download="kit.zip"]'),
    'the kit tab offers kit.pdf and kit.zip');
  await page.screenshot({ path: path.join(shots, 'kit-tab.png'), fullPage: true });

  // Narrow (tablet) width: one column, nothing wider than the window.
  await page.setViewportSize({ width: 768, height: 1024 });
  await page.click('#tab-net');
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  check(overflow <= 0, `at a tablet's width nothing overflows (${overflow} px)`);
  await page.screenshot({ path: path.join(shots, 'tablet.png') });

  check(pageErrors.filter((e) => !e.includes('400')).length === 0, 'no script errors: ' + JSON.stringify(pageErrors));
} catch (e) {
  failed = true;
  console.error('FAIL ' + e.message);
} finally {
  if (browser) await browser.close();
  if (server) {
    const code = await stopServer(server.child);
    console.log(`foldkit serve stopped (${code})`);
  }
}
process.exit(failed ? 1 : 0);
