// Load figure for docs/serve.md: M clients each submit J net jobs for one model at once to a
// `foldkit serve --jobs W`, and wait for all; prints how many completed, none lost, and the
// p50/p95 latency (submit to done). Not part of CTest (it takes minutes); run by hand:
//   node tests/serve/load_test.mjs build/src/foldkit [MODEL] [CLIENTS=4] [JOBS_PER_CLIENT=4] [WORKERS=2]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const [foldkit, modelArg, clientsArg, perArg, workersArg] = process.argv.slice(2);
const model = modelArg || path.resolve(root, '../shared/models/paper/bunny-128.off');
const clients = Number(clientsArg || 4), perClient = Number(perArg || 4), workers = Number(workersArg || 2);

const child = spawn(foldkit, ['serve', '--port', '0', '--jobs', String(workers), '--max-queue', '1000'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let out = '';
  child.stdout.on('data', (d) => { out += d; const m = out.match(/http:\/\/127\.0\.0\.1:\d+/); if (m) resolve(m[0]); });
});
const upload = await (await fetch(`${url}/api/models?name=${path.basename(model)}`, { method: 'POST', body: fs.readFileSync(model) })).json();
const request = JSON.stringify({ model: upload.id, faces: 128, height_mm: 100, time_limit: 120 });

async function oneJob() {
  const start = performance.now();
  const r = await fetch(`${url}/api/jobs`, { method: 'POST', body: request, headers: { 'Content-Type': 'application/json' } });
  if (r.status !== 202) return { state: `http ${r.status}`, seconds: 0 };
  const { id } = await r.json();
  for (;;) {
    const s = await (await fetch(`${url}/api/jobs/${id}`)).json();
    if (['done', 'failed', 'cancelled'].includes(s.state)) return { state: s.state, seconds: (performance.now() - start) / 1000, linear: s.verdict?.linear?.status };
    await new Promise((res) => setTimeout(res, 100));
  }
}
const t0 = performance.now();
const results = (await Promise.all(Array.from({ length: clients }, () => Promise.all(Array.from({ length: perClient }, oneJob))))).flat();
const wall = (performance.now() - t0) / 1000;
const seconds = results.map((r) => r.seconds).sort((a, b) => a - b);
const pct = (p) => seconds[Math.min(seconds.length - 1, Math.floor(p * seconds.length))];
const done = results.filter((r) => r.state === 'done').length;
console.log(`${path.basename(model)}: ${results.length} jobs from ${clients} clients, ${workers} workers: ${done} done, ` +
  `${results.length - done} not (${[...new Set(results.map((r) => r.state))].join(', ')}); ` +
  `latency p50 ${pct(0.5).toFixed(1)} s, p95 ${pct(0.95).toFixed(1)} s; wall ${wall.toFixed(1)} s; ` +
  `linear verdicts: ${[...new Set(results.map((r) => r.linear))].join(', ')}`);
child.kill('SIGINT');
