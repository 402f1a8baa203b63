// `npm run bench`, pages part: builds the site and a bare three.js page, serves both, and in headless
// Chromium measures per page, beside the bare page in the same run:
// - the first frame: the main thread's CPU time until it (from a trace, split by phase at the user-timing
//   marks of src/ui/page.ts) and its wall time, interleaved rounds; the wall time again at CPU ×4;
// - the gzip bytes of JS+CSS loaded without scrolling and after scrolling to the bottom, chunk by chunk;
// - per input (a slider dragged, a 3D view dragged, a key typed), at CPU ×1 and ×4: the time until the
//   frame that draws it (one frame: the work; two frames: input → picture), median and p95;
// - Play: the frame interval and the script work per frame.
// Every figure with a budget (bench/budgets.ts) is printed against it; `--check` exits 1 if one is over.
// Flags: `--only=<page,…>` (page ids; the bare page always comes along), `--rounds=N` (fixed first-frame
// rounds; by default chosen per page by the spread). Results: bench/results/pages.md and pages.json.
import { build, runnerImport } from 'vite';
import { chromium } from '@playwright/test';
import { createServer } from 'node:http';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { extname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const started = Date.now();
const root = resolve(import.meta.dirname, '..');
const load = async (file) =>
  (await runnerImport(join(root, file), { configFile: false, root, logLevel: 'warn' })).module;
// the page registry (src/catalog.ts, through Vite for its glob of every meta.ts): every page is measured below
const { registry } = await load('src/catalog.ts');
const { parseArgs, quantile, spread, needsMoreRounds } = await load('bench/args.ts');
const { BUDGETS, budgetsTable, checkBudgets, marked } = await load('bench/budgets.ts');
const { TRACE_CATEGORIES, chunkName, firstFrameSplit } = await load('bench/trace.ts');

const options = parseArgs(process.argv.slice(2));

/** Registered pages not measured, and why. */
const NOT_MEASURED = {
  lecturer: 'no first-frame mark: no 3D view of its own (its previews are the other pages, measured here)',
};
/** What an input measure does, and the event it is timed from. */
const slider = (label) => ({ kind: 'slider', event: 'input', act: (p, steps) => dragSlider(p, label, steps) });
const orbit = (from, below = 0) => ({
  kind: 'drag',
  event: 'pointermove',
  act: (p, steps) => dragOrbit(p, from, below, steps),
});
const typed = (label, text) => ({ kind: 'type', event: 'keydown', act: (p) => typeAndCheck(p, label, text) });
const BASELINE = { name: 'bare three.js (baseline), orbiting', path: 'bare/', ...orbit() };
/** The gallery at `/` (the site's index, no registered page, no input): its first frame and bytes only (issue 27). */
const GALLERY = { name: 'gallery', path: '?lang=en' };
/** What is measured per page: a page's first segment of `path` is its id in the registry. */
const MEASURES = [
  { name: 'representations', path: 'representations/?lang=en', ...slider('β') },
  { name: 'euler', path: 'euler/?lang=en', ...slider('β') },
  { name: 'euler, scrubbing t', path: 'euler/?lang=en', ...slider('t') },
  { name: 'axis-angle', path: 'axis-angle/?lang=en', ...slider('θ') },
  { name: 'quaternions', path: 'quaternions/?lang=en', ...slider('θ₁') },
  { name: 'quaternions, S³ view, scrubbing t', path: 'quaternions/?lang=en&view=s3', ...slider('t') }, // issue 25
  { name: 'interpolation', path: 'interpolation/?lang=en', ...slider('α') },
  { name: 'interpolation, scrubbing t', path: 'interpolation/?lang=en', ...slider('t') },
  {
    name: 'interpolation, many keys, scrubbing t',
    path: 'interpolation/?lang=en&keys=0,0,0;0,0,90;60,0,90;60,120,90&t=1.5',
    ...slider('t'),
  },
  { name: 'affine', path: 'affine/?lang=en', ...slider('α₂') },
  { name: 'affine, scrubbing t', path: 'affine/?lang=en', ...slider('t') },
  { name: 'camera', path: 'camera/?lang=en', ...slider('θ') },
  { name: 'camera, yaw/pitch: the yaw slider', path: 'camera/?lang=en&mode=yawpitch', ...slider('Yaw') }, // issue 26
  { name: 'camera, orbiting the world view (two views drawn)', path: 'camera/?lang=en', ...orbit() },
  { name: 'camera, dragging the inset (two views drawn)', path: 'camera/?lang=en', ...orbit('.inset-frame') },
  // issue 26: the slide's compact embed, the libraries card in view beside θ (three snippets, five matrices)
  {
    name: 'camera, the libraries card in view (compact embed)',
    path: 'camera/?lang=en&mode=spherical&focus=libraries&embed=1&panels=compact',
    ...slider('θ'),
  },
  { name: 'arcball', path: 'arcball/?lang=en', ...slider('θ') },
  { name: 'arcball, dragging the object', path: 'arcball/?lang=en', ...orbit('.viewport canvas', 30) }, // on the object, clear of the p1/p2 handles
  {
    name: 'arcball, Shoemake, dragging the object',
    path: 'arcball/?lang=en&mode=shoemake',
    ...orbit('.viewport canvas', 30),
  },
  { name: 'transforms', path: 'transforms/?lang=en', ...slider('α') },
  { name: 'transforms, about the barycenter', path: 'transforms/?lang=en&mode=barycenter', ...slider('α') },
  { name: 'normals', path: 'normals/?lang=en', ...slider('θ') },
  { name: 'normals, orbiting the two renders', path: 'normals/?lang=en', ...orbit() },
  { name: 'normals, orbiting the teapot', path: 'normals/?lang=en&mesh=teapot', ...orbit() },
  {
    name: 'exercises, a 4×4 answer typed and checked',
    path: 'exercises/?lang=en&ex=inverse-srt&seed=3',
    ...typed('Row 1', '4, 0, 0, 0'),
  },
  {
    name: 'exercises, a formula typed and checked',
    path: 'exercises/?lang=en&ex=inverse-srt-expr',
    ...typed('Expression', "[(1/s)*R', -(1/s)*R'*t; 0, 1]"),
  },
];
/** The pages whose first frame is also taken at CPU ×4 (with the bare page). */
const FIRST_FRAME_AT_X4 = ['euler/?lang=en', 'axis-angle/?lang=en', 'transforms/?lang=en', 'camera/?lang=en'];
const PLAYS = [
  { name: 'bare three.js (baseline)', path: 'bare/', button: 'Play' },
  { name: 'euler', path: 'euler/?lang=en', button: 'Play both paths' },
  { name: 'interpolation (four methods, three plots)', path: 'interpolation/?lang=en', button: 'Play all four' },
  { name: 'affine (four methods, det plot)', path: 'affine/?lang=en', button: 'Play the four motions' },
  { name: 'transforms (TR and RT, step by step)', path: 'transforms/?lang=en', button: 'Play the steps' },
];
const pageId = (path) => (path === GALLERY.path ? 'gallery' : path.split('/')[0]);
{
  const { missing, unknown } = registry.unlisted(
    MEASURES.map((m) => pageId(m.path)),
    NOT_MEASURED,
  );
  if (missing.length || unknown.length)
    throw new Error(`bench/pages.mjs: registered pages not measured: ${missing}; measures of no page: ${unknown}`);
  const named = options.only?.filter((id) => id !== 'math' && id !== 'bare') ?? [];
  const strangers = named.filter((id) => id !== 'gallery' && !MEASURES.some((m) => pageId(m.path) === id));
  if (strangers.length)
    throw new Error(
      `--only: no measures of ${strangers} (the pages measured: ${[...new Set(MEASURES.map((m) => pageId(m.path)))]})`,
    );
}
const chosen = (path) => path === 'bare/' || options.only === null || options.only.includes(pageId(path));
const measures = [BASELINE, GALLERY, ...MEASURES].filter((m) => chosen(m.path));
if (measures.length === 1 && options.only !== null) {
  process.stdout.write('bench/pages.mjs: no page chosen by --only\n');
  process.exit(0);
}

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
const VIEW = { viewport: { width: 1280, height: 800 } };
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
/** Progress on stderr: the report is on stdout. */
const progress = (what) => process.stderr.write(`[bench ${((Date.now() - started) / 1000).toFixed(0)} s] ${what}\n`);
const firstFrameDrawn = (page) => page.waitForFunction(() => performance.getEntriesByName('first-frame').length > 0);

const sessions = new WeakMap(); // one CDP session per page: an emulation ends with its session
/** Slows the page's main thread as a cheap laptop's (Chromium's CPU throttling; 1: as fast as it is). */
async function throttle(page, rate) {
  if (!sessions.has(page)) sessions.set(page, await page.context().newCDPSession(page));
  await sessions.get(page).send('Emulation.setCPUThrottlingRate', { rate });
}

/** One load, traced until the first frame: its split (bench/trace.ts). */
async function tracedFirstFrame(path) {
  const page = await browser.newPage(VIEW);
  await browser.startTracing(page, { categories: [...TRACE_CATEGORIES] });
  await page.goto(base + path, { waitUntil: 'load' });
  await firstFrameDrawn(page);
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString('utf8'));
  await page.close();
  const split = firstFrameSplit(traceEvents);
  if (!split) throw new Error(`${path}: no first-frame mark in the trace`);
  return split;
}

/** One load at CPU ×4, untraced: the first frame's wall time. */
async function throttledFirstFrame(path) {
  const page = await browser.newPage(VIEW);
  await throttle(page, 4);
  await page.goto(base + path, { waitUntil: 'load' });
  await firstFrameDrawn(page);
  const ms = await page.evaluate(() => performance.getEntriesByName('first-frame')[0].startTime);
  await page.close();
  return ms;
}

/**
 * Interleaved rounds (drift hits all pages alike) of `sample(path)`; a page takes part in a round while
 * `more(its samples)` (a fixed count with --rounds, else chosen by the spread of `key`).
 */
async function rounds(paths, sample, key, fixed) {
  const got = new Map(paths.map((path) => [path, []]));
  const more = (xs) => (fixed ? xs.length < fixed : needsMoreRounds(xs.map(key)));
  for (let pending = paths, round = 1; pending.length; pending = paths.filter((p) => more(got.get(p))), round++) {
    progress(`${sample.name}: round ${round}, ${pending.length} page(s)`);
    for (const path of pending) got.get(path).push(await sample(path));
  }
  return got;
}

/** The split of the round whose busy time is the median (its phases add up, unlike per-phase medians). */
function medianRound(splits) {
  const sorted = [...splits].sort((a, b) => a.busy - b.busy);
  return sorted[Math.floor(sorted.length / 2)];
}

/**
 * Installs the input timing: `window.__bench.event` from its dispatch until `frames` animation frames
 * later. Timed from the capture at window (before the page's handlers) until the frames after the bubble
 * at window (after them: the draw they request comes before ours in that frame, so it counts). One frame
 * is also timed from a callback asked for in the capture, before the page's draw: the input handled.
 */
async function instrument(page) {
  await page.evaluate(() => {
    const bench = (window.__bench = { event: null, frames: 1, costs: [], handled: [], inputs: 0, sameFrame: 0 });
    const readout = () => document.querySelector('.panels')?.innerText ?? '';
    const after = (n, done) => requestAnimationFrame(() => (n > 1 ? after(n - 1, done) : done()));
    let pending = null;
    const timed = (start) => {
      pending = null;
      after(bench.frames, () => {
        bench.costs.push(performance.now() - start);
        if (bench.event !== 'input') return;
        const text = readout();
        if (text !== bench.lastText) bench.sameFrame++;
        bench.lastText = text;
      });
    };
    for (const type of ['input', 'pointermove', 'keydown']) {
      window.addEventListener(
        type,
        () => {
          if (type !== bench.event) return;
          bench.inputs++;
          const start = (pending = performance.now());
          if (bench.frames === 1) requestAnimationFrame(() => bench.handled.push(performance.now() - start));
          setTimeout(() => pending === start && timed(start)); // a handler stopped it: timed from the next task
        },
        true,
      );
      window.addEventListener(type, () => pending !== null && type === bench.event && timed(pending));
    }
  });
}

/** Runs one input measure on a loaded page: its costs until the `frames`-th frame, median and p95. */
async function timeInputs(page, m, { frames, steps }) {
  await page.evaluate(
    ({ event, frames }) => {
      Object.assign(window.__bench, { event, frames, costs: [], handled: [], inputs: 0, sameFrame: 0 });
      window.__bench.lastText = document.querySelector('.panels')?.innerText ?? '';
    },
    { event: m.event, frames },
  );
  await m.act(page, steps);
  await sleep(200); // the last frames drawn
  const { costs, handled, inputs, sameFrame } = await page.evaluate(() => {
    window.__bench.event = null;
    return window.__bench;
  });
  return {
    median: quantile(costs, 0.5),
    p95: quantile(costs, 0.95),
    handled: handled.length ? { median: quantile(handled, 0.5), p95: quantile(handled, 0.95) } : null,
    inputs,
    shownInNextFrame: m.event === 'input' && frames === 1 ? sameFrame : null,
  };
}

/** Drags a slider across from its left end, `steps` moves. */
async function dragSlider(page, label, steps) {
  const slider = page.getByRole('slider', { name: label, exact: true });
  await slider.scrollIntoViewIfNeeded(); // a slider below the fold (t) is dragged where it is seen
  const box = await slider.boundingBox();
  await page.mouse.move(box.x + 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 0; i <= steps; i++) {
    await page.mouse.move(box.x + 2 + (i / steps) * (box.width - 4), box.y + box.height / 2);
    await sleep(20);
  }
  await page.mouse.up();
}

/** Drags on the canvas (from the centre of `from`, a selector over it, `below` px lower; else its left side). */
async function dragOrbit(page, from, below, steps) {
  await page.evaluate(() => window.scrollTo(0, 0));
  const box = await page.locator('canvas').first().boundingBox();
  const start = from ? await page.locator(from).first().boundingBox() : null;
  const [x0, y0] = start ? [start.x + start.width / 2, start.y + start.height / 2 + below] : [box.x + 100, box.y + 200];
  const step = (start ? 60 : 360) / steps; // within a small target (an inset), small moves
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 0; i <= steps; i++) {
    await page.mouse.move(x0 + i * step, y0 + (i * step) / 6);
    await sleep(20);
  }
  await page.mouse.up();
}

/** Types an answer key by key into an emptied field, then Enter (which checks). */
async function typeAndCheck(page, label, text) {
  const field = page.getByLabel(label, { exact: true }).first();
  await field.fill('');
  await field.click();
  for (const key of text) {
    await page.keyboard.type(key);
    await sleep(15);
  }
  await page.keyboard.press('Enter');
}

/** Records the JS and CSS a page fetches, gzipped once it is quiet (compressing meanwhile would steal its CPU). */
function recordBytes(page) {
  const got = [];
  let inFlight = 0;
  let last = Date.now();
  let phase = 'initial';
  const isCode = (r) => /\.(js|css)(\?|$)/.test(r.url());
  page.on('request', (r) => isCode(r) && (inFlight++, (last = Date.now())));
  page.on('requestfailed', (r) => isCode(r) && inFlight--);
  page.on('requestfinished', (r) => {
    if (!isCode(r)) return;
    inFlight--;
    last = Date.now();
    const body = r.response().then((res) => (res ? res.body() : Buffer.alloc(0)));
    got.push({ url: r.url(), phase, body: body.catch(() => Buffer.alloc(0)) });
  });
  return {
    /**
     * Waits until no code is fetched for `quietMs` after an idle callback, then starts the next phase. After the
     * load, 1.5 s: KaTeX and uPlot come in the page's first idle moment after the first frame, which may be later
     * than 500 ms after the last chunk.
     */
    async settle(next, quietMs = 500) {
      await page.evaluate(() => new Promise((ok) => requestIdleCallback(ok, { timeout: 3000 })));
      for (const give = Date.now() + 8000; (inFlight > 0 || Date.now() - last < quietMs) && Date.now() < give;)
        await sleep(100);
      phase = next;
    },
    async chunks() {
      return Promise.all(
        got.map(async (g) => ({ name: chunkName(g.url), phase: g.phase, bytes: gzipSync(await g.body).length })),
      );
    },
  };
}

/** Scrolls down to the bottom a screen at a time, as a reader would (cards that wait for it come). */
async function scrollToBottom(page) {
  await page.evaluate(async () => {
    const frame = () => new Promise((ok) => requestAnimationFrame(() => ok()));
    for (let y = 0; y < document.documentElement.scrollHeight; y += window.innerHeight * 0.8) {
      window.scrollTo(0, y);
      await frame();
      await frame();
    }
    window.scrollTo(0, document.documentElement.scrollHeight);
    await frame();
  });
}

/**
 * One load of a page for all its measures: the bytes it loads without scrolling, then after scrolling
 * to the bottom; back at the top, each input measure at ×1 (60 moves) and at CPU ×4 (30 moves).
 */
async function measurePage(path, pageMeasures) {
  const page = await browser.newPage(VIEW);
  const bytes = recordBytes(page);
  await page.goto(base + path, { waitUntil: 'load' });
  await firstFrameDrawn(page);
  await bytes.settle('scrolled', 1500);
  await scrollToBottom(page);
  await bytes.settle('inputs');
  await page.evaluate(() => window.scrollTo(0, 0));
  await instrument(page);
  const inputs = [];
  for (const m of pageMeasures) {
    const x1 = await timeInputs(page, m, { frames: m.kind === 'drag' ? 2 : 1, steps: 60 });
    await throttle(page, 4);
    const x4 = await timeInputs(page, m, { frames: 2, steps: 30 });
    await throttle(page, 1);
    inputs.push({ name: m.name, path, kind: m.kind, x1, x4 });
  }
  const chunks = (await bytes.chunks()).filter((c) => c.phase !== 'inputs');
  await page.close();
  const sum = (phase) => chunks.filter((c) => c.phase === phase).reduce((s, c) => s + c.bytes, 0);
  return { bytes: { path, initial: sum('initial'), scrolled: sum('scrolled'), chunks }, inputs };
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
  await sleep(300);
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

const paths = [...new Set(measures.map((m) => m.path))]; // a page measured for two inputs loads once
const splits = await rounds(paths, tracedFirstFrame, (s) => s.busy, options.rounds);
const x4Paths = paths.filter((p) => p === 'bare/' || FIRST_FRAME_AT_X4.includes(p));
if (x4Paths.length < 2) x4Paths.push(paths[1]); // a --only without any of them: its first page
const x4Frames = await rounds(x4Paths, throttledFirstFrame, (ms) => ms, options.rounds ?? 3);
const loads = [];
for (const path of paths) {
  progress(`bytes and inputs: ${path}`);
  loads.push(
    await measurePage(
      path,
      measures.filter((m) => m.path === path && m.act), // the gallery: no input
    ),
  );
}
const plays = [];
for (const p of PLAYS.filter((p) => chosen(p.path))) {
  const page = await browser.newPage(VIEW);
  await page.goto(base + p.path, { waitUntil: 'load' });
  await firstFrameDrawn(page);
  await sleep(300);
  plays.push({ name: p.name, ...(await playFrames(page, p.button)) });
  await page.close();
}
await browser.close();
server.close();

// ---- the report ----
/** A page's path without the language every measure sets: `transforms/?mode=barycenter`. */
const label = (path) => {
  const [page, query] = path.split('?');
  const params = new URLSearchParams(query);
  params.delete('lang');
  return (params.size ? `${page}?${params}` : page) || 'gallery';
};
const firstFrames = paths.map((path) => {
  const all = splits.get(path);
  return {
    path,
    page: label(path),
    rounds: all.length,
    busy: spread(all.map((s) => s.busy)),
    wall: spread(all.map((s) => s.firstFrameWallMs ?? NaN)),
    split: medianRound(all),
  };
});
const bare = firstFrames[0];
const x4 = x4Paths.map((path) => ({ path, page: label(path), wall: spread(x4Frames.get(path)) }));
const bytes = loads.map((l) => ({ ...l.bytes, page: label(l.bytes.path) }));
const inputs = loads.flatMap((l) => l.inputs);
const orbitOfBare = inputs.find((m) => m.name === BASELINE.name);
const verdicts = checkBudgets({
  bare: { busyMs: bare.busy.median, orbitP95Ms: orbitOfBare.x1.p95 },
  pages: firstFrames.slice(1).map((f) => ({
    name: f.page,
    busyMs: f.busy.median,
    initialBytes: bytes.find((b) => b.path === f.path).initial,
  })),
  inputs: inputs
    .filter((m) => m !== orbitOfBare)
    .map((m) => ({ name: m.name, kind: m.kind, p95Ms: m.x1.p95, p95MsAtX4: m.x4.p95 })),
});
const verdict = (id, subject) => verdicts.find((v) => v.budget === id && v.subject === subject);

const kb = (b) => (b / 1024).toFixed(1);
const ms = (x) => (x === null || x === undefined || Number.isNaN(x) ? '—' : x.toFixed(1));
const range = (x) => `${ms(x.median)} (${ms(x.min)}–${ms(x.max)})`;
const table = (head, rows) =>
  [
    `| ${head.join(' | ')} |`,
    `|${head.map((_, i) => (i ? '---:' : '---')).join('|')}|`,
    ...rows.map((r) => `| ${r.join(' | ')} |`),
  ].join('\n');

const over = verdicts.filter((v) => !v.ok);
const summary = [
  `${verdicts.length - over.length} of ${verdicts.length} budgeted figures within budget.`,
  ...over.map((v) => {
    const b = BUDGETS.find((x) => x.id === v.budget);
    return `- over: ${v.subject}: ${b.figure} ${v.value.toFixed(2)}${b.unit === '× bare' ? '× bare' : ` ${b.unit}`} (budget ${b.limit})`;
  }),
].join('\n');
const firstFrameTable = table(
  ['page', 'rounds', 'first frame, wall ms (min–max)', 'main-thread busy until it, CPU ms (min–max)', '× bare (≤ 1.5)'],
  firstFrames.map((f) => [
    f.page,
    f.rounds,
    range(f.wall),
    range(f.busy),
    f === bare ? '1.00' : marked(verdict('busy', f.page), 2),
  ]),
);
const splitTable = table(
  [
    'page',
    'busy',
    'loading',
    'evaluating modules',
    'page:cards',
    'page:derive',
    'card updates',
    'top three',
    'first render',
    'other',
    'of which V8 compiled (lazily)',
  ],
  firstFrames.map(({ page, split: s }) => [
    page,
    ms(s.busy),
    ms(s.loading),
    ms(s.evaluate),
    ms(s.cards),
    ms(s.derive),
    ms(s.updates),
    s.topUpdates.map((c) => `${c.id} ${ms(c.ms)}`).join(', ') || '—',
    ms(s.render),
    ms(s.other),
    `${ms(s.compile.total)} (${ms(s.compile.lazy)})`,
  ]),
);
const x4Table = table(
  ['page', 'rounds', 'first frame at CPU ×4, wall ms (min–max)', '× bare'],
  x4.map((f) => [f.page, f.wall.n, range(f.wall), (f.wall.median / x4[0].wall.median).toFixed(2)]),
);
const bytesTable = table(
  ['page', 'JS+CSS gzip KB without scrolling (≤ 250)', 'more after scrolling to the bottom KB', 'chunks'],
  bytes.map((b) => [
    b.page,
    b.page === label(BASELINE.path) ? kb(b.initial) : marked(verdict('bytes', b.page)),
    kb(b.scrolled),
    b.chunks.length,
  ]),
);
const chunkNames = [...new Set(bytes.flatMap((b) => b.chunks.map((c) => c.name)))].sort();
const mapTable = table(
  ['chunk (gzip KB; ↓ after scrolling)', ...bytes.map((b) => b.page)],
  chunkNames.map((name) => [
    name,
    ...bytes.map((b) => {
      const got = b.chunks.filter((c) => c.name === name);
      if (!got.length) return '·';
      return `${kb(got.reduce((s, c) => s + c.bytes, 0))}${got.some((c) => c.phase === 'scrolled') ? ' ↓' : ''}`;
    }),
  ]),
);
const inputTable = table(
  [
    'input',
    'kind',
    '×1 handled, before the draw: median / p95 ms',
    '×1 median ms',
    '×1 p95 ms (slider ≤ 16; drag ≤ 1.15× bare)',
    'shown in the next frame',
    '×4 input → picture median ms',
    '×4 p95 ms (≤ 50)',
  ],
  inputs.map((m) => [
    m.name,
    m.kind === 'drag' ? 'drag (two frames)' : `${m.kind} (one frame)`,
    m.x1.handled ? `${ms(m.x1.handled.median)} / ${ms(m.x1.handled.p95)}` : '—',
    ms(m.x1.median),
    m === orbitOfBare
      ? ms(m.x1.p95)
      : m.kind === 'drag'
        ? `${ms(m.x1.p95)} (${marked(verdict('drag', m.name), 2)} × bare)`
        : m.kind === 'slider'
          ? marked(verdict('input', m.name))
          : ms(m.x1.p95),
    m.x1.shownInNextFrame === null ? '—' : `${m.x1.shownInNextFrame}/${m.x1.inputs}`,
    ms(m.x4.median),
    m === orbitOfBare ? ms(m.x4.p95) : marked(verdict('picture4', m.name)),
  ]),
);
const playTable = table(
  ['Play (t from 0 to 1)', 'frames', 'frame interval median ms', 'p95 ms', 'script work per frame median ms', 'p95 ms'],
  plays.map((p) => [p.name, p.frames, ms(p.interval.median), ms(p.interval.p95), ms(p.work.median), ms(p.work.p95)]),
);
const elapsed = (Date.now() - started) / 1000;
const roundsSaid = options.rounds
  ? `${options.rounds} interleaved rounds`
  : 'interleaved rounds chosen per page by the spread (3–7)';
const report = `# Pages bench

Headless Chromium (SwiftShader) at 1280×800, beside a bare three.js page in the same run; ${roundsSaid};
${(elapsed / 60).toFixed(1)} min${options.only ? `; only ${options.only.join(', ')}` : ''}. ✓ within budget, ✗ over.

## Budgets

${budgetsTable()}

${summary}

## First frame

${firstFrameTable}

## First-frame split (main thread, CPU ms, the median round)

Loading: until the first module evaluates (HTML, CSS, module compile on this thread). Evaluating modules:
until \`page:run\`. Card updates: the \`card:<id>\` first updates. First render: from the last card's update
to \`first-frame\`. Other: runPage's own work between the measures. V8's compile time is inside the phases.

${splitTable}

## First frame at CPU ×4 (wall)

${x4Table}

## Bytes

${bytesTable}

### Chunks per page

${mapTable}

## Inputs

One frame: from the input until the frame that draws it, the page's draw included (the work); handled:
until the same frame's callbacks before the draw (the input handlers' work only). Two frames: until the
frame after it (the picture shown). ×4: Chromium's CPU throttling, two frames, 30 moves.

${inputTable}

## Play

${playTable}
`;
mkdirSync(join(root, 'bench/results'), { recursive: true });
writeFileSync(join(root, 'bench/results/pages.md'), report);
writeFileSync(
  join(root, 'bench/results/pages.json'),
  `${JSON.stringify(
    {
      generated: new Date().toISOString(),
      options,
      minutes: +(elapsed / 60).toFixed(2),
      budgets: BUDGETS,
      verdicts,
      firstFrames,
      firstFramesAtX4: x4,
      bytes,
      inputs,
      plays,
    },
    null,
    1,
  )}\n`,
);
process.stdout.write(`${report}\n(bench/results/pages.md, pages.json)\n`);
if (options.check && over.length) {
  process.stdout.write(`\n--check: ${over.length} figure(s) over budget\n`);
  process.exitCode = 1;
}
