// `npm run bench`, pages part: builds the site and a bare three.js page, serves both, and in headless
// Chromium measures per page the gzip bytes of JS+CSS loaded, the time to the first rendered frame
// (wall clock, and the steadier main-thread busy time from a trace), the work per input while a slider
// is dragged (input → readout and picture drawn), median and p95.
import { build, runnerImport } from 'vite';
import { chromium } from '@playwright/test';
import { createServer } from 'node:http';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const root = resolve(import.meta.dirname, '..');
// the page registry (src/catalog.ts, through Vite for its glob of every meta.ts): every page is measured below
const { registry } = (await runnerImport(join(root, 'src/catalog.ts'), { configFile: false, root, logLevel: 'warn' }))
  .module;
/** Registered pages not measured, and why. */
const NOT_MEASURED = {
  lecturer: 'no first-frame mark: no 3D view of its own (its previews are the other pages, measured here)',
};
const BASELINE = { name: 'bare three.js (baseline)', path: 'bare/', drag: (p) => dragOrbit(p) };
/** What is measured per page: a page's first segment of `path` is its id in the registry. */
const MEASURES = [
  { name: 'representations', path: 'representations/?lang=en', drag: (p) => dragSlider(p, 'β') },
  { name: 'euler', path: 'euler/?lang=en', drag: (p) => dragSlider(p, 'β') },
  { name: 'euler, scrubbing t', path: 'euler/?lang=en', drag: (p) => dragSlider(p, 't') },
  { name: 'axis-angle', path: 'axis-angle/?lang=en', drag: (p) => dragSlider(p, 'θ') },
  { name: 'quaternions', path: 'quaternions/?lang=en', drag: (p) => dragSlider(p, 'θ₁') },
  { name: 'interpolation', path: 'interpolation/?lang=en', drag: (p) => dragSlider(p, 'α') },
  { name: 'interpolation, scrubbing t', path: 'interpolation/?lang=en', drag: (p) => dragSlider(p, 't') },
  { name: 'affine', path: 'affine/?lang=en', drag: (p) => dragSlider(p, 'α₂') },
  { name: 'affine, scrubbing t', path: 'affine/?lang=en', drag: (p) => dragSlider(p, 't') },
  { name: 'camera', path: 'camera/?lang=en', drag: (p) => dragSlider(p, 'θ') },
  { name: 'camera, orbiting the world view (two views drawn)', path: 'camera/?lang=en', drag: (p) => dragOrbit(p) },
  {
    name: 'camera, dragging the inset (two views drawn)',
    path: 'camera/?lang=en',
    drag: (p) => dragOrbit(p, '.inset-frame'),
  },
  { name: 'arcball', path: 'arcball/?lang=en', drag: (p) => dragSlider(p, 'θ') },
  { name: 'arcball, dragging the object', path: 'arcball/?lang=en', drag: (p) => dragOrbit(p, '.viewport canvas', 30) }, // on the object, clear of the p1/p2 handles
  { name: 'transforms', path: 'transforms/?lang=en', drag: (p) => dragSlider(p, 'α') },
  {
    name: 'transforms, about the barycenter',
    path: 'transforms/?lang=en&mode=barycenter',
    drag: (p) => dragSlider(p, 'α'),
  },
  { name: 'normals', path: 'normals/?lang=en', drag: (p) => dragSlider(p, 'θ') },
  { name: 'normals, orbiting the two renders', path: 'normals/?lang=en', drag: (p) => dragOrbit(p) },
  { name: 'normals, orbiting the teapot', path: 'normals/?lang=en&mesh=teapot', drag: (p) => dragOrbit(p) },
  {
    name: 'exercises, a 4×4 answer typed and checked',
    path: 'exercises/?lang=en&ex=inverse-srt&seed=3',
    drag: (p) => typeAndCheck(p, 'Row 1', '4, 0, 0, 0'),
  },
  {
    name: 'exercises, a formula typed and checked',
    path: 'exercises/?lang=en&ex=inverse-srt-expr',
    drag: (p) => typeAndCheck(p, 'Expression', "[(1/s)*R', -(1/s)*R'*t; 0, 1]"),
  },
];
const { missing, unknown } = registry.unlisted(
  MEASURES.map((m) => m.path.split('/')[0]),
  NOT_MEASURED,
);
if (missing.length || unknown.length)
  throw new Error(`bench/pages.mjs: registered pages not measured: ${missing}; measures of no page: ${unknown}`);

await build({ configFile: join(root, 'vite.config.ts'), logLevel: 'warn' });
await build({
  configFile: false,
  root: join(root, 'bench/bare'),
  base: './',
  logLevel: 'warn',
  build: { outDir: join(root, 'dist-bench-bare'), emptyOutDir: true },
});

const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.woff': 'font/woff',
};
const server = createServer((req, res) => {
  const url = new URL(req.url, 'http://x');
  const [dir, path] = url.pathname.startsWith('/bare/')
    ? ['dist-bench-bare', url.pathname.slice(6)]
    : ['dist', url.pathname.slice(1)];
  let file = join(root, dir, path);
  if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
  if (!existsSync(file)) return res.writeHead(404).end();
  res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}/`;

const browser = await chromium.launch({
  executablePath: existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined,
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
  ],
});

const FIRST_FRAME_ROUNDS = 15;
const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};
const spread = (xs) => ({ median: quantile(xs, 0.5), min: Math.min(...xs), max: Math.max(...xs) });

/** The JS and CSS a page loads, gzipped after the load (compressing meanwhile would steal the page's CPU). */
async function bytesLoaded(path) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const bodies = [];
  page.on('response', (r) => {
    if (/\.(js|css)(\?|$)/.test(r.url())) bodies.push(r.body().catch(() => Buffer.alloc(0)));
  });
  await page.goto(base + path, { waitUntil: 'load' });
  await page.waitForTimeout(500); // KaTeX and its CSS arrive after the first frame: count them too
  const all = await Promise.all(bodies);
  await page.close();
  return all.reduce((sum, body) => sum + gzipSync(body).length, 0);
}

async function firstFrame(path) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(base + path, { waitUntil: 'load' });
  await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);
  const ms = await page.evaluate(() => performance.getEntriesByName('first-frame')[0].startTime);
  await page.close();
  return ms;
}

/**
 * Main-thread busy time until the first frame, from a trace: the CPU time of the renderer main thread's
 * tasks before the page's `first-frame` mark. Unlike the wall clock it leaves out the time the thread
 * waits (network, other processes on the same cores), which is what made the ratio jump between runs.
 */
async function busyUntilFirstFrame(path) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await browser.startTracing(page, { categories: ['toplevel', 'blink.user_timing', '__metadata'] });
  await page.goto(base + path, { waitUntil: 'load' });
  await page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString('utf8'));
  await page.close();
  const mark = traceEvents.find((e) => e.name === 'first-frame' && e.cat.includes('blink.user_timing'));
  const main = traceEvents.find(
    (e) => e.ph === 'M' && e.name === 'thread_name' && e.args.name === 'CrRendererMain' && e.pid === mark.pid,
  );
  // The thread's CPU time in its top-level tasks (their name has changed across Chromium versions),
  // nested ones counted once: CPU time, not the task's wall time, so that other processes competing
  // for the cores (a build, a second page) do not count. A task that holds the mark counts up to it.
  const tasks = traceEvents
    .filter(
      (e) =>
        e.pid === mark.pid &&
        e.tid === main.tid &&
        e.ph === 'X' &&
        /RunTask$/.test(e.name) &&
        e.ts <= mark.ts &&
        e.tdur !== undefined,
    )
    .sort((a, b) => a.ts - b.ts);
  let busyUs = 0,
    end = -Infinity;
  for (const e of tasks) {
    if (e.ts < end) continue; // inside a task already counted
    busyUs += e.ts + e.dur <= mark.ts ? e.tdur : mark.tts - e.tts;
    end = e.ts + e.dur;
  }
  return busyUs / 1000;
}

async function measureAll(pages) {
  const paths = [...new Set(pages.map((p) => p.path))]; // a page measured for two inputs loads the same way
  const frames = new Map(paths.map((path) => [path, []]));
  const busy = new Map(paths.map((path) => [path, []]));
  for (let round = 0; round < FIRST_FRAME_ROUNDS; round++) {
    for (const path of paths) {
      // interleaved: drift hits all alike
      frames.get(path).push(await firstFrame(path));
      busy.get(path).push(await busyUntilFirstFrame(path));
    }
  }
  const rows = [];
  for (const p of pages) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(base + p.path, { waitUntil: 'load' });
    await page.waitForTimeout(300);
    const costs = await p.drag(page);
    await page.close();
    rows.push({
      name: p.name,
      bytes: await bytesLoaded(p.path),
      firstFrame: spread(frames.get(p.path)),
      busy: spread(busy.get(p.path)),
      ...costs,
    });
  }
  return rows;
}

/** Drags a slider across: for each input event, the time until the frame that shows it has been drawn. */
async function dragSlider(page, label) {
  await page.evaluate(() => {
    window.__costs = [];
    window.__sameFrame = 0;
    window.__inputs = 0;
    const readout = document.querySelector('.panels');
    document.addEventListener(
      'input',
      () => {
        const t0 = performance.now();
        const before = window.__lastText;
        window.__inputs++;
        // our draw was requested during the input handler, so this callback runs after it, in the same frame
        requestAnimationFrame(() => {
          window.__costs.push(performance.now() - t0);
          const text = readout.innerText;
          if (text !== before) window.__sameFrame++;
          window.__lastText = text;
        });
      },
      true,
    );
    window.__lastText = readout.innerText;
  });
  const slider = page.getByRole('slider', { name: label, exact: true });
  await slider.scrollIntoViewIfNeeded(); // a slider below the fold (t) is dragged where it is seen
  const box = await slider.boundingBox();
  await page.mouse.move(box.x + 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 0; i <= 60; i++) {
    await page.mouse.move(box.x + 2 + (i / 60) * (box.width - 4), box.y + box.height / 2);
    await page.waitForTimeout(20);
  }
  await page.mouse.up();
  await page.waitForTimeout(100);
  const { costs, sameFrame, inputs } = await page.evaluate(() => ({
    costs: window.__costs,
    sameFrame: window.__sameFrame,
    inputs: window.__inputs,
  }));
  return { median: quantile(costs, 0.5), p95: quantile(costs, 0.95), inputs, sameFrame };
}

/** Drags on the canvas (from the centre of `from`, a selector over it, `below` px lower; else its left side): for each move, the time until the second frame after it. */
async function dragOrbit(page, from, below = 0) {
  await page.evaluate(() => {
    window.__costs = [];
    document.addEventListener(
      'pointermove',
      () => {
        const t0 = performance.now();
        requestAnimationFrame(() => requestAnimationFrame(() => window.__costs.push(performance.now() - t0)));
      },
      true,
    );
  });
  const box = await page.locator('canvas').boundingBox();
  const start = from ? await page.locator(from).boundingBox() : null;
  const [x0, y0] = start ? [start.x + start.width / 2, start.y + start.height / 2 + below] : [box.x + 100, box.y + 200];
  const step = start ? 1 : 6; // within a small target (an inset), small moves
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 0; i <= 60; i++) {
    await page.mouse.move(x0 + i * step, y0 + (i * step) / 6);
    await page.waitForTimeout(20);
  }
  await page.mouse.up();
  const costs = await page.evaluate(() => window.__costs);
  return { median: quantile(costs, 0.5), p95: quantile(costs, 0.95), inputs: costs.length, sameFrame: null };
}

/** Types an answer key by key, then Enter (which checks): for each key, the time until the frame after it. */
async function typeAndCheck(page, label, text) {
  await page.evaluate(() => {
    window.__costs = [];
    document.addEventListener(
      'keydown',
      () => {
        const t0 = performance.now();
        requestAnimationFrame(() => window.__costs.push(performance.now() - t0));
      },
      true,
    );
  });
  const field = page.getByLabel(label, { exact: true }).first();
  await field.click();
  for (const key of text) {
    await page.keyboard.type(key);
    await page.waitForTimeout(15);
  }
  await page.keyboard.press('Enter');
  await page.waitForTimeout(200);
  const costs = await page.evaluate(() => window.__costs);
  return { median: quantile(costs, 0.5), p95: quantile(costs, 0.95), inputs: costs.length, sameFrame: null };
}

/**
 * Presses Play and records every frame until it stops: the interval between frames (what the reader sees:
 * ≤ 16.7 ms is every frame at 60 Hz) and the script work inside each frame's animation callbacks (the
 * page's update and three.js's draw), read from a wrapped requestAnimationFrame.
 */
async function playFrames(page, label) {
  await page.evaluate(() => {
    const raf = window.requestAnimationFrame.bind(window);
    window.__work = new Map();
    window.requestAnimationFrame = (callback) =>
      raf((ts) => {
        const t0 = performance.now();
        try {
          callback(ts);
        } finally {
          window.__work.set(ts, (window.__work.get(ts) ?? 0) + performance.now() - t0);
        }
      });
  });
  const button = page.getByRole('button', { name: label });
  await button.scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  await page.evaluate(() => window.__work.clear());
  await button.click();
  await page.waitForFunction(
    (text) => [...document.querySelectorAll('button')].some((b) => b.textContent === text),
    label,
    { timeout: 15000 },
  );
  const frames = await page.evaluate(() => [...window.__work.entries()].sort((a, b) => a[0] - b[0]));
  const intervals = frames.slice(1).map(([ts], i) => ts - frames[i][0]);
  const work = frames.map(([, w]) => w);
  return {
    frames: frames.length,
    interval: { median: quantile(intervals, 0.5), p95: quantile(intervals, 0.95) },
    work: { median: quantile(work, 0.5), p95: quantile(work, 0.95) },
  };
}

const rows = await measureAll([BASELINE, ...MEASURES]);
const PLAYS = [
  { name: 'bare three.js (baseline)', path: 'bare/', button: 'Play' },
  { name: 'euler', path: 'euler/?lang=en', button: 'Play both paths' },
  { name: 'interpolation (four methods, three plots)', path: 'interpolation/?lang=en', button: 'Play all four' },
  { name: 'affine (three methods, det plot)', path: 'affine/?lang=en', button: 'Play the three motions' },
  { name: 'transforms (TR and RT, step by step)', path: 'transforms/?lang=en', button: 'Play the steps' },
];
const plays = [];
for (const p of PLAYS) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(base + p.path, { waitUntil: 'load' });
  await page.waitForTimeout(300);
  plays.push({ name: p.name, ...(await playFrames(page, p.button)) });
  await page.close();
}
await browser.close();
server.close();

const bare = rows[0];
const kb = (b) => (b / 1024).toFixed(1);
const ms = (x) => x.toFixed(1);
const range = (x) => `${ms(x.median)} (${ms(x.min)}–${ms(x.max)})`;
const table = [
  `| page | JS+CSS gzip KB | first frame, wall ms (min–max) | × bare | main-thread busy until first frame ms (min–max) | × bare | per input median ms | p95 ms | inputs shown in the next frame |`,
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...rows.map(
    (r) =>
      `| ${r.name} | ${kb(r.bytes)} | ${range(r.firstFrame)} | ${(r.firstFrame.median / bare.firstFrame.median).toFixed(2)} | ${range(r.busy)} | ${(r.busy.median / bare.busy.median).toFixed(2)} | ${ms(r.median)} | ${ms(r.p95)} | ${r.sameFrame === null ? '—' : `${r.sameFrame}/${r.inputs}`} |`,
  ),
].join('\n');
const playTable = [
  '| Play (t from 0 to 1) | frames | frame interval median ms | p95 ms | script work per frame median ms | p95 ms |',
  '|---|---:|---:|---:|---:|---:|',
  ...plays.map(
    (p) =>
      `| ${p.name} | ${p.frames} | ${ms(p.interval.median)} | ${ms(p.interval.p95)} | ${ms(p.work.median)} | ${ms(p.work.p95)} |`,
  ),
].join('\n');
mkdirSync(join(root, 'bench/results'), { recursive: true });
writeFileSync(join(root, 'bench/results/pages.md'), `${table}\n\n${playTable}\n`);
process.stdout.write(
  `Pages at 1280×800, headless Chromium (SwiftShader); medians of ${FIRST_FRAME_ROUNDS} interleaved rounds; targets: busy until first frame ≤ 1.5× bare, ≤ 250 KB gzip JS, p95 ≤ 16 ms\n${table}\n\n${playTable}\n`,
);
