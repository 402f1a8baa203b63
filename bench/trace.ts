/**
 * The first-frame split from a Chromium trace (categories `TRACE_CATEGORIES`): the renderer main thread's
 * CPU time until the page's `first-frame` mark, cut at the user-timing marks of src/ui/page.ts. CPU time,
 * not wall time, so that other processes on the same cores do not count: a point in wall time (a measure's
 * start or end has no thread time of its own) is mapped to the thread's CPU clock by interpolating between
 * the thread's own events, whose clock stands still while the thread waits.
 */
export const TRACE_CATEGORIES = [
  'toplevel',
  'blink.user_timing',
  '__metadata',
  'v8',
  'disabled-by-default-v8.compile',
] as const;

export interface TraceEvent {
  readonly name: string;
  readonly cat: string;
  readonly ph: string;
  readonly pid: number;
  readonly tid: number;
  readonly ts: number;
  readonly dur?: number;
  readonly tts?: number;
  readonly tdur?: number;
  readonly id?: string;
  readonly id2?: { readonly local?: string; readonly global?: string };
  readonly args?: { readonly name?: string; readonly data?: { readonly url?: string; readonly startTime?: number } };
}

/** The main thread's CPU time (ms) until the first frame, by phase; a phase whose marks are missing is null. */
export interface FirstFrameSplit {
  readonly busy: number;
  /** Until the first module evaluates: navigation, HTML, CSS, the modules' compile on this thread. */
  readonly loading: number;
  /** Evaluating the modules until `page:run` (for a page without it, until the first frame). */
  readonly evaluate: number;
  readonly cards: number | null;
  readonly derive: number | null;
  /** The cards' first updates (`card:<id>`), summed, and the three that cost most. */
  readonly updates: number | null;
  readonly topUpdates: readonly { readonly id: string; readonly ms: number }[];
  /** From the last card's first update to the first frame (three.js's first render, labels placed). */
  readonly render: number | null;
  /** The rest: runPage's own work between the measures, tasks outside the phases. */
  readonly other: number;
  /** Of the above, the time V8 spent compiling: functions compiled on their first call, and scripts by URL. */
  readonly compile: {
    readonly total: number;
    readonly lazy: number;
    readonly byScript: Readonly<Record<string, number>>;
  };
  /** The first frame's wall time (performance.now() at the mark). */
  readonly firstFrameWallMs: number | null;
}

const isMark = (e: TraceEvent, name: string) => e.name === name && e.cat.includes('blink.user_timing');
const COMPILE = /^(V8\.(Compile|Parse)|v8\.(compile|parse))/;

/** A chunk's name without Vite's content hash: `three-CJo0zKgN.js` → `three.js`. */
export function chunkName(url: string): string {
  const file = url.split(/[?#]/)[0]!.split('/').pop() ?? url;
  return file.replace(/-[\w-]{8}(\.\w+)$/, '$1');
}

/** The thread's CPU clock (µs) at a wall time, from its events' (ts, tts) begin and end points. */
export function cpuClock(events: readonly TraceEvent[]): (ts: number) => number {
  const points: [number, number][] = [];
  for (const e of events) {
    if (e.tts === undefined) continue;
    points.push([e.ts, e.tts]);
    if (e.dur !== undefined && e.tdur !== undefined) points.push([e.ts + e.dur, e.tts + e.tdur]);
  }
  points.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  for (let i = 1; i < points.length; i++) points[i]![1] = Math.max(points[i]![1], points[i - 1]![1]);
  return (ts) => {
    if (points.length === 0) return 0;
    if (ts <= points[0]![0]) return points[0]![1];
    let lo = 0,
      hi = points.length - 1;
    if (ts >= points[hi]![0]) return points[hi]![1];
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (points[mid]![0] <= ts) lo = mid;
      else hi = mid;
    }
    const [t0, c0] = points[lo]!;
    const [t1, c1] = points[hi]!;
    return t1 === t0 ? c1 : c0 + ((ts - t0) / (t1 - t0)) * (c1 - c0);
  };
}

/** The user-timing measures (async begin/end pairs) as wall intervals, in the order they began. */
function measures(events: readonly TraceEvent[]): { name: string; start: number; end: number }[] {
  const open = new Map<string, number>();
  const out: { name: string; start: number; end: number }[] = [];
  for (const e of events) {
    if (!e.cat.includes('blink.user_timing') || (e.ph !== 'b' && e.ph !== 'e')) continue;
    const key = `${e.name}#${e.id ?? e.id2?.local ?? e.id2?.global ?? ''}`;
    if (e.ph === 'b') open.set(key, e.ts);
    else if (open.has(key)) {
      out.push({ name: e.name, start: open.get(key)!, end: e.ts });
      open.delete(key);
    }
  }
  return out.sort((a, b) => a.start - b.start);
}

/** The compile events' CPU time (outermost only: a parse inside a compile is counted once), by script. */
function compileTime(main: readonly TraceEvent[], until: number) {
  const byScript: Record<string, number> = {};
  let lazy = 0,
    end = -Infinity;
  const compiles = main.filter((e) => e.ph === 'X' && COMPILE.test(e.name) && e.tdur !== undefined && e.ts < until);
  for (const e of compiles.sort((a, b) => a.ts - b.ts || (b.dur ?? 0) - (a.dur ?? 0))) {
    if (e.ts < end) continue;
    end = e.ts + (e.dur ?? 0);
    const url = e.args?.data?.url;
    const ms = e.tdur! / 1000;
    if (url) byScript[chunkName(url)] = (byScript[chunkName(url)] ?? 0) + ms;
    else lazy += ms;
  }
  const total = lazy + Object.values(byScript).reduce((s, x) => s + x, 0);
  return { total, lazy, byScript };
}

/** The split of one page load's trace, or null when it holds no `first-frame` mark. */
export function firstFrameSplit(events: readonly TraceEvent[]): FirstFrameSplit | null {
  const frame = events.find((e) => isMark(e, 'first-frame'));
  if (!frame) return null;
  const thread = events.find(
    (e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && e.pid === frame.pid,
  );
  const main = events.filter((e) => e.pid === frame.pid && e.tid === (thread?.tid ?? frame.tid));
  const cpu = cpuClock(main.filter((e) => e.ts <= frame.ts));
  const ms = (from: number, to: number) => Math.max(0, cpu(to) - cpu(from)) / 1000;
  const origin = Math.min(...main.filter((e) => e.tts !== undefined).map((e) => e.ts));
  const busy = ms(origin, frame.ts);
  const run = main.find((e) => isMark(e, 'page:run'));
  const evaluation = main.find((e) => e.name === 'v8.evaluateModule' && e.ts < frame.ts);
  const evalStart = evaluation?.ts ?? run?.ts ?? frame.ts;
  const loading = ms(origin, evalStart);
  const evaluate = ms(evalStart, run?.ts ?? frame.ts);
  const all = measures(main).filter((m) => m.end <= frame.ts);
  const one = (name: string) => {
    const m = all.find((x) => x.name === name);
    return m ? ms(m.start, m.end) : null;
  };
  const cardMeasures = all.filter((m) => m.name.startsWith('card:'));
  const perCard = cardMeasures.map((m) => ({ id: m.name.slice(5), ms: ms(m.start, m.end) }));
  const updates = perCard.length ? perCard.reduce((s, c) => s + c.ms, 0) : null;
  const lastCard = cardMeasures.length ? Math.max(...cardMeasures.map((m) => m.end)) : null;
  const render = lastCard === null ? null : ms(lastCard, frame.ts);
  const cards = one('page:cards');
  const derive = one('page:derive');
  const parts = [loading, evaluate, cards, derive, updates, render].reduce<number>((s, x) => s + (x ?? 0), 0);
  return {
    busy,
    loading,
    evaluate,
    cards,
    derive,
    updates,
    topUpdates: [...perCard].sort((a, b) => b.ms - a.ms).slice(0, 3),
    render,
    other: Math.max(0, busy - parts),
    compile: compileTime(main, frame.ts),
    firstFrameWallMs: frame.args?.data?.startTime ?? null,
  };
}
