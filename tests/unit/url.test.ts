import { describe, expect, it } from 'vitest';
import { ParamReader, urlNumbers } from '../../src/ui/url';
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
    expect(translator('fr')(read.ignored[1]!.reason.key, read.ignored[1]!.reason.vars)).toBe('il faut 3 nombres entre −10000 et 10000');
  });
});

describe('urlNumbers: what a URL keeps', () => {
  it('10 significant digits, shortest text, tiny and huge values kept, no “+”, no −0', () => {
    expect(urlNumbers([20.1, -35, 0.1 + 0.2])).toBe('20.1,-35,0.3');
    expect(urlNumbers([1e-7, 1e-300, 1e300, 1e20])).toBe('1e-7,1e-300,1e300,100000000000000000000');
    expect(urlNumbers([-0, 1234.56789, Math.SQRT1_2])).toBe('0,1234.56789,0.7071067812');
    for (const x of [1e-7, 1e-300, 1e300, -2.5e-12]) expect(new ParamReader(new URLSearchParams(`v=${urlNumbers([x])}`)).numbers('v', 1, [0], -Infinity, Infinity)).toEqual([x]);
  });
});
