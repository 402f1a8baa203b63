import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as normals from '../../src/pages/normals/state';
import * as axisAngle from '../../src/pages/axis-angle/state';
import { ParamReader, snapNoise, urlNumbers } from '../../src/ui/url';
import { translator } from '../../src/i18n';

describe('URL numbers: the English rule, and a reason said right', () => {
  it('reads dot decimals with commas between, whatever the page language', () => {
    const read = new ParamReader(new URLSearchParams('euler=10.5,20,-30&t=0.25'));
    expect(read.numbers('euler', 3, [0, 0, 0], -1e4, 1e4)).toEqual([10.5, 20, -30]);
    expect(read.numbers('t', 1, [0], 0, 1)).toEqual([0.25]);
    expect(read.ignored).toEqual([]);
  });
  it('a decimal comma in a URL is two numbers: ignored, with a singular reason for one number', () => {
    const read = new ParamReader(new URLSearchParams('t=0,5&euler=1,2'));
    expect(read.numbers('t', 1, [0.5], 0, 1)).toEqual([0.5]);
    expect(read.numbers('euler', 3, [0, 0, 0], -1e4, 1e4)).toEqual([0, 0, 0]);
    const en = translator('en');
    expect(read.ignored.map(({ name, reason }) => [name, en(reason.key, reason.vars)])).toEqual([
      ['t', 'expected a number between 0 and 1'],
      ['euler', 'expected 3 numbers between −10000 and 10000'],
    ]);
    expect(translator('fr')(read.ignored[1]!.reason.key, read.ignored[1]!.reason.vars)).toBe(
      'il faut 3 nombres entre −10000 et 10000',
    );
  });
});

describe('urlNumbers: what a URL keeps (item 16: every digit)', () => {
  const readBack = (text: string) =>
    new ParamReader(new URLSearchParams(`v=${text}`)).numbers('v', 1, [NaN], -Infinity, Infinity)[0]!;
  it('the shortest text that reads back as the same double: tiny and huge values kept, no “+”, no −0', () => {
    expect(urlNumbers([20.1, -35, 0.1 + 0.2])).toBe('20.1,-35,0.30000000000000004');
    expect(urlNumbers([1e-7, 1e-300, 1e300, 1e20, 1.5e21])).toBe('1e-7,1e-300,1e300,100000000000000000000,1.5e21');
    expect(urlNumbers([-0, 1234.56789, Math.SQRT1_2])).toBe('0,1234.56789,0.7071067811865476');
    // the axis-angle "nearly parallel" preset's θ, which 10 digits reloaded as 1.000008249947458e-6
    expect(readBack(urlNumbers([1.000000000025539e-6]))).toBe(1.000000000025539e-6);
  });
  it('for any finite double x, the URL text reads back as x bit for bit (−0 as 0)', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        const text = urlNumbers([x]);
        expect(text).not.toMatch(/[+\s]/);
        expect(Object.is(readBack(text), x + 0)).toBe(true);
        expect(new URLSearchParams(`v=${text}`).get('v')).toBe(text);
      }),
      { numRuns: 2000 },
    );
  });
  it('a page state round-trips exactly: normals’ m of random doubles, the axis-angle nearly-parallel preset', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 9, maxLength: 9 }),
        (entries) => {
          const m = [0, 1, 2].map((r) => entries.slice(3 * r, 3 * r + 3));
          const state = normals.withMatrix(normals.parse(new URLSearchParams()).state, m);
          const back = normals.parse(new URLSearchParams(normals.serialize(state).toString())).state;
          expect([...back.m!].every((x, i) => Object.is(x, state.m![i]! + 0))).toBe(true);
        },
      ),
      { numRuns: 300 },
    );
    const preset = axisAngle.withPreset(axisAngle.parse(new URLSearchParams()).state, 'nearlyParallel');
    const back = axisAngle.parse(new URLSearchParams(axisAngle.serialize(preset).toString()));
    expect(back.ignored).toEqual([]);
    expect(back.state.u2).toEqual(preset.u2);
    expect(axisAngle.derive(back.state)).toEqual(axisAngle.derive(preset));
  });
});

describe('snapNoise: a computed value without its rounding noise (review)', () => {
  it('snaps within 10⁻¹⁴ to a 9-decimal value, and leaves everything else as it is', () => {
    expect(snapNoise(29.999999999999996)).toBe(30);
    expect(snapNoise(35.00000000000001)).toBe(35);
    expect(snapNoise(-79.99999999999991)).toBe(-80);
    expect(snapNoise(6.123233995736766e-17)).toBe(0);
    expect(snapNoise(-1e-16)).toBe(0); // never −0
    expect(Object.is(snapNoise(-1e-15), 0)).toBe(true);
    for (const x of [0.1234567891234, 12.3456789, 1e-7, 0.5 + 1e-10, 1e300, -2.5e-20 + 1, Math.PI]) {
      const s = snapNoise(x);
      expect(Math.abs(s - x)).toBeLessThanOrEqual(1e-14 * Math.max(1, Math.abs(x)));
    }
    expect(snapNoise(Math.PI)).toBe(Math.PI); // no short decimal within 10⁻¹⁴
    expect(snapNoise(Infinity)).toBe(Infinity);
  });
  it('relative to a scale: degrees carry noise of the turn (XYZ → ZYX → zxz → XYZ made 0° into 2.5 × 10⁻¹⁴°)', () => {
    expect(snapNoise(2.5444437451708134e-14)).toBe(2.5444437451708134e-14); // noise of 1: kept
    expect(snapNoise(2.5444437451708134e-14, 360)).toBe(0);
    expect(snapNoise(1.90833280887811e-14, 360)).toBe(0);
    expect(snapNoise(-89.99999999999997, 360)).toBe(-90);
    expect(snapNoise(1e-9 + 1e-13, 360)).toBe(1e-9); // a 9-decimal value, within 3.6 × 10⁻¹²
    expect(snapNoise(1e-11, 360)).toBe(1e-11); // beyond 3.6 × 10⁻¹²: not noise, kept
  });
});
