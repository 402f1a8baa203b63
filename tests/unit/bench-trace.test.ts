import { describe, expect, it } from 'vitest';
import { chunkName, cpuClock, firstFrameSplit, type TraceEvent } from '../../bench/trace';

const main = { pid: 1, tid: 10 };
const x = (
  name: string,
  ts: number,
  dur: number,
  tts: number,
  tdur: number,
  args?: TraceEvent['args'],
): TraceEvent => ({
  name,
  cat: name.startsWith('V8.') ? 'disabled-by-default-v8.compile' : 'v8',
  ph: 'X',
  ...main,
  ts,
  dur,
  tts,
  tdur,
  ...(args ? { args } : {}),
});
const mark = (name: string, ts: number, tts: number, startTime?: number): TraceEvent => ({
  name,
  cat: 'blink.user_timing',
  ph: 'I',
  ...main,
  ts,
  tts,
  ...(startTime === undefined ? {} : { args: { data: { startTime } } }),
});
const measure = (name: string, start: number, end: number, id: string): TraceEvent[] => [
  { name, cat: 'blink.user_timing', ph: 'b', ...main, ts: start, id },
  { name, cat: 'blink.user_timing', ph: 'e', ...main, ts: end, id },
];

/**
 * A page load in µs: a first task (2 ms of CPU, a module compiled), the thread idle 2000–5000, then the
 * modules' evaluation, during which the thread runs half the time (wall 2 µs per µs of CPU).
 */
const trace: TraceEvent[] = [
  { name: 'thread_name', cat: '__metadata', ph: 'M', ...main, ts: 0, args: { name: 'CrRendererMain' } },
  { ...x('ThreadControllerImpl::RunTask', 90_000, 9_000, 0, 9_000), pid: 2 }, // another renderer's
  x('ThreadControllerImpl::RunTask', 0, 2000, 100, 2000),
  x('v8.compileModule', 1000, 400, 1100, 300, { data: { url: 'http://127.0.0.1/assets/three-CJo0zKgN.js' } }),
  x('ThreadControllerImpl::RunTask', 5000, 20_000, 2100, 10_000),
  x('v8.evaluateModule', 5000, 16_000, 2100, 8000),
  mark('page:run', 7000, 3100),
  x('V8.CompileCode', 8000, 1000, 3600, 500),
  x('V8.ParseFunction', 8100, 200, 3650, 100), // inside the compile: counted once
  ...measure('page:cards', 8000, 11_000, '0x1'),
  ...measure('page:derive', 11_000, 13_000, '0x1'),
  ...measure('card:stage', 13_000, 15_000, '0x1'),
  ...measure('card:readout', 15_000, 19_000, '0x2'),
  mark('first-frame', 23_000, 11_100, 23.5),
  ...measure('card:late', 24_000, 24_500, '0x3'), // after the first frame
];

describe('cpuClock', () => {
  const cpu = cpuClock(trace.filter((e) => e.pid === 1));
  it('stands still while the thread waits, and runs at the thread’s rate inside a task', () => {
    expect(cpu(2000)).toBe(2100);
    expect(cpu(3500)).toBe(2100);
    expect(cpu(5000)).toBe(2100);
    expect(cpu(11_000)).toBe(5100);
    expect(cpu(-1)).toBe(100);
    expect(cpu(1e9)).toBe(12_100);
  });
});

describe('firstFrameSplit', () => {
  const split = firstFrameSplit(trace)!;
  it('splits the main thread’s CPU time until the first frame at the marks', () => {
    expect(split.busy).toBeCloseTo(11);
    expect(split.loading).toBeCloseTo(2);
    expect(split.evaluate).toBeCloseTo(1);
    expect(split.cards).toBeCloseTo(1.5);
    expect(split.derive).toBeCloseTo(1);
    expect(split.updates).toBeCloseTo(3);
    expect(split.topUpdates).toEqual([
      { id: 'readout', ms: 2 },
      { id: 'stage', ms: 1 },
    ]);
    expect(split.render).toBeCloseTo(2);
    expect(split.other).toBeCloseTo(0.5); // between page:run and page:cards
    expect(split.firstFrameWallMs).toBe(23.5);
  });

  it('counts V8’s compile time once, by script where the trace names it', () => {
    expect(split.compile.lazy).toBeCloseTo(0.5);
    expect(split.compile.byScript).toEqual({ 'three.js': 0.3 });
    expect(split.compile.total).toBeCloseTo(0.8);
  });

  it('leaves the phases of missing marks out (the bare page: one module draws its frame)', () => {
    const bare = firstFrameSplit(trace.filter((e) => e.name !== 'page:run' && !/^(page|card):/.test(e.name)))!;
    expect(bare.busy).toBeCloseTo(11);
    expect(bare.evaluate).toBeCloseTo(9);
    expect([bare.cards, bare.derive, bare.updates, bare.render]).toEqual([null, null, null, null]);
    expect(bare.other).toBeCloseTo(0);
  });

  it('is null for a trace without a first frame', () => {
    expect(firstFrameSplit(trace.filter((e) => e.name !== 'first-frame'))).toBeNull();
  });
});

describe('chunkName', () => {
  it('drops Vite’s content hash, even one with a dash', () => {
    expect(chunkName('http://h/assets/three-CJo0zKgN.js')).toBe('three.js');
    expect(chunkName('http://h/assets/euler-inputs-CR-du1Bd.js?x=1')).toBe('euler-inputs.js');
    expect(chunkName('http://h/assets/styles-DpF0JLQ_.css')).toBe('styles.css');
    expect(chunkName('http://h/bare/index.js')).toBe('index.js');
  });
});
