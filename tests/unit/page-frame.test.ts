/** The page frame's pure parts (src/ui/page.ts): what a postMessage set-state becomes. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import { messageParams } from '../../src/ui/page';
import * as normals from '../../src/pages/normals/state';
import { ParamReader } from '../../src/ui/url';

describe('messageParams: a set-state message as URL parameters (item 20)', () => {
  it('a nested array, as a JS author writes a matrix, is read row by row, as its string form', () => {
    const nested = messageParams({
      m: [
        [1, 2, 0],
        [0, 0.5, 0],
        [0, 0, 1],
      ],
    });
    expect(nested).toEqual({ params: [['m', '1,2,0,0,0.5,0,0,0,1']], ignored: [] });
    const flat = messageParams({ m: '1,2,0,0,0.5,0,0,0,1' });
    const state = (p: [string, string][]) => normals.parse(new URLSearchParams(p)).state;
    expect(state(nested.params)).toEqual(state(flat.params));
    expect(state(nested.params).m).toEqual([1, 2, 0, 0, 0.5, 0, 0, 0, 1]);
  });
  it('strings, numbers, booleans and flat arrays as before; every digit kept', () => {
    expect(messageParams({ conv: 'XYZ', t: 0.1 + 0.2, shortest: false, euler: [5, 90, 15] }).params).toEqual([
      ['conv', 'XYZ'],
      ['t', '0.30000000000000004'],
      ['shortest', '0'],
      ['euler', '5,90,15'],
    ]);
  });
  it('refuses what is not (nested arrays of) finite numbers: empty rows, NaN, strings inside, objects', () => {
    for (const value of [
      [],
      [[]],
      [[1, 2], []],
      [[1, NaN]],
      [[1, '2']],
      [1, [2, Infinity]],
      { a: 1 },
      null,
      undefined,
    ]) {
      expect(messageParams({ m: value })).toEqual({
        params: [],
        ignored: [{ name: 'm', reason: { key: 'reason.messageValue' } }],
      });
    }
  });
  it('any nested array of finite doubles reads back, flattened, as the very same numbers', () => {
    fc.assert(
      fc.property(
        fc.array(fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 1, maxLength: 4 }), {
          minLength: 1,
          maxLength: 4,
        }),
        (rows) => {
          const { params } = messageParams({ v: rows });
          const flat = rows.flat();
          const back = new ParamReader(new URLSearchParams(params)).numbers('v', flat.length, [], -Infinity, Infinity);
          expect(back).toEqual(flat.map((x) => x + 0));
        },
      ),
    );
  });
});
