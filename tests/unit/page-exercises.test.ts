import { describe, expect, it } from 'vitest';
import { EXERCISES, ORDER } from '../../src/exercises';
import {
  DEFAULT_STATE,
  derive,
  MAX_SEED,
  nextSeed,
  PARTS,
  parse,
  serialize,
  sheetQuery,
  type State,
} from '../../src/pages/exercises/state';
import { parseReportingUnknown } from '../../src/ui/page';

const read = (query: string) => parseReportingUnknown(parse, new URLSearchParams(query));
const [A, B, C] = EXERCISES.map((e) => e.id) as [string, string, string];

describe('exercises page state', () => {
  it('no parameter: the list, seed 1', () => {
    expect(read('')).toEqual({ state: DEFAULT_STATE, ignored: [] });
    expect(derive(DEFAULT_STATE)).toEqual({ mode: 'list', instances: [] });
  });
  it('ex and seed: one exercise, that instance', () => {
    const { state, ignored } = read(`ex=${A}&seed=42`);
    expect(ignored).toEqual([]);
    expect(state).toEqual({ ex: A, sheet: null, seed: 42, print: false, solutions: true });
    const d = derive(state);
    expect(d.mode).toBe('exercise');
    expect(d.instances.map((i) => [i.id, i.seed])).toEqual([[A, 42]]);
  });
  it('sheet: the exercises in the order given, one seed for all', () => {
    const { state, ignored } = read(`sheet=${C},${A},${B}&seed=7`);
    expect(ignored).toEqual([]);
    expect(state.sheet).toEqual([C, A, B]);
    expect(derive(state).instances.map((i) => `${i.id}@${i.seed}`)).toEqual([`${C}@7`, `${A}@7`, `${B}@7`]);
  });
  it('unknown ids are reported by name, and the list is shown', () => {
    const ex = read('ex=no-such<b>thing</b>');
    expect(ex.state).toEqual(DEFAULT_STATE);
    expect(ex.ignored).toEqual([
      { name: 'ex', reason: { key: 'exercises.reasonUnknownIds', vars: { ids: '“no-such<b>thing</b>”' } } },
    ]);
    const sheet = read('sheet=nope,nada');
    expect(sheet.state.sheet).toBeNull();
    expect(sheet.ignored).toEqual([
      { name: 'sheet', reason: { key: 'exercises.reasonUnknownIds', vars: { ids: '“nope”, “nada”' } } },
    ]);
    expect(derive(sheet.state).mode).toBe('list');
  });
  it('a sheet with some unknown ids keeps the others and names the rest', () => {
    const { state, ignored } = read(`sheet=${A},typo,${B}`);
    expect(state.sheet).toEqual([A, B]);
    expect(ignored).toEqual([
      { name: 'sheet', reason: { key: 'exercises.reasonSomeUnknown', vars: { ids: '“typo”' } } },
    ]);
  });
  it('a repeated id appears once on the sheet, and says so: every count is of the same exercises', () => {
    const { state, ignored } = read(`sheet=${A},typo,${A},${B}`);
    expect(state.sheet).toEqual([A, B]);
    expect(ignored).toEqual([
      { name: 'sheet', reason: { key: 'exercises.reasonSomeUnknown', vars: { ids: '“typo”' } } },
      { name: 'sheet', reason: { key: 'exercises.reasonRepeated', vars: { ids: `“${A}”` } } },
    ]);
    expect(derive(state).instances).toHaveLength(2);
  });
  it('bad seeds, print alone, ex with sheet, an empty or endless sheet: reported, defaults kept', () => {
    for (const seed of ['0', '-3', '1.5', 'abc', '', String(MAX_SEED + 1), '1e3']) {
      const { state, ignored } = read(`ex=${A}&seed=${seed}`);
      expect(state.seed, seed).toBe(1);
      expect(
        ignored.map((i) => i.name),
        seed,
      ).toEqual(['seed']);
    }
    expect(read('print=1')).toEqual({
      state: DEFAULT_STATE,
      ignored: [{ name: 'print', reason: { key: 'exercises.reasonPrintAlone' } }],
    });
    expect(read('print=yes').ignored.map((i) => i.name)).toEqual(['print']);
    const both = read(`ex=${A}&sheet=${B}`);
    expect(both.state.sheet).toEqual([B]);
    expect(both.state.ex).toBeNull();
    expect(both.ignored.map((i) => i.name)).toEqual(['ex']);
    expect(read('sheet=,,').ignored.map((i) => i.reason.key)).toEqual(['exercises.reasonEmptySheet']);
    expect(read(`sheet=${Array(61).fill(A).join(',')}`).state.sheet).toBeNull();
  });
  it('round trip: serialize then parse gives the same state, with nothing ignored', () => {
    const states: State[] = [
      DEFAULT_STATE,
      { ...DEFAULT_STATE, seed: 5 },
      { ex: B, sheet: null, seed: 1, print: false, solutions: true },
      { ex: A, sheet: null, seed: 99, print: true, solutions: true },
      { ex: A, sheet: null, seed: 99, print: true, solutions: false },
      { ex: null, sheet: [C, A, B], seed: 3, print: false, solutions: true },
      { ex: null, sheet: [B], seed: MAX_SEED, print: true, solutions: true },
      { ex: null, sheet: [C, B], seed: 8, print: true, solutions: false },
    ];
    for (const s of states) expect(read(serialize(s).toString())).toEqual({ state: s, ignored: [] });
    expect(serialize({ ...DEFAULT_STATE, ex: A }).toString()).toBe(`ex=${A}&seed=1`); // a link to exactly this instance
    expect(sheetQuery([B, A], 12, true).toString()).toBe(`sheet=${B}%2C${A}&seed=12&print=1`);
    expect(sheetQuery([B, A], 12, true, false).toString()).toBe(`sheet=${B}%2C${A}&seed=12&print=1&solutions=0`);
  });
  it('solutions=0: the print view without its solutions; a notice without print, a bad value named', () => {
    expect(read(`sheet=${A},${B}&print=1&solutions=0`)).toEqual({
      state: { ex: null, sheet: [A, B], seed: 1, print: true, solutions: false },
      ignored: [],
    });
    expect(read(`ex=${A}&print=1&solutions=1`)).toEqual({
      state: { ...DEFAULT_STATE, ex: A, print: true },
      ignored: [],
    });
    expect(read(`ex=${A}&solutions=0`)).toEqual({
      state: { ...DEFAULT_STATE, ex: A },
      ignored: [{ name: 'solutions', reason: { key: 'exercises.reasonSolutionsAlone' } }],
    });
    expect(read(`ex=${A}&print=1&solutions=no`).ignored).toEqual([
      { name: 'solutions', reason: { key: 'reason.oneOf', vars: { allowed: '0, 1' } } },
    ]);
    expect(read(`ex=${A}&print=1&solutions=no`).state.solutions).toBe(true);
  });
  it('the lecture parts hold every exercise once, in ORDER', () => {
    expect(PARTS).toHaveLength(6);
    expect(PARTS.flatMap((p) => p.ids)).toEqual(ORDER.filter((id) => EXERCISES.some((e) => e.id === id)));
    expect(PARTS.flatMap((p) => p.ids).sort()).toEqual(EXERCISES.map((e) => e.id).sort());
  });
  it('a new seed is another positive integer', () => {
    const values = [0.0001, 0.5];
    expect(nextSeed(1, () => values.shift()!)).toBe(5000); // 1 + floor(0.0001 × 9999) = 1 is the current one: drawn again
    for (let i = 0; i < 50; i++) {
      const s = nextSeed(7);
      expect(Number.isInteger(s) && s >= 1 && s !== 7).toBe(true);
    }
  });
});
